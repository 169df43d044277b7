#pragma once
// A wheeled robot as Bullet rigid bodies: a chassis with two treels (a
// driven wheel in the middle of a track on each side). Internal to
// src/world (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <memory>

#include "world/world.h"

namespace swarmsim::world {

// Friction of every static body (floor, terrain, walls); parts that touch
// them scale theirs by it, since Bullet multiplies the two.
inline constexpr double kStaticFriction = 0.5;

class DynamicWheeledRobot {
 public:
  // Adds the bodies and constraints to `world`, the robot standing with
  // its footprint at height `ground`. The chassis gets `group`/`mask` as
  // collision filter and `user_index` (the BodyId) as its user index;
  // every other part gets user index -1. Also sets the world's solver modes
  // the robot needs (see the .cpp).
  DynamicWheeledRobot(btDiscreteDynamicsWorld& world, const WheeledBodySpec& spec,
                      const Pose2& start, double ground, int group, int mask, int user_index);
  ~DynamicWheeledRobot();  // removes everything it added
  DynamicWheeledRobot(const DynamicWheeledRobot&) = delete;
  DynamicWheeledRobot& operator=(const DynamicWheeledRobot&) = delete;

  // Target rim speeds (m/s), already capped by the caller.
  void setWheelSpeeds(double left, double right);
  // Called before every physics sub-step of length `dt` (s): motor impulse
  // limits are per step, so they are scaled here.
  void applyMotors(double dt);
  // Called after every sub-step: adds the wheel torques times `dt` to the
  // control step's sums, which startControlStep() clears.
  void measure(double dt);
  void startControlStep();

  // The world's solver calls this with every contact manifold it is about
  // to solve: tracks drive their contacts, wheels keep one point on the
  // ground each (see the .cpp).
  static void prepareContacts(btPersistentManifold** manifolds, int count);

  Vec3 position() const;  // chassis centre of the footprint, on the ground
  Eigen::Quaterniond orientation() const;
  btRigidBody& chassis();
  const btRigidBody& chassis() const;
  double leftTorqueSum() const { return left_.torque_sum; }  // N m s, this control step
  double rightTorqueSum() const { return right_.torque_sum; }

 private:
  struct Side {
    std::unique_ptr<btRigidBody> wheel;
    std::unique_ptr<btHingeConstraint> hinge;
    btJointFeedback feedback;
    double target = 0;      // rim speed (m/s), + forwards
    double spin = 0;        // wheel spin relative to the chassis (rad/s), + forwards
    double drive_force = 0; // N the motor can still deliver through the track
    double wheel_torque = 0;  // N m on the wheel in the last sub-step
    double torque_sum = 0;  // N m s, over this control step
    double track_load = 0;  // scratch: normal impulse on the track's contacts
  };
  void addWheel(Side& side, double y, int group);
  double spinOf(const Side& side) const;
  void rollWheelContacts(btPersistentManifold& m, const Side& side);
  void driveTrackContact(btManifoldPoint& point, bool chassis_is_a, const Side& side) const;
  template <class F>
  static void forEachTrackContact(btPersistentManifold** manifolds, int count, F&& f);

  btDiscreteDynamicsWorld& world_;
  WheeledBodySpec spec_;
  btCylinderShapeZ hull_;
  btCapsuleShapeX track_;
  btCompoundShape chassis_shape_{false, 3};
  btCylinderShape wheel_shape_;
  std::unique_ptr<btRigidBody> chassis_;  // its frame: on the axis, at axle height
  Side left_, right_;                     // left at body +y
  double substep_ = 0.01;  // s, the current physics sub-step
};

}  // namespace swarmsim::world
