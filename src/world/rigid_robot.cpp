#include "world/rigid_robot.h"

#include "world/bullet_conversions.h"

namespace swarmsim::world {

RigidRobot::~RigidRobot() {
  if (body_) world_.removeRigidBody(body_.get());
}

void RigidRobot::addBody(const BodyContext& context, const BodySpec& spec, double mass, const Vec3& inertia,
                         const Pose2& start, BodyId id) {
  const double ground = groundUnder(context, spec, start);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, &shape_, toBullet(inertia));
  info.m_startWorldTransform = btTransform(btQuaternion(btVector3(0, 0, 1), start.yaw),
                                           btVector3(start.x, start.y, ground + centre_height_));
  info.m_friction = spec.friction;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setUserIndex(static_cast<int>(id));
  body_->setActivationState(DISABLE_DEACTIVATION);
  world_.addRigidBody(body_.get(), kMovingGroup, kMovingMask);
}

Vec3 RigidRobot::position() const {
  const btTransform& t = body_->getCenterOfMassTransform();
  return fromBullet(t.getOrigin() - t.getBasis().getColumn(2) * centre_height_);
}

Eigen::Quaterniond RigidRobot::orientation() const {
  return fromBullet(body_->getCenterOfMassTransform().getRotation());
}

Vec3 RigidRobot::velocity() const { return fromBullet(body_->getLinearVelocity()); }

}  // namespace swarmsim::world
