#include "world/grips.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::world {

namespace {

// A held ring's turret: light against the chassis (kg), but with an inertia
// (kg m^2) about ten times a 10 cm ring's: with its own, the solver left the
// two joints through it 2 cm soft under a robot's pull.
constexpr double kTurretMass = 0.1;
constexpr double kTurretInertia = 0.005;

// A jaw touches a ring when it is this close to the ring's surface.
constexpr double kJawTouch = 0.01;  // m: the open jaw spans 2 cm

// A world force in a body's horizontal frame.
Vec2 horizontal(const btTransform& t, const btVector3& force) {
  const btVector3 local = t.getBasis().transpose() * force;
  return Vec2(local.x(), local.y());
}

// A turret's angle on its body from the joint about its axis (body A):
// the constraint's angle turns frame A against frame B, so the turret
// turns the other way.
double jointTurretAngle(btGeneric6DofSpring2Constraint& joint, double base_angle) {
  joint.calculateTransforms();
  return base_angle - joint.getAngle(2);
}

// A joint about a turret's axis (angular z) as `t` is driven: locked where
// it is, free, or turned at the commanded speed.
void driveTurret(btGeneric6DofSpring2Constraint& j, const Turret& t) {
  j.setAngularLowerLimit(btVector3(0, 0, 0));
  j.setAngularUpperLimit(btVector3(0, 0, 0));
  j.enableMotor(5, false);
  if (t.mode == TurretMode::locked) {
    j.calculateTransforms();
    const double angle = j.getAngle(2);
    j.setAngularLowerLimit(btVector3(0, 0, angle));
    j.setAngularUpperLimit(btVector3(0, 0, angle));
    return;
  }
  j.setAngularLowerLimit(btVector3(0, 0, 1));  // lower above upper: free
  j.setAngularUpperLimit(btVector3(0, 0, -1));
  if (t.mode == TurretMode::speed) {
    j.enableMotor(5, true);
    j.setTargetVelocity(5, -std::clamp(t.speed, -t.gripper.turret_speed, t.gripper.turret_speed));
    j.setMaxMotorForce(5, t.gripper.turret_torque);
  }
}

}  // namespace

void Turret::setClosed(bool closed) { grips_.setClosed(id_, closed); }
void Turret::setTurret(TurretMode mode, double speed) { grips_.setTurret(id_, mode, speed); }
GripperState Turret::state() const { return grips_.state(id_); }
std::optional<BodyId> Turret::held() const { return grips_.held(id_); }

void Grips::add(BodyId id, const BodySpec& spec, Body& body) { turrets_.emplace_back(*this, id, spec, body); }

void Grips::remove(BodyId id) {
  for (std::size_t i = 0; i < grips_.size();)
    if (grips_[i].gripper == id || grips_[i].held == id)
      release(i);
    else
      ++i;
  turrets_[id].body = nullptr;
}

void Grips::releaseAll() {
  while (!grips_.empty()) release(grips_.size() - 1);
}

int Grips::grippedBy(BodyId id) const {
  int count = 0;
  for (const Grip& grip : grips_) count += grip.held == id;
  return count;
}

void Grips::startControlStep() {
  for (Turret& t : turrets_) {
    t.traction_sum.setZero();
    t.torque_sum = 0;
    t.broke = false;
  }
}

void Grips::afterSubStep(double h) {
  for (std::size_t i = 0; i < grips_.size();) {
    Grip& g = grips_[i];
    Turret& gripper = turrets_[g.gripper];
    const btJointFeedback& f = *g.feedback;
    const btTransform& t = gripper.body->rigidBody()->getWorldTransform();
    gripper.traction_sum += horizontal(t, f.m_appliedForceBodyA) * h;
    gripper.torque_sum += f.m_appliedTorqueBodyA.dot(t.getBasis().getColumn(2)) * h;
    if (f.m_appliedForceBodyA.length() > gripper.gripper.break_force) {
      gripper.angle = jointTurretAngle(*g.joint, g.base_angle);
      gripper.broke = true;
      release(i);
    } else {
      ++i;
    }
  }
  if (grips_.empty()) return;  // no held rings either: spare the scan of every body
  for (Turret& held : turrets_) {
    if (!held.held_ring) continue;
    const btJointFeedback& f = held.held_ring->feedback;
    const btTransform& t = held.body->rigidBody()->getWorldTransform();
    held.traction_sum += horizontal(t, f.m_appliedForceBodyA) * h;
    held.torque_sum += f.m_appliedTorqueBodyA.dot(t.getBasis().getColumn(2)) * h;
  }
}

void Grips::endControlStep(double dt) {
  for (BodyId id = 0; id < turrets_.size(); ++id) {
    Turret& t = turrets_[id];
    if (t.body && t.mode == TurretMode::speed && !t.held_ring && !gripOf(id))
      t.angle += std::clamp(t.speed, -t.gripper.turret_speed, t.gripper.turret_speed) * dt;
  }
}

const Grips::Grip* Grips::gripOf(BodyId gripper) const {
  for (const Grip& g : grips_)
    if (g.gripper == gripper) return &g;
  return nullptr;
}

double Grips::turretAngle(BodyId id) const {
  const Turret& t = turrets_[id];
  if (const Grip* g = gripOf(id)) return jointTurretAngle(*g->joint, g->base_angle);
  if (t.held_ring) return jointTurretAngle(*t.held_ring->hinge, t.held_ring->base_angle);
  return t.angle;
}

void Grips::release(std::size_t index) {
  const BodyId held = grips_[index].held;
  ignoreContacts(grips_[index].gripper, held, false);
  bullet_.removeConstraint(grips_[index].joint.get());
  grips_.erase(grips_.begin() + static_cast<std::ptrdiff_t>(index));
  Turret& t = turrets_[held];
  if (--t.held_ring->grips > 0) return;
  t.angle = turretAngle(held);
  bullet_.removeConstraint(t.held_ring->hinge.get());
  bullet_.removeRigidBody(t.held_ring->turret.get());
  t.held_ring.reset();
}

// The jaw's point in the world: on the turret, `reach` from the axis.
btVector3 Grips::jawPoint(const Turret& t) const {
  const GripperSpec& g = t.gripper;
  const btVector3 local(g.reach * std::cos(t.angle), g.reach * std::sin(t.angle), g.height - t.body->frameHeight());
  return t.body->rigidBody()->getWorldTransform() * local;
}

// The body whose ring the jaw touches (the nearest to its surface), or none.
std::optional<BodyId> Grips::ringAtJaw(BodyId id) const {
  const btVector3 jaw = jawPoint(turrets_[id]);
  std::optional<BodyId> best;
  double best_gap = kJawTouch;
  for (BodyId other = 0; other < turrets_.size(); ++other) {
    const Turret& o = turrets_[other];
    if (other == id || !o.body || !o.body->rigidBody() || !o.ring.present) continue;
    // In the other body's frame, from its footprint centre.
    const btVector3 p =
        o.body->rigidBody()->getWorldTransform().invXform(jaw) + btVector3(0, 0, o.body->frameHeight());
    const double gap = std::abs(std::hypot(p.x(), p.y()) - o.ring.radius);
    const bool level = std::abs(p.z() - o.ring.height) <= o.ring.thickness / 2 + kJawTouch;
    if (level && gap <= best_gap) {
      best_gap = gap;
      best = other;
    }
  }
  return best;
}

// A gripper on `id` closes on `other`'s ring: a joint from the gripper's
// turret axis, at the jaw's height, to the other's turret.
void Grips::grip(BodyId id, BodyId other) {
  Turret& t = turrets_[id];
  btRigidBody& chassis = *t.body->rigidBody();
  btRigidBody& turret = holdRing(other);
  const btTransform frame_a(btQuaternion(btVector3(0, 0, 1), t.angle),
                            btVector3(0, 0, t.gripper.height - t.body->frameHeight()));
  btTransform frame_b = turret.getWorldTransform().inverse() * chassis.getWorldTransform() * frame_a;
  // A ring built lower than the jaw (the hand-bot's) is pulled up to it:
  // grippers that together hold the robot's weight lift it off its base.
  const double lift = t.gripper.height - turrets_[other].ring.height;
  if (lift > 0) frame_b.getOrigin() -= btVector3(0, 0, lift);
  Grip g{id, other, t.angle, std::make_unique<btGeneric6DofSpring2Constraint>(chassis, turret, frame_a, frame_b),
         std::make_unique<JointFeedback>()};
  g.joint->setLinearLowerLimit(btVector3(0, 0, 0));
  g.joint->setLinearUpperLimit(btVector3(0, 0, 0));
  g.joint->setJointFeedback(g.feedback.get());
  bullet_.addConstraint(g.joint.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
  ignoreContacts(id, other, true);  // the jaw reaches inside the other's outline
  grips_.push_back(std::move(g));
  driveTurret(*grips_.back().joint, t);
}

void Grips::ignoreContacts(BodyId a, BodyId b, bool ignore) {
  btRigidBody* body_a = turrets_[a].body->rigidBody();
  btRigidBody* body_b = turrets_[b].body->rigidBody();
  body_a->setIgnoreCollisionCheck(body_b, ignore);
  body_b->setIgnoreCollisionCheck(body_a, ignore);
}

// The turret of a body whose ring a gripper closes on, made on the first grip.
btRigidBody& Grips::holdRing(BodyId id) {
  Turret& t = turrets_[id];
  if (!t.held_ring) {
    auto ring = std::make_unique<HeldRing>();
    ring->base_angle = t.angle;
    btRigidBody& chassis = *t.body->rigidBody();
    btRigidBody::btRigidBodyConstructionInfo info(kTurretMass, nullptr, &turret_shape_,
                                                  btVector3(1, 1, 1) * kTurretInertia);
    info.m_startWorldTransform = chassis.getWorldTransform();
    ring->turret = std::make_unique<btRigidBody>(info);
    ring->turret->setActivationState(DISABLE_DEACTIVATION);
    ring->turret->setLinearVelocity(chassis.getLinearVelocity());
    ring->turret->setAngularVelocity(chassis.getAngularVelocity());
    bullet_.addRigidBody(ring->turret.get(), 0, 0);  // touches nothing
    ring->hinge = std::make_unique<btGeneric6DofSpring2Constraint>(chassis, *ring->turret, btTransform::getIdentity(),
                                                                   btTransform::getIdentity());
    ring->hinge->setLinearLowerLimit(btVector3(0, 0, 0));
    ring->hinge->setLinearUpperLimit(btVector3(0, 0, 0));
    ring->hinge->setJointFeedback(&ring->feedback);
    bullet_.addConstraint(ring->hinge.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
    t.held_ring = std::move(ring);
    driveTurret(*t.held_ring->hinge, t);
  }
  ++t.held_ring->grips;
  return *t.held_ring->turret;
}

void Grips::setClosed(BodyId id, bool closed) {
  Turret& t = turrets_[id];
  if (closed == t.closed) return;
  t.closed = closed;
  if (!closed) {
    if (const Grip* g = gripOf(id)) {
      t.angle = turretAngle(id);
      release(static_cast<std::size_t>(g - grips_.data()));
    }
    return;
  }
  if (const auto other = ringAtJaw(id)) grip(id, *other);
}

void Grips::setTurret(BodyId id, TurretMode mode, double speed) {
  Turret& t = turrets_[id];
  if (mode == t.mode && speed == t.speed) return;
  t.mode = mode;
  t.speed = std::isfinite(speed) ? speed : 0.0;
  for (Grip& g : grips_)
    if (g.gripper == id) driveTurret(*g.joint, t);
  if (t.held_ring) driveTurret(*t.held_ring->hinge, t);
}

GripperState Grips::state(BodyId id) const {
  const Turret& t = turrets_[id];
  GripperState state;
  state.closed = t.closed;
  state.broke = t.broke;
  state.gripping = gripOf(id) != nullptr;
  state.turret_angle = turretAngle(id);
  state.turret_angle = std::remainder(state.turret_angle, 2 * M_PI);
  return state;
}

std::optional<BodyId> Grips::held(BodyId id) const {
  const Grip* g = gripOf(id);
  return g ? std::optional<BodyId>(g->held) : std::nullopt;
}

void MagnetHold::hold(btRigidBody& body) {
  joint_ = std::make_unique<btGeneric6DofSpring2Constraint>(body, btTransform::getIdentity());
  joint_->setLinearLowerLimit(btVector3(0, 0, 0));
  joint_->setLinearUpperLimit(btVector3(0, 0, 0));
  joint_->setAngularLowerLimit(btVector3(0, 0, 0));
  joint_->setAngularUpperLimit(btVector3(0, 0, 0));
  feedback_ = JointFeedback();  // none of the last hold's
  joint_->setJointFeedback(&feedback_);
  bullet_.addConstraint(joint_.get());
}

void MagnetHold::release() {
  if (!joint_) return;
  bullet_.removeConstraint(joint_.get());
  joint_.reset();
}

}  // namespace swarmsim::world
