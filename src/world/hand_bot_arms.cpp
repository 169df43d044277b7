#include "world/hand_bot_arms.h"

#include <algorithm>
#include <cmath>

#include "world/bullet_conversions.h"
#include "world/loose_object.h"

namespace swarmsim::world {

namespace {

// A claw grips what its hand touches: a contact point this close (m).
constexpr double kClawTouch = 0.005;
// 6-DoF joint axes: linear x, and angular x (Bullet's indices 0 and 3).
constexpr int kAlong = 0, kAbout = 3;

std::unique_ptr<btRigidBody> rigidBody(double mass, btCollisionShape& shape, const btTransform& at) {
  btVector3 inertia(0, 0, 0);
  shape.calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, &shape, inertia);
  info.m_startWorldTransform = at;
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(-1);  // not a robot of its own
  body->setActivationState(DISABLE_DEACTIVATION);
  return body;
}

// A joint locked on every axis; callers free the ones that move.
std::unique_ptr<btGeneric6DofSpring2Constraint> joint(btRigidBody& a, btRigidBody& b,
                                                      const btTransform& in_a, const btTransform& in_b) {
  auto j = std::make_unique<btGeneric6DofSpring2Constraint>(a, b, in_a, in_b);
  j->setLinearLowerLimit(btVector3(0, 0, 0));
  j->setLinearUpperLimit(btVector3(0, 0, 0));
  j->setAngularLowerLimit(btVector3(0, 0, 0));
  j->setAngularUpperLimit(btVector3(0, 0, 0));
  return j;
}

// A servo on `axis` that drives the joint to `target` at `speed`, pushing
// no harder than `limit`.
void servo(btGeneric6DofSpring2Constraint& j, int axis, double target, double speed, double limit) {
  j.enableMotor(axis, true);
  j.setServo(axis, true);
  j.setServoTarget(axis, target);
  j.setTargetVelocity(axis, speed);
  j.setMaxMotorForce(axis, limit);
}

}  // namespace

HandBotArms::HandBotArms(const BodyContext& context, btRigidBody& chassis, const BodySpec& spec,
                         double centre_height)
    : world_(context.bullet),
      obstacles_(context.obstacles),
      chassis_(chassis),
      spec_(spec.climbing.arms),
      front_(spec.climbing.body_depth / 2),
      nose_shape_(btVector3(0.02, spec.climbing.arms.arm_spacing / 2, 0.02)),
      hands_{Hand(toBullet(spec.climbing.arms.hand_size / 2)), Hand(toBullet(spec.climbing.arms.hand_size / 2))} {
  const btTransform& body = chassis.getWorldTransform();
  const btTransform nose_in_body(btQuaternion::getIdentity(),
                                 btVector3(front_, 0, spec_.nose_height - centre_height));
  nose_ = rigidBody(kNoseMass, nose_shape_, body * nose_in_body);
  world_.addRigidBody(nose_.get(), 0, 0);  // inside the body's front: it touches nothing
  nose_joint_ = joint(chassis_, *nose_, nose_in_body, btTransform::getIdentity());
  nose_joint_->setAngularLowerLimit(btVector3(-spec_.nose_range, 0, 0));
  nose_joint_->setAngularUpperLimit(btVector3(spec_.nose_range, 0, 0));
  servo(*nose_joint_, kAbout, 0, spec_.nose_speed, spec_.nose_torque);
  nose_joint_->setJointFeedback(&nose_feedback_);
  world_.addConstraint(nose_joint_.get(), true);
  for (int k = 0; k < 2; ++k) {
    Hand& h = hands_[k];
    const double side = k == 0 ? 1 : -1;  // left is +y
    const btTransform hand_in_nose(btQuaternion::getIdentity(),
                                   btVector3(0, side * spec_.arm_spacing / 2, 0));
    const btTransform start = body * nose_in_body * hand_in_nose *
                              btTransform(btQuaternion::getIdentity(), btVector3(spec_.min_reach - front_, 0, 0));
    h.body = rigidBody(spec_.hand_mass, h.shape, start);
    world_.addRigidBody(h.body.get(), kMovingGroup, kMovingMask);
    h.arm = joint(*nose_, *h.body, hand_in_nose, btTransform::getIdentity());
    // Limits a little beyond the reach: Bullet's servo creeps through a
    // limit it is driven to (measured: 5 mm/s hanging).
    h.arm->setLinearLowerLimit(btVector3(spec_.min_reach - front_ - 0.01, 0, 0));
    h.arm->setLinearUpperLimit(btVector3(spec_.max_reach - front_ + 0.01, 0, 0));
    h.arm->setAngularLowerLimit(btVector3(-M_PI, 0, 0));
    h.arm->setAngularUpperLimit(btVector3(M_PI, 0, 0));
    servo(*h.arm, kAlong, spec_.min_reach - front_, spec_.arm_speed, spec_.arm_force);
    servo(*h.arm, kAbout, 0, spec_.hand_speed, spec_.hand_torque);
    h.arm->setJointFeedback(&h.arm_feedback);
    world_.addConstraint(h.arm.get(), true);
    // The hand reaches in front of the body and never into it.
    h.body->setIgnoreCollisionCheck(&chassis_, true);
    chassis_.setIgnoreCollisionCheck(h.body.get(), true);
  }
}

HandBotArms::~HandBotArms() {
  for (Hand& h : hands_) {
    letGo(h);
    world_.removeConstraint(h.arm.get());
    world_.removeRigidBody(h.body.get());
  }
  world_.removeConstraint(nose_joint_.get());
  world_.removeRigidBody(nose_.get());
}

void HandBotArms::command(const ArmsCommand& asked) {
  ArmsCommand command = asked;
  bool finite = std::isfinite(command.nose);
  for (const ArmCommand& arm : command.arms) finite = finite && std::isfinite(arm.reach) && std::isfinite(arm.hand);
  if (!finite) {
    const ArmsState now = state();
    if (!std::isfinite(command.nose)) command.nose = now.nose;
    for (int k = 0; k < 2; ++k) {
      if (!std::isfinite(command.arms[k].reach)) command.arms[k].reach = now.arms[k].reach;
      if (!std::isfinite(command.arms[k].hand)) command.arms[k].hand = now.arms[k].hand;
    }
  }
  // Bullet's angular servo targets and angles turn the other way round.
  nose_joint_->setServoTarget(kAbout, -std::clamp(command.nose, -spec_.nose_range, spec_.nose_range));
  for (int k = 0; k < 2; ++k) {
    Hand& h = hands_[k];
    const ArmCommand& c = command.arms[k];
    h.arm->setServoTarget(kAlong, std::clamp(c.reach, spec_.min_reach, spec_.max_reach) - front_);
    h.arm->setServoTarget(kAbout, -std::remainder(c.hand, 2 * M_PI));
    if (c.claw_closed && !h.claw_closed) h.closing = true;
    if (!c.claw_closed) {
      letGo(h);
      h.closing = false;
    }
    h.claw_closed = c.claw_closed;
  }
}

void HandBotArms::startControlStep() {
  const double t = std::max(time_sum_, 1e-12);
  // A hold breaks under a pull sustained over the control step: the solver's
  // impulse as a claw shuts on a moving body is no pull.
  for (Hand& h : hands_) {
    h.broke = h.hold && h.hold_force_sum / t > spec_.claw_force;
    if (h.broke) letGo(h);
    h.hold_force_sum = 0;
  }
  nose_torque_ = nose_torque_sum_ / t;
  nose_torque_sum_ = 0;
  for (Hand& h : hands_) {
    h.force = h.force_sum / t;
    h.torque = h.torque_sum / t;
    h.force_sum = h.torque_sum = 0;
  }
  time_sum_ = 0;
}

void HandBotArms::afterStep(double dt) {
  time_sum_ += dt;
  const btVector3 forward = nose_->getWorldTransform().getBasis().getColumn(0);
  nose_torque_sum_ += nose_feedback_.m_appliedTorqueBodyB.dot(forward) * dt;
  for (Hand& h : hands_) {
    const btVector3 along = h.body->getWorldTransform().getBasis().getColumn(0);
    // What the arm's joint does to the hand: + pushes it out.
    h.force_sum += h.arm_feedback.m_appliedForceBodyB.dot(along) * dt;
    h.torque_sum += h.arm_feedback.m_appliedTorqueBodyB.dot(along) * dt;
    // A closed claw shuts on the first body its hand touches.
    if (h.closing)
      if (btRigidBody* other = touching(h)) {
        grip(h, *other);
        h.closing = false;
      }
    if (h.hold) h.hold_force_sum += h.hold_feedback.m_appliedForceBodyA.length() * dt;
  }
}

// The body the hand touches, other than its own robot's.
btRigidBody* HandBotArms::touching(const Hand& hand) const {
  btDispatcher& dispatcher = *world_.getDispatcher();
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold& m = *dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* other = m.getBody0() == hand.body.get() ? m.getBody1()
                                     : m.getBody1() == hand.body.get() ? m.getBody0()
                                                                      : nullptr;
    if (!other || other == &chassis_ || other == hands_[0].body.get() || other == hands_[1].body.get())
      continue;
    for (int p = 0; p < m.getNumContacts(); ++p)
      // Bullet's manifolds hold const bodies; the claw will join this one.
      if (m.getContactPoint(p).getDistance() < kClawTouch)
        return btRigidBody::upcast(const_cast<btCollisionObject*>(other));
  }
  return nullptr;
}

void HandBotArms::grip(Hand& hand, btRigidBody& other) {
  const btTransform in_other = other.getWorldTransform().inverse() * hand.body->getWorldTransform();
  hand.hold = joint(*hand.body, other, btTransform::getIdentity(), in_other);
  hand.hold_feedback = JointFeedback();  // none of the last hold's
  hand.hold->setJointFeedback(&hand.hold_feedback);
  world_.addConstraint(hand.hold.get(), true);
  // The contacts the two had would keep pushing them apart against the hold.
  world_.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(hand.body->getBroadphaseHandle(),
                                                                         world_.getDispatcher());
}

void HandBotArms::letGo(Hand& hand) {
  if (!hand.hold) return;
  world_.removeConstraint(hand.hold.get());
  hand.hold.reset();
}

std::optional<std::size_t> HandBotArms::heldObstacle() const {
  for (const Hand& h : hands_)
    if (h.hold)
      for (std::size_t index = 0; index < obstacles_.size(); ++index)
        if (obstacles_[index]->rigidBody() == &h.hold->getRigidBodyB()) return index;
  return std::nullopt;
}

LinkPose HandBotArms::hand(int k) const {
  const btTransform& t = hands_[k].body->getWorldTransform();
  return {fromBullet(t.getOrigin()), fromBullet(t.getRotation())};
}

ArmsState HandBotArms::state() const {
  ArmsState s;
  nose_joint_->calculateTransforms();
  s.nose = -nose_joint_->getAngle(0);
  s.nose_torque = nose_torque_;
  for (int k = 0; k < 2; ++k) {
    const Hand& h = hands_[k];
    h.arm->calculateTransforms();
    s.arms[k] = {h.arm->getRelativePivotPosition(0) + front_,
                 -h.arm->getAngle(0),
                 h.force,
                 h.torque,
                 h.claw_closed,
                 h.hold != nullptr,
                 h.broke,
                 h.hold != nullptr || touching(h) != nullptr};
  }
  return s;
}

}  // namespace swarmsim::world
