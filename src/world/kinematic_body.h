#pragma once
// A wheeled body at the kinematic level of detail: planar motion from its
// wheel speeds; the world pushes such bodies out of each other and out of
// the walls (World::step), and Bullet's bodies meet it as an unmoving
// cylinder where it stands. Internal to src/world (includes Bullet).
#include "world/body.h"

namespace swarmsim::world {

class KinematicWheeledBody final : public Body {
 public:
  // Adds the cylinder to `context.bullet` with `user_index` (the BodyId).
  KinematicWheeledBody(const BodyContext& context, const BodySpec& spec, const Pose2& start, int user_index);
  ~KinematicWheeledBody() override;

  void setWheelSpeeds(double left, double right) override {
    left_ = left;
    right_ = right;
  }
  // Moves it on its wheels for `dt` seconds, and Bullet's cylinder with it.
  void drive(double dt);
  // Bullet's cylinder where the body is now.
  void sync();
  Vec2 centre() const { return {pose_.x, pose_.y}; }
  void moveTo(const Vec2& centre) {
    pose_.x = centre.x();
    pose_.y = centre.y();
  }

  Vec3 position() const override { return {pose_.x, pose_.y, 0}; }  // on the floor
  Eigen::Quaterniond orientation() const override;
  Pose2 pose() const override { return pose_; }

 private:
  btCollisionWorld& bullet_;
  double radius_, height_, wheel_separation_;
  btCylinderShapeZ shape_;
  btCollisionObject object_;
  Pose2 pose_;
  double left_ = 0, right_ = 0;
};

}  // namespace swarmsim::world
