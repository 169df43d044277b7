#include "world/kinematic_body.h"

#include <cmath>

namespace swarmsim::world {

namespace {

// Kinematic robots never pair with walls in the broadphase: their wall
// contacts are resolved exactly against the outline.
constexpr int kKinematicGroup = btBroadphaseProxy::KinematicFilter;
constexpr int kKinematicMask = btBroadphaseProxy::KinematicFilter | btBroadphaseProxy::DefaultFilter;
// m, AABB inflation: the pairs found once per step still cover the small
// moves of the world's resolution passes.
constexpr double kPairMargin = 0.02;

Pose2 integrateDifferentialDrive(const Pose2& p, double left, double right, double separation,
                                 double dt) {
  const double v = (left + right) / 2;
  const double w = (right - left) / separation;
  Pose2 next = p;
  if (std::abs(w * dt) < 1e-9) {
    next.x += v * std::cos(p.yaw) * dt;
    next.y += v * std::sin(p.yaw) * dt;
  } else {
    next.yaw = p.yaw + w * dt;
    next.x += v / w * (std::sin(next.yaw) - std::sin(p.yaw));
    next.y -= v / w * (std::cos(next.yaw) - std::cos(p.yaw));
  }
  // One step turns far less than a full turn: one correction wraps it.
  if (next.yaw > M_PI) next.yaw -= 2 * M_PI;
  if (next.yaw < -M_PI) next.yaw += 2 * M_PI;
  return next;
}

}  // namespace

KinematicWheeledBody::KinematicWheeledBody(const BodyContext& context, const BodySpec& spec,
                                           const Pose2& start, int user_index)
    : bullet_(context.bullet),
      radius_(spec.radius),
      height_(spec.height),
      wheel_separation_(spec.wheel_separation),
      shape_(btVector3(spec.radius, spec.radius, spec.height / 2)),
      pose_(start) {
  object_.setCollisionShape(&shape_);
  object_.setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT);
  object_.setUserIndex(user_index);
  bullet_.addCollisionObject(&object_, kKinematicGroup, kKinematicMask);
}

KinematicWheeledBody::~KinematicWheeledBody() { bullet_.removeCollisionObject(&object_); }

void KinematicWheeledBody::drive(double dt) {
  pose_ = integrateDifferentialDrive(pose_, left_, right_, wheel_separation_, dt);
  sync();
}

void KinematicWheeledBody::sync() {
  // A Z cylinder looks the same at every yaw: only its position matters.
  object_.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(pose_.x, pose_.y, height_ / 2)));
  const double reach = radius_ + kPairMargin;
  bullet_.getBroadphase()->setAabb(object_.getBroadphaseHandle(), btVector3(pose_.x - reach, pose_.y - reach, 0),
                                   btVector3(pose_.x + reach, pose_.y + reach, height_), bullet_.getDispatcher());
}

Eigen::Quaterniond KinematicWheeledBody::orientation() const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(pose_.yaw, Vec3::UnitZ()));
}

}  // namespace swarmsim::world
