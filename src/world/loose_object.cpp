#include "world/loose_object.h"

#include "world/bullet_conversions.h"
#include "world/static_friction.h"

namespace swarmsim::world {

LooseObject::LooseObject(btDiscreteDynamicsWorld& bullet, const ObstacleDefinition& o, double ground)
    : bullet_(bullet), definition_(o) {
  if (o.cylinder)
    shape_ = std::make_unique<btCylinderShapeZ>(btVector3(o.size.x() / 2, o.size.x() / 2, o.size.z() / 2));
  else
    shape_ = std::make_unique<btBoxShape>(btVector3(o.size.x() / 2, o.size.y() / 2, o.size.z() / 2));
  btVector3 inertia(0, 0, 0);
  if (o.mass > 0) shape_->calculateLocalInertia(o.mass, inertia);
  const double base = o.elevation > 0 ? o.elevation : ground;
  btRigidBody::btRigidBodyConstructionInfo info(o.mass, nullptr, shape_.get(), inertia);
  info.m_startWorldTransform = btTransform(btQuaternion(btVector3(0, 0, 1), o.yaw),
                                           btVector3(o.position.x(), o.position.y(), base + o.size.z() / 2));
  info.m_friction = o.friction / kStaticFriction;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setUserIndex(-1);
  body_->setActivationState(DISABLE_DEACTIVATION);
  bullet_.addRigidBody(body_.get());
}

LooseObject::~LooseObject() { bullet_.removeRigidBody(body_.get()); }

Vec3 LooseObject::centre() const { return fromBullet(body_->getWorldTransform().getOrigin()); }

Vec3 LooseObject::position() const {
  const btTransform& t = body_->getWorldTransform();
  return fromBullet(t.getOrigin() - t.getBasis().getColumn(2) * frameHeight());
}

Eigen::Quaterniond LooseObject::orientation() const {
  return fromBullet(body_->getWorldTransform().getRotation());
}

Crossing LooseObject::crossing(const Vec3& origin, const Vec3& dir) const {
  const btTransform& t = body_->getWorldTransform();
  const Vec3 o = fromBullet(t.invXform(toBullet(origin)));
  const Vec3 d = fromBullet(t.getBasis().transpose() * toBullet(dir));
  return definition_.cylinder ? lineThroughCylinder(o, d, definition_.size.x() / 2, definition_.size.z() / 2)
                              : lineThroughBox(o, d, definition_.size / 2);
}

}  // namespace swarmsim::world
