#include "world/articulated_body.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btEmptyShape.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>

#include "world/bullet_conversions.h"
#include "world/rolling_contacts.h"

namespace swarmsim::world {

namespace {

// s: a position servo asks for the speed that would close its error in
// this time, capped at the joint's velocity limit. Five sub-steps of the
// default 0.01 s: shorter rings against Bullet's joint error correction,
// longer leaves a sagging arm visibly behind its target.
constexpr double kServoTime = 0.05;
// s: the servo's integral time, four of its proportional ones (no overshoot
// on the test arm).
constexpr double kIntegralTime = 0.2;
// rad or m: how far a speed servo's joint may fall behind where its speed
// would have taken it, before the servo lets go of the difference.
constexpr double kMaxLag = 0.05;

// m: a mesh's convex hull is this much larger than the mesh, enough for
// Bullet's contact search and below what a robot's motion shows.
constexpr double kHullMargin = 0.001;

btTransform toBullet(const Eigen::Isometry3d& t) {
  return btTransform(world::toBullet(Eigen::Quaterniond(t.rotation())), world::toBullet(Eigen::Vector3d(t.translation())));
}

// A frame at the joint whose axis `along` (0 x, 2 z) is the joint's axis.
Eigen::Isometry3d jointFrame(const Vec3& axis, int along) {
  const Vec3 from = along == 0 ? Vec3::UnitX() : Vec3::UnitZ();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond::FromTwoVectors(from, axis).toRotationMatrix();
  return t;
}

std::unique_ptr<btCollisionShape> bulletShape(const CollisionShape& c) {
  switch (c.kind) {
    case CollisionShape::Kind::box:
      return std::make_unique<btBoxShape>(world::toBullet(Vec3(c.size / 2)));
    case CollisionShape::Kind::cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(c.size.x(), c.size.x(), c.size.z() / 2));
    case CollisionShape::Kind::sphere:
      return std::make_unique<btSphereShape>(c.size.x());
    case CollisionShape::Kind::convex_hull: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Vec3& p : c.points) hull->addPoint(world::toBullet(p), false);
      hull->optimizeConvexHull();
      // Bullet pads a hull by its margin, 0.04 m unless told: a 4 cm wheel
      // stood on 8 cm and drove at twice its speed.
      hull->setMargin(kHullMargin);
      hull->recalcLocalAabb();
      return hull;
    }
  }
  return nullptr;
}

// Solver iterations for a body's joints, above the world's 10: a chain of
// light links converges slowly. The test arm (models/urdf/generic/arm5.urdf)
// at 10 sagged 0.09 rad at its wrist; with 0.5 kg at its tool, at 60 the
// wrist hung 0.45 rad low, at 100 it holds within 0.01 rad.
constexpr int kJointIterations = 100;

// In btCollisionObject::getUserIndex2() of a link that rolls (the child of
// a continuous joint with one convex collision: a wheel, a caster's wheel);
// the user pointer is its Link. (dynamic_robot.cpp's tags are 0x5357'0001
// and 0x5357'0002.)
constexpr int kRollingTag = 0x5357'0003;

double wrap(double angle) {
  while (angle > M_PI) angle -= 2 * M_PI;
  while (angle < -M_PI) angle += 2 * M_PI;
  return angle;
}

}  // namespace

ArticulatedBody::ArticulatedBody(const BodyContext& context, const BodySpec& spec, const Pose2& start, BodyId id)
    : world_(context.bullet), spec_(spec.articulated) {
  assert(spec_ && !spec_->links.empty() && spec_->joints.size() + 1 == spec_->links.size());
  const double ground = groundUnder(context, spec, start);
  const btTransform root(btQuaternion(btVector3(0, 0, 1), start.yaw),
                         btVector3(start.x, start.y, ground + spec_->root_height));
  links_.reserve(spec_->links.size());
  for (std::size_t k = 0; k < spec_->links.size(); ++k)
    addLink(spec_->links[k], root * toBullet(spec_->links[k].at_rest), k == 0 ? static_cast<int>(id) : -1);
  // A robot's links do not collide with each other, as in PyBullet's and
  // Gazebo's defaults: URDFs in the wild let neighbours overlap.
  for (std::size_t a = 0; a < links_.size(); ++a)
    for (std::size_t b = a + 1; b < links_.size(); ++b) {
      links_[a].body->setIgnoreCollisionCheck(links_[b].body.get(), true);
      links_[b].body->setIgnoreCollisionCheck(links_[a].body.get(), true);
    }
  // A chain (a joint below another) needs more solver iterations; joints on
  // the root alone (wheels) converge with the world's.
  in_chain_ = std::any_of(spec_->joints.begin(), spec_->joints.end(),
                          [](const ArticulatedJoint& j) { return j.parent != 0; });
  joints_.reserve(spec_->joints.size());
  for (const ArticulatedJoint& j : spec_->joints) addJoint(j);
  for (const ArticulatedJoint& j : spec_->joints) {
    if (j.kind != ArticulatedJoint::Kind::continuous) continue;
    const auto& collisions = spec_->links[j.child].collisions;
    if (collisions.size() != 1) continue;
    const auto tyre = tyreOf(collisions.front(), j.axis);
    if (!tyre) continue;
    // A hull is its margin larger than its mesh.
    const double rim = tyre->rim + (collisions.front().kind == CollisionShape::Kind::convex_hull ? kHullMargin : 0);
    Link& wheel = links_[j.child];
    wheel.tyre = std::make_unique<RoundTyre>(world::toBullet(j.axis), world::toBullet(tyre->middle), rim);
    wheel.body->setUserIndex2(kRollingTag);
    wheel.body->setUserPointer(&wheel);
  }
}

void ArticulatedBody::prepareContacts(btPersistentManifold** manifolds, int count) {
  for (int i = 0; i < count; ++i) {
    btPersistentManifold& m = *manifolds[i];
    if (m.getNumContacts() == 0) continue;
    for (const btCollisionObject* body : {m.getBody0(), m.getBody1()}) {
      if (body->getUserIndex2() != kRollingTag) continue;
      const btCollisionObject* other = body == m.getBody0() ? m.getBody1() : m.getBody0();
      const btCollisionShape* shape = other->getCollisionShape();
      // On convex ground and the floor, as a foot-bot's wheels (dynamic_robot.cpp).
      if (!other->isStaticObject() || !(shape->isConvex() || shape->getShapeType() == STATIC_PLANE_PROXYTYPE))
        continue;
      const auto* wheel = static_cast<const Link*>(body->getUserPointer());
      rollContacts(m, *body, *wheel->tyre, body->getWorldTransform() * wheel->inertial.inverse());
    }
  }
}

ArticulatedBody::~ArticulatedBody() {
  for (auto& j : joints_) world_.removeConstraint(j.constraint.get());
  for (auto& l : links_) world_.removeRigidBody(l.body.get());
}

void ArticulatedBody::addLink(const ArticulatedLink& spec, const btTransform& frame, int user_index) {
  Link link;
  link.inertial = toBullet(spec.inertial);
  link.shape = std::make_unique<btCompoundShape>(false, static_cast<int>(spec.collisions.size()));
  // The compound's frame is the centre of mass's: its children sit at their
  // origins seen from there.
  for (const CollisionShape& c : spec.collisions) {
    link.parts.push_back(bulletShape(c));
    link.shape->addChildShape(link.inertial.inverse() * toBullet(c.origin), link.parts.back().get());
  }
  if (spec.collisions.empty()) {
    link.parts.push_back(std::make_unique<btEmptyShape>());
    link.shape->addChildShape(btTransform::getIdentity(), link.parts.back().get());
  }
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass, nullptr, link.shape.get(), world::toBullet(spec.inertia));
  info.m_startWorldTransform = frame * link.inertial;
  info.m_friction = spec.friction;
  link.body = std::make_unique<btRigidBody>(info);
  link.body->setUserIndex(user_index);
  // Robots rest still for long spells; sleeping would freeze them there.
  link.body->setActivationState(DISABLE_DEACTIVATION);
  if (spec.collisions.empty()) link.body->setCollisionFlags(link.body->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
  world_.addRigidBody(link.body.get(), kMovingGroup, kMovingMask);
  links_.push_back(std::move(link));
}

void ArticulatedBody::addJoint(const ArticulatedJoint& spec) {
  Link& parent = links_[spec.parent];
  Link& child = links_[spec.child];
  Joint joint;
  joint.spec = &spec;
  const bool slides = spec.kind == ArticulatedJoint::Kind::prismatic;
  const Eigen::Isometry3d frame = jointFrame(spec.axis, slides ? 0 : 2);
  const btTransform in_parent = parent.inertial.inverse() * toBullet(spec.in_parent * frame);
  const btTransform in_child = child.inertial.inverse() * toBullet(frame);
  if (slides) {
    auto slider = std::make_unique<btSliderConstraint>(*parent.body, *child.body, in_parent, in_child, true);
    slider->setLowerLinLimit(spec.lower);
    slider->setUpperLinLimit(spec.upper);
    slider->setLowerAngLimit(0);
    slider->setUpperAngLimit(0);
    joint.constraint = std::move(slider);
  } else {
    auto hinge = std::make_unique<btHingeConstraint>(*parent.body, *child.body, in_parent, in_child);
    if (spec.kind == ArticulatedJoint::Kind::revolute) hinge->setLimit(spec.lower, spec.upper);
    joint.constraint = std::move(hinge);
  }
  if (in_chain_) joint.constraint->setOverrideNumSolverIterations(kJointIterations);
  joint.constraint->setJointFeedback(&joint.feedback);
  joints_.push_back(std::move(joint));
  // The feedback moved with the joint: point the constraint at its new place.
  joints_.back().constraint->setJointFeedback(&joints_.back().feedback);
  world_.addConstraint(joints_.back().constraint.get(), true);
}

std::size_t ArticulatedBody::joint(std::string_view name) const {
  std::size_t k = 0;
  while (k < joints_.size() && joints_[k].spec->name != name) ++k;
  return k;
}

void ArticulatedBody::drive(std::size_t k, JointDrive mode, double target) {
  Joint& j = joints_.at(k);
  if (mode != j.mode || target != j.target) j.integral = 0;
  if (mode != j.mode) j.reference = j.position;
  j.mode = std::isfinite(target) ? mode : JointDrive::off;
  j.target = std::isfinite(target) ? target : 0;
}

void ArticulatedBody::setWheelSpeeds(double left, double right) {
  for (const auto& [wheels, speed] : {std::pair{&spec_->left_wheels, left}, std::pair{&spec_->right_wheels, right}})
    for (const DrivenWheel& w : *wheels) drive(w.joint, JointDrive::velocity, w.sign * speed / w.radius);
}

btVector3 ArticulatedBody::worldAxis(const Joint& j) const {
  const btTransform& a = j.constraint->getRigidBodyA().getCenterOfMassTransform();
  if (j.spec->kind == ArticulatedJoint::Kind::prismatic) {
    const auto& slider = static_cast<const btSliderConstraint&>(*j.constraint);
    return a.getBasis() * slider.getFrameOffsetA().getBasis().getColumn(0);
  }
  const auto& hinge = static_cast<const btHingeConstraint&>(*j.constraint);
  return a.getBasis() * hinge.getAFrame().getBasis().getColumn(2);
}

double ArticulatedBody::velocity(const Joint& j) const {
  const btRigidBody& a = j.constraint->getRigidBodyA();
  const btRigidBody& b = j.constraint->getRigidBodyB();
  const btVector3 axis = worldAxis(j);
  if (j.spec->kind == ArticulatedJoint::Kind::prismatic)
    return (b.getLinearVelocity() - a.getLinearVelocity()).dot(axis);
  return (b.getAngularVelocity() - a.getAngularVelocity()).dot(axis);
}

double ArticulatedBody::rawPosition(const Joint& j) const {
  if (j.spec->kind == ArticulatedJoint::Kind::prismatic) {
    auto& slider = const_cast<btSliderConstraint&>(static_cast<const btSliderConstraint&>(*j.constraint));
    slider.calculateTransforms(slider.getRigidBodyA().getCenterOfMassTransform(),
                               slider.getRigidBodyB().getCenterOfMassTransform());
    return slider.getLinearPos();
  }
  // Bullet's hinge angle turns A's frame to B's the other way round from URDF.
  return -const_cast<btHingeConstraint&>(static_cast<const btHingeConstraint&>(*j.constraint)).getHingeAngle();
}

JointState ArticulatedBody::state(std::size_t k) const {
  const Joint& j = joints_.at(k);
  return {j.position, velocity(j), j.effort};
}

void ArticulatedBody::startControlStep() {
  work_ = 0;
  for (Joint& j : joints_) j.effort_sum = 0;
}

// Bullet's motors are velocity constraints whose impulse is capped per
// sub-step: the force limit times the sub-step. Friction and damping are
// such a motor too, holding the joint still up to friction + damping times
// its speed: as a force added after the fact, damping on a light link
// (damping x sub-step over inertia above 2) would blow it up.
void ArticulatedBody::applyMotor(Joint& j, double dt) {
  const ArticulatedJoint& s = *j.spec;
  const double speed_limit = s.velocity > 0 ? s.velocity : INFINITY;
  double speed = 0, force = s.friction + s.damping * std::abs(velocity(j));
  switch (j.mode) {
    case JointDrive::off:
    case JointDrive::effort:
      break;
    case JointDrive::position: {
      // A PI servo: the integral takes out the error a load leaves (the
      // solver's joints give a little under it), frozen while saturated.
      const double error = j.target - j.position;
      const double wanted = (error + j.integral / kIntegralTime) / kServoTime;
      speed = std::clamp(wanted, -speed_limit, speed_limit);
      if (speed == wanted) j.integral += error * dt;
      force = s.effort;
      break;
    }
    case JointDrive::velocity: {
      // A speed servo on the encoder, as a motor controller has: it follows
      // where the speed asked would have taken the joint, up to kMaxLag
      // behind (a stalled wheel does not wind it up). Bullet's motor alone
      // let a braked rover's wheels turn at 0.024 rad/s, and it crept.
      const double asked = std::clamp(j.target, -speed_limit, speed_limit);
      const double lag = std::clamp(j.reference - j.position, -kMaxLag, kMaxLag);
      speed = std::clamp(asked + lag / kServoTime, -speed_limit, speed_limit);
      j.reference = j.position + lag + asked * dt;
      force = s.effort;
      break;
    }
  }
  const bool motor = force > 0;
  const double push = j.mode == JointDrive::effort ? std::clamp(j.target, -s.effort, s.effort) : 0;
  btRigidBody& a = const_cast<btRigidBody&>(j.constraint->getRigidBodyA());
  btRigidBody& b = const_cast<btRigidBody&>(j.constraint->getRigidBodyB());
  const btVector3 axis = worldAxis(j);
  if (s.kind == ArticulatedJoint::Kind::prismatic) {
    auto& slider = static_cast<btSliderConstraint&>(*j.constraint);
    slider.setPoweredLinMotor(motor);
    slider.setTargetLinMotorVelocity(speed);
    slider.setMaxLinMotorForce(force);  // the slider scales it by the sub-step itself
    if (push != 0) {
      // At the joint, so that the pair of forces turns neither link.
      const btVector3 at = slider.getCalculatedTransformB().getOrigin();
      b.applyForce(axis * push, at - b.getCenterOfMassPosition());
      a.applyForce(-axis * push, at - a.getCenterOfMassPosition());
    }
  } else {
    auto& hinge = static_cast<btHingeConstraint&>(*j.constraint);
    // Its motor drives A's spin less B's: the child's speed is the opposite.
    hinge.enableAngularMotor(motor, -speed, force * dt);
    if (push != 0) {
      b.applyTorque(axis * push);
      a.applyTorque(-axis * push);
    }
  }
}

void ArticulatedBody::beforeSubStep(const SubStep& step) {
  for (Joint& j : joints_) applyMotor(j, step.dt);
}

void ArticulatedBody::afterSubStep(const SubStep& step) {
  for (Joint& j : joints_) {
    const double raw = rawPosition(j);
    if (j.spec->kind == ArticulatedJoint::Kind::continuous) {
      j.position += wrap(raw - j.last_angle);
      j.last_angle = raw;
    } else {
      j.position = raw;
    }
    // The constraint's push on the child along the axis: motor, limit and
    // friction together.
    const btVector3 axis = worldAxis(j);
    const double effort = j.spec->kind == ArticulatedJoint::Kind::prismatic
                              ? j.feedback.m_appliedForceBodyB.dot(axis)
                              : j.feedback.m_appliedTorqueBodyB.dot(axis);
    j.effort_sum += effort * step.dt;
    work_ += std::abs(effort * velocity(j)) * step.dt;
  }
}

void ArticulatedBody::endControlStep(double dt) {
  for (Joint& j : joints_) j.effort = j.effort_sum / dt;
}

LinkPose ArticulatedBody::frameOf(const Link& l) {
  const btTransform frame = l.body->getCenterOfMassTransform() * l.inertial.inverse();
  return {fromBullet(frame.getOrigin()), fromBullet(frame.getRotation())};
}

Vec3 ArticulatedBody::position() const {
  const LinkPose root = frameOf(links_.front());
  return root.position - root.orientation * Vec3(0, 0, spec_->root_height);
}

Eigen::Quaterniond ArticulatedBody::orientation() const { return frameOf(links_.front()).orientation; }

LinkPose ArticulatedBody::link(std::size_t k) const { return frameOf(links_.at(k + 1)); }

void* ArticulatedBody::part(PartKind kind) {
  return kind == PartKind::joints ? static_cast<JointControl*>(this) : nullptr;
}

}  // namespace swarmsim::world
