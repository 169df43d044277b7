#pragma once
// A robot that is one Bullet rigid body, not on wheels: the eye-bot
// (FlyingRobot) and the hand-bot (ClimbingRobot). Its frame is at the centre
// of mass, `centre_height` above the body's bottom, axes as the body's; its
// hull is the derived class's, around that frame. Internal to src/world
// (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <memory>

#include "world/world.h"

namespace swarmsim::world {

class RigidRobot {
 public:
  virtual ~RigidRobot();  // removes the body from the world
  RigidRobot(const RigidRobot&) = delete;
  RigidRobot& operator=(const RigidRobot&) = delete;

  // Before the first sub-step of a control step.
  virtual void startControlStep() {}
  // Before every physics sub-step of `dt` seconds: the robot's own forces.
  virtual void applyForces(double dt, double gravity) = 0;
  // After every sub-step: what the step did to it (energy, joints to the
  // ceiling).
  virtual void afterStep(double dt, double gravity, const CeilingDefinition& ceiling) = 0;

  // J its motors did this control step (the hand-bot's winch).
  virtual double motorWork() const { return 0; }

  Vec3 position() const;  // the centre of its bottom
  Eigen::Quaterniond orientation() const;
  Vec3 velocity() const;
  double centreHeight() const { return centre_height_; }
  btRigidBody& body() { return *body_; }
  const btRigidBody& body() const { return *body_; }

 protected:
  RigidRobot(btDiscreteDynamicsWorld& world, double centre_height)
      : world_(world), centre_height_(centre_height) {}
  // Adds the body of `mass` with the hull `shape_` holds by now, standing
  // with its bottom at height `ground`.
  void addBody(const BodySpec& spec, double mass, const Vec3& inertia, const Pose2& start,
               double ground, int group, int mask, int user_index);

  btDiscreteDynamicsWorld& world_;
  btCompoundShape shape_{false, 2};

 private:
  double centre_height_;
  std::unique_ptr<btRigidBody> body_;
};

}  // namespace swarmsim::world
