#pragma once
// A robot that is one Bullet rigid body, not on wheels: the eye-bot
// (FlyingRobot) and the hand-bot (ClimbingRobot). Its frame is at the centre
// of mass, `centre_height` above the body's bottom, axes as the body's; its
// hull is the derived class's, around that frame. Internal to src/world
// (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <memory>

#include "world/body.h"

namespace swarmsim::world {

class RigidRobot : public Body {
 public:
  ~RigidRobot() override;  // removes the body from the world

  // Before every physics sub-step: the robot's own forces. After every
  // sub-step: what the step did to it (energy, joints to the ceiling).
  void beforeSubStep(const SubStep& step) override = 0;
  void afterSubStep(const SubStep& step) override = 0;

  Vec3 position() const override;  // the centre of its bottom
  Eigen::Quaterniond orientation() const override;
  Vec3 velocity() const;
  btRigidBody* rigidBody() override { return body_.get(); }
  double frameHeight() const override { return centre_height_; }  // at the centre of mass
  bool leavesTheFloor() const override { return true; }
  btRigidBody& body() { return *body_; }
  const btRigidBody& body() const { return *body_; }

 protected:
  RigidRobot(btDiscreteDynamicsWorld& world, double centre_height)
      : world_(world), centre_height_(centre_height) {}
  double centreHeight() const { return centre_height_; }
  // Adds the body of `mass` with the hull `shape_` holds by now, standing
  // with its bottom on the ground under `start`, with `id` as its user index.
  void addBody(const BodyContext& context, const BodySpec& spec, double mass, const Vec3& inertia,
               const Pose2& start, BodyId id);

  btDiscreteDynamicsWorld& world_;
  btCompoundShape shape_{false, 2};

 private:
  double centre_height_;
  std::unique_ptr<btRigidBody> body_;
};

}  // namespace swarmsim::world
