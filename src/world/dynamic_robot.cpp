#include "world/dynamic_robot.h"

#include <cassert>

#include "world/bullet_conversions.h"

namespace swarmsim::world {

namespace {

// Heights above the floor, for a robot standing level on flat ground. The
// wheels alone carry the weight. The chassis hull spans [clearance,
// spec.height]. Two casters (spheres fused into the chassis, front and
// back) hang kCasterGap above the floor: touching it, they would take most
// of the weight off the wheels (shared notes). They catch the chassis when
// it pitches.
constexpr double kCasterGap = 0.001;  // m
double clearance(const WheeledBodySpec& s) { return 0.5 * s.wheel_radius; }
double casterRadius(const WheeledBodySpec& s) { return (clearance(s) - kCasterGap) / 2; }

// Casters roll, so as sliding contacts they are frictionless. The hull
// shares the chassis' friction: bodies slide along walls and each other.
constexpr double kChassisFriction = 0.0;

// Hinge error reduction per step. Bullet's default (0.2) lets the chassis
// sag about 0.4 mm on its hinges under its own weight at 100 Hz; 0.8 keeps
// it under 0.15 mm.
constexpr double kHingeErp = 0.8;

}  // namespace

DynamicWheeledRobot::DynamicWheeledRobot(btDiscreteDynamicsWorld& world, const WheeledBodySpec& spec,
                                         const Pose2& start, int group, int mask, int user_index)
    : world_(world),
      spec_(spec),
      hull_(btVector3(spec.radius, spec.radius, (spec.height - clearance(spec)) / 2)),
      caster_(casterRadius(spec)),
      wheel_shape_(btVector3(spec.wheel_radius, spec.wheel_width / 2, spec.wheel_radius)) {
  assert(spec.radius > 0 && spec.height > clearance(spec) && casterRadius(spec) > 0);
  assert(spec.mass > 2 * spec.wheel_mass && spec.wheel_mass > 0);
  assert(spec.wheel_separation / 2 + spec.wheel_width / 2 <= spec.radius);
  const double axle = spec.wheel_radius;

  // Chassis: hull and casters, in its frame (on the axis, at axle height).
  const double hull_height = spec.height - clearance(spec);
  chassis_shape_.addChildShape(
      btTransform(btQuaternion::getIdentity(), btVector3(0, 0, clearance(spec) + hull_height / 2 - axle)),
      &hull_);
  const double caster_x = spec.radius - 2 * casterRadius(spec);
  const double caster_z = kCasterGap + casterRadius(spec) - axle;
  for (double side : {1.0, -1.0})
    chassis_shape_.addChildShape(
        btTransform(btQuaternion::getIdentity(), btVector3(side * caster_x, 0, caster_z)), &caster_);

  // The motors and battery sit low: the chassis' centre of mass is at axle
  // height, its inertia that of its hull as a uniform cylinder.
  const double mass = spec.mass - 2 * spec.wheel_mass;
  const double across = mass * (3 * spec.radius * spec.radius + hull_height * hull_height) / 12;
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(start.yaw, Vec3::UnitZ()));
  btRigidBody::btRigidBodyConstructionInfo info(
      mass, nullptr, &chassis_shape_, btVector3(across, across, mass * spec.radius * spec.radius / 2));
  info.m_startWorldTransform = btTransform(toBullet(heading), btVector3(start.x, start.y, axle));
  info.m_friction = kChassisFriction;
  chassis_ = std::make_unique<btRigidBody>(info);
  chassis_->setUserIndex(user_index);
  chassis_->setActivationState(DISABLE_DEACTIVATION);
  world_.addRigidBody(chassis_.get(), group, mask);

  btCollisionObjectArray& objects = world_.getCollisionObjectArray();
  btCollisionObject* floor = nullptr;
  for (int i = 0; i < objects.size() && !floor; ++i)
    if (objects[i]->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE) floor = objects[i];
  if (floor) floor_ = floor->getBroadphaseHandle();

  // A wheel is a disc with a rounded rim (its margin is half its width):
  // one smooth contact point on the floor, no edges to rock on. Bullet
  // multiplies the two friction coefficients of a contact, so the wheel's
  // is scaled to make the wheel-floor coefficient spec.friction.
  wheel_shape_.setMargin(spec.wheel_width / 2);
  const double friction =
      floor && floor->getFriction() > 0 ? spec.friction / floor->getFriction() : spec.friction;
  addWheel(left_, 1, friction, group);
  addWheel(right_, -1, friction, group);

  // With one friction direction per contact (Bullet's default) a wheel's
  // single contact point holds only along its current slip; at rest the
  // robot creeps and yaws. Two directions hold it. Idempotent.
  world_.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
}

// A wheel at body y = side * separation / 2, its axle along body y. Wheels
// touch only static things (floor, walls): other robots meet the hull.
void DynamicWheeledRobot::addWheel(Wheel& wheel, double side, double friction, int group) {
  const btVector3 pivot(0, side * spec_.wheel_separation / 2, 0);
  // Isotropic inertia, the spin inertia of a uniform disc about every axis.
  // A wheel's other axes follow the chassis; with the disc's true, smaller
  // inertia about them the solver let the wheels creep on a robot at rest
  // whenever its heading was not along a world axis.
  const double spin = spec_.wheel_mass * spec_.wheel_radius * spec_.wheel_radius / 2;
  btRigidBody::btRigidBodyConstructionInfo info(spec_.wheel_mass, nullptr, &wheel_shape_,
                                                btVector3(spin, spin, spin));
  info.m_startWorldTransform = chassis_->getWorldTransform() * btTransform(btQuaternion::getIdentity(), pivot);
  info.m_friction = friction;
  wheel.body = std::make_unique<btRigidBody>(info);
  wheel.body->setUserIndex(-1);
  wheel.body->setActivationState(DISABLE_DEACTIVATION);
  world_.addRigidBody(wheel.body.get(), group, btBroadphaseProxy::StaticFilter);

  // Explicit frames: a hinge turns about its frames' z axis, here body y.
  // (The pivot-and-axis constructor builds skewed frames when the chassis
  // is not at yaw 0.)
  const btQuaternion z_to_y(btVector3(1, 0, 0), -SIMD_HALF_PI);
  wheel.hinge = std::make_unique<btHingeConstraint>(*chassis_, *wheel.body, btTransform(z_to_y, pivot),
                                                    btTransform(z_to_y));
  wheel.hinge->setParam(BT_CONSTRAINT_ERP, kHingeErp, -1);
  world_.addConstraint(wheel.hinge.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
}

DynamicWheeledRobot::~DynamicWheeledRobot() {
  for (Wheel* w : {&left_, &right_}) world_.removeConstraint(w->hinge.get());
  for (Wheel* w : {&left_, &right_}) world_.removeRigidBody(w->body.get());
  world_.removeRigidBody(chassis_.get());
}

// With A = chassis and B = wheel about +y, a negative motor target spins
// the wheel positively about +y, which rolls the robot towards +x.
void DynamicWheeledRobot::setWheelSpeeds(double left, double right) {
  left_.target = -left / spec_.wheel_radius;
  right_.target = -right / spec_.wheel_radius;
}

void DynamicWheeledRobot::applyMotors(double dt) {
  const double impulse = spec_.max_wheel_torque * dt;
  for (Wheel* w : {&left_, &right_}) {
    w->hinge->enableAngularMotor(true, w->target, impulse);
    moveFloorContactUnder(*w);
  }
}

// Bullet keeps a contact point fixed on the wheel, so a rolling wheel
// leaves its old points behind it, still pressed into the floor: they push
// the wheel round and the robot speeds up by itself (a weak motor drove at
// twice its commanded speed). Before each step the wheel keeps one point,
// moved to where the wheel meets the floor now, with its impulses, so the
// solver still starts warm.
void DynamicWheeledRobot::moveFloorContactUnder(Wheel& wheel) {
  if (!floor_) return;
  btBroadphasePair* pair = world_.getPairCache()->findPair(wheel.body->getBroadphaseHandle(), floor_);
  if (!pair || !pair->m_algorithm) return;
  manifolds_.resize(0);
  pair->m_algorithm->getAllContactManifolds(manifolds_);
  for (int i = 0; i < manifolds_.size(); ++i) {
    btPersistentManifold& m = *manifolds_[i];
    if (m.getNumContacts() == 0) continue;
    int strongest = 0;
    for (int k = 1; k < m.getNumContacts(); ++k)
      if (m.getContactPoint(k).m_appliedImpulse > m.getContactPoint(strongest).m_appliedImpulse) strongest = k;
    btManifoldPoint point = m.getContactPoint(strongest);
    const bool wheel_is_a = m.getBody0() == wheel.body.get();
    const btVector3 up = wheel_is_a ? point.m_normalWorldOnB : -point.m_normalWorldOnB;  // floor to wheel
    const btTransform& t = wheel.body->getWorldTransform();
    const btVector3 on_wheel = t * wheel_shape_.localGetSupportingVertex(t.getBasis().transpose() * -up);
    const btVector3 on_floor = on_wheel - up * point.m_distance1;
    point.m_positionWorldOnA = wheel_is_a ? on_wheel : on_floor;
    point.m_positionWorldOnB = wheel_is_a ? on_floor : on_wheel;
    point.m_localPointA = m.getBody0()->getWorldTransform().invXform(point.m_positionWorldOnA);
    point.m_localPointB = m.getBody1()->getWorldTransform().invXform(point.m_positionWorldOnB);
    m.clearManifold();
    m.addManifoldPoint(point);
  }
}

Vec3 DynamicWheeledRobot::position() const {
  return fromBullet(chassis_->getWorldTransform() * btVector3(0, 0, -spec_.wheel_radius));
}

Eigen::Quaterniond DynamicWheeledRobot::orientation() const {
  return fromBullet(chassis_->getWorldTransform().getRotation());
}

const btCollisionObject* DynamicWheeledRobot::chassis() const { return chassis_.get(); }

}  // namespace swarmsim::world
