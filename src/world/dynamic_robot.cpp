#include "world/dynamic_robot.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "world/bullet_conversions.h"
#include "world/grips.h"
#include "world/rolling_contacts.h"
#include "world/static_friction.h"

namespace swarmsim::world {

namespace {

// Heights above the floor, for a robot standing level on flat ground. The
// wheels alone carry the weight there. The chassis hull spans [clearance,
// spec.height]. Each side's track (a capsule along x, fused into the
// chassis) hangs kTrackGap above the floor: touching it on flat ground, it
// would take most of the weight off the wheel (shared notes). On bumps,
// steps and when the chassis pitches, tracks touch and drive.
constexpr double kTrackGap = 0.001;  // m
double clearance(const BodySpec& s) { return 0.5 * s.wheel_radius; }
// The track stays inside the footprint across, and is at most 0.6 of the
// wheel's radius round its ends: they ride up onto edges like a track's.
double trackRadius(const BodySpec& s) {
  return std::min(0.6 * s.wheel_radius, s.radius - s.wheel_separation / 2);
}
// From the axle to the end of a track: as far as the round footprint
// reaches at the track's line.
double trackReach(const BodySpec& s) {
  const double y = s.wheel_separation / 2;
  return std::sqrt(s.radius * s.radius - y * y);
}

// The hull slides along walls and other robots; tracks get their friction
// per contact (driveTrackContact, shareTorque).
constexpr double kChassisFriction = 0.0;

// Hinge error reduction per step. Bullet's default (0.2) lets the chassis
// sag about 0.4 mm on its hinges under its own weight at 100 Hz; 0.8 keeps
// it under 0.15 mm.
constexpr double kHingeErp = 0.8;

// A track's contact with static ground is a stiff, about critically damped
// spring (a millimetre under a foot-bot's weight, as a rubber belt gives):
// rigid, the chassis rocked between wheels and track ends on a slope, the
// wheels lost their grip in turn and the robot turned off its course.
constexpr double kTrackStiffness = 7000;  // N/m
constexpr double kTrackDamping = 144;     // N s/m

// Tags in btCollisionObject::getUserIndex2(); the user pointer is the robot.
constexpr int kChassisTag = 0x5357'0001;
constexpr int kWheelTag = 0x5357'0002;
constexpr int kLeftTrack = 1, kRightTrack = 2;  // child indices in the chassis shape

// The solver's row behind a joint row's limits, as getInfo2 sees them:
// their limits can then change between the solver's iterations.
btSolverConstraint* rowOf(btScalar* lower_limit) {
  static const std::ptrdiff_t offset = [] {
    btSolverConstraint c;
    return reinterpret_cast<char*>(&c.m_lowerLimit) - reinterpret_cast<char*>(&c);
  }();
  return reinterpret_cast<btSolverConstraint*>(reinterpret_cast<char*>(lower_limit) - offset);
}

}  // namespace

std::optional<std::string> dynamicWheeledProblem(const BodySpec& spec) {
  if (!(spec.radius > 0)) return "a body without a radius";
  if (!(spec.wheel_mass > 0)) return "wheels without mass";
  if (!(spec.mass > 2 * spec.wheel_mass)) return "the model's wheels weigh as much as the whole robot";
  if (!(spec.wheel_separation / 2 + spec.wheel_width / 2 <= spec.radius))
    return "wheels that stick out of the body's footprint";
  if (!(spec.height > clearance(spec))) return "a body lower than half its wheels' radius";
  if (!(trackRadius(spec) > 0) || !(trackReach(spec) > trackRadius(spec)))
    return "wheels too close to the rim for the chassis' tracks";
  return std::nullopt;
}

// A wheel's hinge, with its motor in its last row. Bullet's solver calls
// solveConstraintObsolete between an iteration's joints and its contacts:
// there the left one shares both motors' torque again (shareTorque).
class DynamicWheeledRobot::Axle final : public btHingeConstraint {
 public:
  Axle(btRigidBody& chassis, btRigidBody& wheel, const btTransform& in_chassis, const btTransform& in_wheel,
       DynamicWheeledRobot& robot, bool left)
      : btHingeConstraint(chassis, wheel, in_chassis, in_wheel), robot_(robot), left_(left) {}
  btSolverConstraint* motor = nullptr;  // the motor's row in this sub-step's solve

  void getInfo1(btConstraintInfo1* info) override {
    btHingeConstraint::getInfo1(info);
    rows_ = info->m_numConstraintRows;
  }
  void getInfo2(btConstraintInfo2* info) override {
    btHingeConstraint::getInfo2(info);
    motor = nullptr;  // the one row with finite limits
    for (int r = 0; r < rows_ && !motor; ++r) {
      const int at = r * info->rowskip;
      if (info->m_upperLimit[at] == getMaxMotorImpulse()) motor = rowOf(&info->m_lowerLimit[at]);
    }
  }
  void solveConstraintObsolete(btSolverBody&, btSolverBody&, btScalar) override {
    if (!left_) return;
    robot_.shareTorque(robot_.left_);
    robot_.shareTorque(robot_.right_);
  }

 private:
  DynamicWheeledRobot& robot_;
  bool left_;
  int rows_ = 0;
};

DynamicWheeledRobot::DynamicWheeledRobot(const BodyContext& context, const BodySpec& spec, const Pose2& start,
                                         BodyId id)
    : world_(context.bullet),
      grips_(context.grips),
      id_(id),
      spec_(spec),
      hull_(btVector3(spec.radius, spec.radius, (spec.height - clearance(spec)) / 2)),
      track_(trackRadius(spec), 2 * (trackReach(spec) - trackRadius(spec))),
      wheel_shape_(btVector3(spec.wheel_radius, spec.wheel_width / 2, spec.wheel_radius)) {
  assert(!dynamicWheeledProblem(spec));  // refused when the scenario was prepared
  const double axle = spec.wheel_radius;
  const double ground = groundUnder(context, spec, start);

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
  chassis_->setUserIndex(static_cast<int>(id));
  chassis_->setUserIndex2(kChassisTag);
  chassis_->setUserPointer(this);
  chassis_->setActivationState(DISABLE_DEACTIVATION);
  // Only points nearer than half the tracks' gap are solved: on flat floor
  // the tracks hang 1 mm up, and solving their points halved a crowd's speed.
  chassis_->setContactProcessingThreshold(kTrackGap / 2);
  world_.addRigidBody(chassis_.get(), kMovingGroup, kMovingMask);

  // A wheel is a disc with a rounded rim (its margin is half its width):
  // one smooth contact point on the ground, no edges to rock on.
  wheel_shape_.setMargin(spec.wheel_width / 2);
  addWheel(left_, 1, kMovingGroup);
  addWheel(right_, -1, kMovingGroup);
  // Its wheels and tracks need the solver's two friction directions (world.cpp).
  assert(world_.getSolverInfo().m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS);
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
  side.hinge = std::make_unique<Axle>(*chassis_, *side.wheel, btTransform(z_to_y, pivot), btTransform(z_to_y), *this,
                                      &side == &left_);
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
  for (Side* s : {&left_, &right_}) {
    s->wheel_contacts.clear();
    s->track_contacts.clear();
    const double spin = spinOf(*s);
    const double target = s->target / spec_.wheel_radius;
    const double ahead = target >= spin ? spin : -spin;  // speed in the pushed direction
    s->budget = spec_.max_wheel_torque * std::clamp(1 - ahead / no_load, 0.0, 1.0) * dt;
    // With A = chassis and B = wheel about +y, a negative motor target
    // spins the wheel positively about +y, which rolls the robot forwards.
    s->hinge->enableAngularMotor(true, -target, s->budget);
  }
}

// Wheel and track share the motor's torque by their loads, as they do when
// both slip; the track's share is what friction along its belt may drive
// (at most the ground's friction). By the loads the solver has found so
// far: where a slope meets the floor and the wheel loses its load to the
// track, the torque goes with it (shared by what the wheel did not use in
// the last sub-step, the track got nothing while the wheel spun free, and
// weak robots stalled there). A wheel without load gets no torque and does
// not spin up, so the motor's speed stays the track's.
void DynamicWheeledRobot::shareTorque(Side& s) const {
  btSolverConstraint* motor = s.hinge->motor;
  if (!motor || s.track_contacts.empty()) return;  // all to the wheel, as applyMotors set it
  double wheel = 0, track = 0;
  for (const Contact& c : s.wheel_contacts) wheel += std::max(btScalar(0), btScalar(c.normal->m_appliedImpulse));
  for (const Contact& c : s.track_contacts) track += std::max(btScalar(0), btScalar(c.normal->m_appliedImpulse));
  const double load = wheel + track;
  const double to_wheel = load > 0 ? s.budget * wheel / load : s.budget;
  motor->m_lowerLimit = -to_wheel;
  motor->m_upperLimit = to_wheel;
  const double belt = load > 0 ? std::min(spec_.friction, s.budget / (spec_.wheel_radius * load)) : 0.0;
  for (Contact& c : s.track_contacts) c.along->m_friction = belt;
}

// The torque the motor gave the wheel and, through the belt, the track.
// (The solver has written its impulses back to the contact points, which
// live until the next collision detection.)
void DynamicWheeledRobot::measure(double dt) {
  const btVector3 axle = chassis_->getWorldTransform().getBasis().getColumn(1);
  for (Side* s : {&left_, &right_}) {
    double torque = s->feedback.m_appliedTorqueBodyB.dot(axle);
    for (const Contact& c : s->track_contacts)
      torque += c.sign * c.point->m_appliedImpulseLateral1 * spec_.wheel_radius / dt;
    s->torque_sum += torque * dt;
    s->work_sum += std::abs(torque * spinOf(*s)) * dt;
    s->hinge->motor = nullptr;
  }
}

void DynamicWheeledRobot::startControlStep() {
  left_.torque_sum = right_.torque_sum = 0;
  left_.work_sum = right_.work_sum = 0;
}

void DynamicWheeledRobot::endControlStep(double dt) {
  const Turret& turret = grips_.turret(id_);
  forces_.left_torque = left_.torque_sum / dt;
  forces_.right_torque = right_.torque_sum / dt;
  forces_.traction = turret.traction_sum / dt;
  forces_.turret_torque = turret.torque_sum / dt;
}

void* DynamicWheeledRobot::part(PartKind kind) {
  if (kind == PartKind::drive) return static_cast<DriveSensors*>(this);
  if (kind == PartKind::gripper && spec_.gripper.present) return static_cast<GripperControl*>(&grips_.turret(id_));
  return nullptr;
}

// A track is a belt: where it touches static ground, friction drives the
// contact along the track towards the speed the servo wants (wheel and
// track share the sprocket), with the track's share of the motor's torque
// (shareTorque); across the track friction holds as the ground's does.
bool DynamicWheeledRobot::driveTrackContact(btManifoldPoint& p, bool chassis_is_a, const Side& side) const {
  const btVector3 n = chassis_is_a ? p.m_normalWorldOnB : -p.m_normalWorldOnB;  // towards the chassis
  const btVector3 forward = chassis_->getWorldTransform().getBasis().getColumn(0);
  btVector3 along = forward - n * n.dot(forward);
  p.m_combinedFriction = 0;
  p.m_contactPointFlags &= ~(BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED | BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING);
  if (along.length2() < 1e-6) return false;  // a contact square to the track: nothing to drive
  along.normalize();
  p.m_lateralFrictionDir1 = along;
  p.m_lateralFrictionDir2 = along.cross(p.m_normalWorldOnB).normalized();
  // The solver drives (v_A - v_B) along dir 1 to this motion.
  p.m_contactMotion1 = chassis_is_a ? side.target : -side.target;
  p.m_contactMotion2 = 0;
  p.m_combinedFriction = spec_.friction;  // along: shareTorque sets the row's own
  p.m_combinedContactStiffness1 = kTrackStiffness;
  p.m_combinedContactDamping1 = kTrackDamping;
  p.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED | BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
  return true;
}

// Calls f(robot, side, point, track, index) for every point of a wheel, or
// of a track, on static ground that the solver takes: track is 0 for a
// wheel's, else +1 when the chassis is the manifold's body A, -1 when it
// is B; index is the point's row among the solver's contacts, which it
// makes in this order.
template <class F>
void DynamicWheeledRobot::forEachSolvedContact(btPersistentManifold** manifolds, int count, F&& f) {
  int index = 0;
  for (int i = 0; i < count; ++i) {
    btPersistentManifold& m = *manifolds[i];
    if (m.getBody0()->isStaticOrKinematicObject() && m.getBody1()->isStaticOrKinematicObject()) continue;
    const btCollisionObject* wheel = nullptr;
    const btCollisionObject* chassis = nullptr;
    for (const btCollisionObject* body : {m.getBody0(), m.getBody1()}) {
      const btCollisionObject* other = body == m.getBody0() ? m.getBody1() : m.getBody0();
      if (!other->isStaticObject()) continue;
      if (body->getUserIndex2() == kWheelTag) wheel = body;
      if (body->getUserIndex2() == kChassisTag) chassis = body;
    }
    for (int k = 0; k < m.getNumContacts(); ++k) {
      btManifoldPoint& p = m.getContactPoint(k);
      if (p.getDistance() > m.getContactProcessingThreshold()) continue;
      if (wheel) {
        auto* robot = static_cast<DynamicWheeledRobot*>(wheel->getUserPointer());
        f(*robot, wheel == robot->left_.wheel.get() ? robot->left_ : robot->right_, p, 0, index);
      } else if (chassis) {
        const bool chassis_is_a = chassis == m.getBody0();
        const int child = chassis_is_a ? p.m_index0 : p.m_index1;
        auto* robot = static_cast<DynamicWheeledRobot*>(chassis->getUserPointer());
        if (child == kLeftTrack || child == kRightTrack)
          f(*robot, child == kLeftTrack ? robot->left_ : robot->right_, p, chassis_is_a ? 1 : -1, index);
      }
      ++index;
    }
  }
}

void DynamicWheeledRobot::prepareContacts(btPersistentManifold** manifolds, int count, Batch& batch) {
  for (int i = 0; i < count; ++i) {
    btPersistentManifold& m = *manifolds[i];
    for (const btCollisionObject* body : {m.getBody0(), m.getBody1()}) {
      if (body->getUserIndex2() != kWheelTag || m.getNumContacts() == 0) continue;
      const btCollisionObject* other = body == m.getBody0() ? m.getBody1() : m.getBody0();
      auto* robot = static_cast<DynamicWheeledRobot*>(body->getUserPointer());
      // (On a height field moving the points misplaced them among its
      // triangles and the robot veered and reared: there Bullet's own
      // points are kept. The floor plane is no convex shape to Bullet, but
      // flat: left out, its old points braked the wheels at every speed.)
      const btCollisionShape* shape = other->getCollisionShape();
      if (other->isStaticObject() && (shape->isConvex() || shape->getShapeType() == STATIC_PLANE_PROXYTYPE))
        rollContacts(m, *body, ShapeTyre(robot->wheel_shape_), body->getWorldTransform());
    }
  }
  batch.sides.clear();
  forEachSolvedContact(manifolds, count,
                       [&](DynamicWheeledRobot& robot, Side& side, btManifoldPoint& p, int track, int index) {
                         if (!track) {
                           side.wheel_contacts.push_back({&p, index, nullptr, nullptr, 0});
                           return;
                         }
                         if (!robot.driveTrackContact(p, track > 0, side)) return;
                         if (side.track_contacts.empty()) batch.sides.emplace_back(&robot, &side == &robot.left_);
                         side.track_contacts.push_back({&p, index, nullptr, nullptr, double(track)});
                       });
}

// Finds the rows of the contacts of the sides whose tracks touch (the
// solver makes them in manifold order) and, for a track's, the row of its
// friction along the belt.
void DynamicWheeledRobot::bindContactRows(Batch& batch, btConstraintArray& rows, btConstraintArray& friction) {
  auto bind = [&](std::vector<Contact>& contacts, bool track) {
    std::size_t kept = 0;
    for (Contact c : contacts) {
      int row = c.index < rows.size() && rows[c.index].m_originalContactPoint == c.point ? c.index : -1;
      for (int r = 0; r < rows.size() && row < 0; ++r)  // not in the order expected
        if (rows[r].m_originalContactPoint == c.point) row = r;
      if (row < 0) continue;
      c.normal = &rows[row];
      const int along = rows[row].m_frictionIndex;
      if (track && (along < 0 || along >= friction.size())) continue;
      if (track) c.along = &friction[along];
      contacts[kept++] = c;
    }
    contacts.resize(kept);
  };
  for (auto [robot, left] : batch.sides) {
    Side& side = left ? robot->left_ : robot->right_;
    bind(side.wheel_contacts, false);
    bind(side.track_contacts, true);
    robot->shareTorque(side);  // for the first iteration
  }
  batch.sides.clear();
}

Vec3 DynamicWheeledRobot::position() const {
  return fromBullet(chassis_->getWorldTransform() * btVector3(0, 0, -spec_.wheel_radius));
}

Eigen::Quaterniond DynamicWheeledRobot::orientation() const {
  return fromBullet(chassis_->getWorldTransform().getRotation());
}


}  // namespace swarmsim::world
