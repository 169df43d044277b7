#pragma once
// A wheeled robot as Bullet rigid bodies: a chassis, two motorised wheels on
// hinges and passive casters. Internal to src/world (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <memory>

#include "world/world.h"

namespace swarmsim::world {

class DynamicWheeledRobot {
 public:
  // Adds the bodies and constraints to `world`. The chassis gets
  // `group`/`mask` as collision filter and `user_index` (the BodyId) as
  // its user index; every other part gets user index -1. Also switches the
  // world's solver to two friction directions per contact (see the .cpp).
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
  struct Wheel {
    std::unique_ptr<btRigidBody> body;
    std::unique_ptr<btHingeConstraint> hinge;
    double target = 0;  // hinge motor velocity (rad/s), sign as Bullet wants it
  };
  void addWheel(Wheel& wheel, double side, double friction, int group);
  void moveFloorContactUnder(Wheel& wheel);

  btDiscreteDynamicsWorld& world_;
  WheeledBodySpec spec_;
  btCylinderShapeZ hull_;
  btSphereShape caster_;
  btCompoundShape chassis_shape_{false, 3};
  btCylinderShape wheel_shape_;
  std::unique_ptr<btRigidBody> chassis_;  // its frame: on the axis, at axle height
  Wheel left_, right_;                    // left at body +y
  btBroadphaseProxy* floor_ = nullptr;    // the world's floor plane, if it has one
  btManifoldArray manifolds_;             // scratch for moveFloorContactUnder
};

}  // namespace swarmsim::world
