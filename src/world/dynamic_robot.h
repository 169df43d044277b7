#pragma once
// A wheeled robot as Bullet rigid bodies: a chassis, two motorised wheels on
// hinges and passive casters. Internal to src/world (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "world/world.h"

namespace swarmsim::world {

class DynamicWheeledRobot {
 public:
  // Adds the bodies and constraints to `world`. The chassis gets
  // `group`/`mask` as collision filter and `user_index` (the BodyId) as
  // its user index; every other part gets user index -1.
  DynamicWheeledRobot(btDiscreteDynamicsWorld& world, const WheeledBodySpec& spec,
                      const Pose2& start, int group, int mask, int user_index);
  ~DynamicWheeledRobot();  // removes everything it added
  DynamicWheeledRobot(const DynamicWheeledRobot&) = delete;
  DynamicWheeledRobot& operator=(const DynamicWheeledRobot&) = delete;

  // Target rim speeds (m/s), already capped by the caller.
  void setWheelSpeeds(double left, double right);
  // Called before every physics sub-step of length `dt` (s): motor impulse
  // limits are per step, so they are scaled here.
  void applyMotors(double dt);

  Vec3 position() const;  // chassis centre of the footprint, on the floor
  Eigen::Quaterniond orientation() const;
  const btCollisionObject* chassis() const;

 private:
  btDiscreteDynamicsWorld& world_;
  WheeledBodySpec spec_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMotionState>> motion_states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;  // [0] = chassis
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
  btHingeConstraint* left_ = nullptr;
  btHingeConstraint* right_ = nullptr;
  double left_target_ = 0, right_target_ = 0;
};

}  // namespace swarmsim::world
