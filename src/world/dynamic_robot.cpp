#include "world/dynamic_robot.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "world/bullet_conversions.h"

namespace swarmsim::world {

namespace {

// Heights above the floor, for a robot standing level on flat ground. The
// wheels alone carry the weight there. The chassis hull spans [clearance,
// spec.height]. Each side's track (a capsule along x, fused into the
// chassis) hangs kTrackGap above the floor: touching it on flat ground, it
// would take most of the weight off the wheel (shared notes). On bumps,
// steps and when the chassis pitches, tracks touch and drive.
constexpr double kTrackGap = 0.001;  // m
double clearance(const WheeledBodySpec& s) { return 0.5 * s.wheel_radius; }
// The track stays inside the footprint across, and is at most 0.6 of the
// wheel's radius round its ends: they ride up onto edges like a track's.
double trackRadius(const WheeledBodySpec& s) {
  return std::min(0.6 * s.wheel_radius, s.radius - s.wheel_separation / 2);
}
// From the axle to the end of a track: as far as the round footprint
// reaches at the track's line.
double trackReach(const WheeledBodySpec& s) {
  const double y = s.wheel_separation / 2;
  return std::sqrt(s.radius * s.radius - y * y);
}

// The hull slides along walls and other robots; tracks get their friction
// per contact (prepareContacts).
constexpr double kChassisFriction = 0.0;

// Hinge error reduction per step. Bullet's default (0.2) lets the chassis
// sag about 0.4 mm on its hinges under its own weight at 100 Hz; 0.8 keeps
// it under 0.15 mm.
constexpr double kHingeErp = 0.8;

// Tags in btCollisionObject::getUserIndex2(); the user pointer is the robot.
constexpr int kChassisTag = 0x5357'0001;
constexpr int kWheelTag = 0x5357'0002;
constexpr int kLeftTrack = 1, kRightTrack = 2;  // child indices in the chassis shape

// Contact points on one wheel whose normals differ by less than this are
// one contact (cos of about 10 degrees).
constexpr double kSameNormal = 0.985;

}  // namespace

DynamicWheeledRobot::DynamicWheeledRobot(btDiscreteDynamicsWorld& world, const WheeledBodySpec& spec,
                                         const Pose2& start, double ground, int group, int mask,
                                         int user_index)
    : world_(world),
      spec_(spec),
      hull_(btVector3(spec.radius, spec.radius, (spec.height - clearance(spec)) / 2)),
      track_(trackRadius(spec), 2 * (trackReach(spec) - trackRadius(spec))),
      wheel_shape_(btVector3(spec.wheel_radius, spec.wheel_width / 2, spec.wheel_radius)) {
  assert(spec.radius > 0 && spec.height > clearance(spec) && trackRadius(spec) > 0);
  assert(trackReach(spec) > trackRadius(spec));
  assert(spec.mass > 2 * spec.wheel_mass && spec.wheel_mass > 0);
  assert(spec.wheel_separation / 2 + spec.wheel_width / 2 <= spec.radius);
  const double axle = spec.wheel_radius;

  // Chassis: hull and tracks, in its frame (on the axis, at axle height).
  const double hull_height = spec.height - clearance(spec);
  chassis_shape_.addChildShape(
      btTransform(btQuaternion::getIdentity(), btVector3(0, 0, clearance(spec) + hull_height / 2 - axle)),
      &hull_);
  const double track_z = kTrackGap + trackRadius(spec) - axle;
  for (double side : {1.0, -1.0})
    chassis_shape_.addChildShape(
        btTransform(btQuaternion::getIdentity(), btVector3(0, side * spec.wheel_separation / 2, track_z)),
        &track_);

  // The motors and battery sit low: the chassis' centre of mass is at axle
  // height, its inertia that of its hull as a uniform cylinder.
  const double mass = spec.mass - 2 * spec.wheel_mass;
  const double across = mass * (3 * spec.radius * spec.radius + hull_height * hull_height) / 12;
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(start.yaw, Vec3::UnitZ()));
  btRigidBody::btRigidBodyConstructionInfo info(
      mass, nullptr, &chassis_shape_, btVector3(across, across, mass * spec.radius * spec.radius / 2));
  info.m_startWorldTransform = btTransform(toBullet(heading), btVector3(start.x, start.y, ground + axle));
  info.m_friction = kChassisFriction;
  chassis_ = std::make_unique<btRigidBody>(info);
  chassis_->setUserIndex(user_index);
  chassis_->setUserIndex2(kChassisTag);
  chassis_->setUserPointer(this);
  chassis_->setActivationState(DISABLE_DEACTIVATION);
  // Only points nearer than half the tracks' gap are solved: on flat floor
  // the tracks hang 1 mm up, and solving their points halved a crowd's speed.
  chassis_->setContactProcessingThreshold(kTrackGap / 2);
  world_.addRigidBody(chassis_.get(), group, mask);

  // A wheel is a disc with a rounded rim (its margin is half its width):
  // one smooth contact point on the ground, no edges to rock on.
  wheel_shape_.setMargin(spec.wheel_width / 2);
  addWheel(left_, 1, group);
  addWheel(right_, -1, group);

  // With one friction direction per contact (Bullet's default) a wheel's
  // single contact point holds only along its current slip; at rest the
  // robot creeps and yaws. Two directions hold it. Caching lets a track's
  // contacts keep the belt directions prepareContacts gives them (only
  // points flagged so are affected). Idempotent.
  world_.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
}

// A wheel at body y = side * separation / 2, its axle along body y. Wheels
// touch only static things (floor, terrain, walls): other robots and loose
// obstacles meet the hull and tracks.
void DynamicWheeledRobot::addWheel(Side& side, double y_sign, int group) {
  const btVector3 pivot(0, y_sign * spec_.wheel_separation / 2, 0);
  // Isotropic inertia, the spin inertia of a uniform disc about every axis.
  // A wheel's other axes follow the chassis; with the disc's true, smaller
  // inertia about them the solver let the wheels creep on a robot at rest
  // whenever its heading was not along a world axis.
  const double spin = spec_.wheel_mass * spec_.wheel_radius * spec_.wheel_radius / 2;
  btRigidBody::btRigidBodyConstructionInfo info(spec_.wheel_mass, nullptr, &wheel_shape_,
                                                btVector3(spin, spin, spin));
  info.m_startWorldTransform = chassis_->getWorldTransform() * btTransform(btQuaternion::getIdentity(), pivot);
  // Wheel-ground contacts get spec.friction.
  info.m_friction = spec_.friction / kStaticFriction;
  side.wheel = std::make_unique<btRigidBody>(info);
  side.wheel->setUserIndex(-1);
  side.wheel->setUserIndex2(kWheelTag);
  side.wheel->setUserPointer(this);
  side.wheel->setActivationState(DISABLE_DEACTIVATION);
  world_.addRigidBody(side.wheel.get(), group, btBroadphaseProxy::StaticFilter);

  // Explicit frames: a hinge turns about its frames' z axis, here body y.
  // (The pivot-and-axis constructor builds skewed frames when the chassis
  // is not at yaw 0.)
  const btQuaternion z_to_y(btVector3(1, 0, 0), -SIMD_HALF_PI);
  side.hinge = std::make_unique<btHingeConstraint>(*chassis_, *side.wheel, btTransform(z_to_y, pivot),
                                                   btTransform(z_to_y));
  side.hinge->setParam(BT_CONSTRAINT_ERP, kHingeErp, -1);
  side.hinge->setJointFeedback(&side.feedback);
  world_.addConstraint(side.hinge.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
}

DynamicWheeledRobot::~DynamicWheeledRobot() {
  for (Side* s : {&left_, &right_}) world_.removeConstraint(s->hinge.get());
  for (Side* s : {&left_, &right_}) world_.removeRigidBody(s->wheel.get());
  world_.removeRigidBody(chassis_.get());
}

void DynamicWheeledRobot::setWheelSpeeds(double left, double right) {
  left_.target = left;
  right_.target = right;
}

double DynamicWheeledRobot::spinOf(const Side& side) const {
  const btVector3 axle = chassis_->getWorldTransform().getBasis().getColumn(1);
  return (side.wheel->getAngularVelocity() - chassis_->getAngularVelocity()).dot(axle);
}

// A DC motor under a speed servo: the torque it can give in the direction
// the servo pushes falls linearly from max_wheel_torque at rest to 0 at the
// no-load speed; braking gets the full torque.
void DynamicWheeledRobot::applyMotors(double dt) {
  const double no_load = spec_.no_load_wheel_speed / spec_.wheel_radius;
  substep_ = dt;
  for (Side* s : {&left_, &right_}) {
    s->spin = spinOf(*s);
    s->track_load = 0;
    const double target = s->target / spec_.wheel_radius;
    const double ahead = target >= s->spin ? s->spin : -s->spin;  // speed in the pushed direction
    const double torque = spec_.max_wheel_torque * std::clamp(1 - ahead / no_load, 0.0, 1.0);
    // The wheel and the track share the motor: the track gets what the
    // wheel did not use in the last sub-step.
    s->drive_force = std::max(0.0, torque - std::abs(s->wheel_torque)) / spec_.wheel_radius;
    // With A = chassis and B = wheel about +y, a negative motor target
    // spins the wheel positively about +y, which rolls the robot forwards.
    s->hinge->enableAngularMotor(true, -target, torque * dt);
  }
}

void DynamicWheeledRobot::measure(double dt) {
  const btVector3 axle = chassis_->getWorldTransform().getBasis().getColumn(1);
  for (Side* s : {&left_, &right_}) {
    s->wheel_torque = s->feedback.m_appliedTorqueBodyB.dot(axle);
    s->torque_sum += s->wheel_torque * dt;
  }
}

void DynamicWheeledRobot::startControlStep() {
  left_.torque_sum = right_.torque_sum = 0;
}

// Bullet keeps a contact point fixed on the wheel, so a rolling wheel
// leaves its old points behind it, still pressed into the ground: they
// push the wheel round and the robot speeds up by itself (a weak motor
// drove at twice its commanded speed). So each point moves to where the
// wheel meets the ground now along its normal, with its impulses (the
// solver still starts warm), and points that share a normal become one.
void DynamicWheeledRobot::rollWheelContacts(btPersistentManifold& m, const Side& side) {
  const bool wheel_is_a = m.getBody0() == side.wheel.get();
  const btTransform& t = side.wheel->getWorldTransform();
  btManifoldPoint kept[4];
  int count = 0;
  for (int k = 0; k < m.getNumContacts(); ++k) {
    btManifoldPoint point = m.getContactPoint(k);
    const btVector3 up = wheel_is_a ? point.m_normalWorldOnB : -point.m_normalWorldOnB;  // ground to wheel
    const btVector3 on_wheel = t * wheel_shape_.localGetSupportingVertex(t.getBasis().transpose() * -up);
    const btVector3 on_ground = on_wheel - up * point.m_distance1;
    point.m_positionWorldOnA = wheel_is_a ? on_wheel : on_ground;
    point.m_positionWorldOnB = wheel_is_a ? on_ground : on_wheel;
    point.m_localPointA = m.getBody0()->getWorldTransform().invXform(point.m_positionWorldOnA);
    point.m_localPointB = m.getBody1()->getWorldTransform().invXform(point.m_positionWorldOnB);
    int same = -1;
    for (int j = 0; j < count && same < 0; ++j)
      if (kept[j].m_normalWorldOnB.dot(point.m_normalWorldOnB) > kSameNormal) same = j;
    if (same < 0)
      kept[count++] = point;
    else if (point.m_appliedImpulse > kept[same].m_appliedImpulse)
      kept[same] = point;
  }
  m.clearManifold();
  for (int j = 0; j < count; ++j) m.addManifoldPoint(kept[j]);
}

// A track is a belt: where it touches something, friction drives the
// contact towards the belt's speed along the track, up to the motor's force
// (shared among the side's contacts by their load in the last sub-step).
// The belt runs at the wheel's rim speed: they share the sprocket.
void DynamicWheeledRobot::driveTrackContact(btManifoldPoint& p, bool chassis_is_a, const Side& side) const {
  const btVector3 n = chassis_is_a ? p.m_normalWorldOnB : -p.m_normalWorldOnB;  // towards the chassis
  const btVector3 forward = chassis_->getWorldTransform().getBasis().getColumn(0);
  btVector3 along = forward - n * n.dot(forward);
  if (along.length2() < 1e-6) return;  // a contact square to the track: nothing to drive
  along.normalize();
  const double belt = side.spin * spec_.wheel_radius;
  p.m_lateralFrictionDir1 = along;
  p.m_lateralFrictionDir2 = along.cross(p.m_normalWorldOnB).normalized();
  // The solver drives (v_A - v_B) along dir 1 to this motion.
  p.m_contactMotion1 = chassis_is_a ? belt : -belt;
  p.m_contactMotion2 = 0;
  p.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
  // Last sub-step's load stands for this one's: the solver knows it only
  // afterwards. (Across the track the same coefficient holds, so a weak
  // motor's track also slips sideways sooner.)
  const double motor = side.drive_force * substep_;
  p.m_combinedFriction = side.track_load * spec_.friction > motor ? motor / side.track_load : spec_.friction;
}

// Calls f(robot, side, point, chassis_is_a) for every contact point on a track.
template <class F>
void DynamicWheeledRobot::forEachTrackContact(btPersistentManifold** manifolds, int count, F&& f) {
  for (int i = 0; i < count; ++i) {
    btPersistentManifold& m = *manifolds[i];
    for (const btCollisionObject* body : {m.getBody0(), m.getBody1()}) {
      const btCollisionObject* other = body == m.getBody0() ? m.getBody1() : m.getBody0();
      if (body->getUserIndex2() != kChassisTag || !other->isStaticObject()) continue;
      auto* robot = static_cast<DynamicWheeledRobot*>(body->getUserPointer());
      const bool chassis_is_a = body == m.getBody0();
      for (int k = 0; k < m.getNumContacts(); ++k) {
        btManifoldPoint& p = m.getContactPoint(k);
        const int child = chassis_is_a ? p.m_index0 : p.m_index1;
        if (child == kLeftTrack) f(*robot, robot->left_, p, chassis_is_a);
        if (child == kRightTrack) f(*robot, robot->right_, p, chassis_is_a);
      }
    }
  }
}

void DynamicWheeledRobot::prepareContacts(btPersistentManifold** manifolds, int count) {
  for (int i = 0; i < count; ++i) {
    btPersistentManifold& m = *manifolds[i];
    for (const btCollisionObject* body : {m.getBody0(), m.getBody1()}) {
      if (body->getUserIndex2() != kWheelTag || m.getNumContacts() == 0) continue;
      const btCollisionObject* other = body == m.getBody0() ? m.getBody1() : m.getBody0();
      auto* robot = static_cast<DynamicWheeledRobot*>(body->getUserPointer());
      // (On a height field moving the points misplaced them among its
      // triangles and the robot veered and reared: there Bullet's own
      // points are kept.)
      if (other->isStaticObject() && other->getCollisionShape()->isConvex())
        robot->rollWheelContacts(m, body == robot->left_.wheel.get() ? robot->left_ : robot->right_);
    }
  }
  forEachTrackContact(manifolds, count, [](DynamicWheeledRobot&, Side& side, btManifoldPoint& p, bool) {
    side.track_load += p.m_appliedImpulse;
  });
  forEachTrackContact(manifolds, count,
                      [](DynamicWheeledRobot& robot, Side& side, btManifoldPoint& p, bool chassis_is_a) {
                        robot.driveTrackContact(p, chassis_is_a, side);
                      });
}

Vec3 DynamicWheeledRobot::position() const {
  return fromBullet(chassis_->getWorldTransform() * btVector3(0, 0, -spec_.wheel_radius));
}

Eigen::Quaterniond DynamicWheeledRobot::orientation() const {
  return fromBullet(chassis_->getWorldTransform().getRotation());
}

btRigidBody& DynamicWheeledRobot::chassis() { return *chassis_; }
const btRigidBody& DynamicWheeledRobot::chassis() const { return *chassis_; }

}  // namespace swarmsim::world
