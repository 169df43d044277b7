#pragma once
// A wheeled robot as Bullet rigid bodies: a chassis with two treels (a
// driven wheel in the middle of a track on each side). Internal to
// src/world (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <utility>
#include <vector>

#include "world/body.h"
#include "world/joint_feedback.h"

namespace swarmsim::world {

class DynamicWheeledRobot final : public Body, public DriveSensors {
 public:
  // Adds the bodies and constraints to `context.bullet`, the robot
  // standing on the ground at `start`. The chassis gets `id` as its user
  // index; every other part gets user index -1. The world's solver has
  // two friction directions (PhysicsSettings).
  DynamicWheeledRobot(const BodyContext& context, const BodySpec& spec, const Pose2& start, BodyId id);
  ~DynamicWheeledRobot() override;  // removes everything it added

  // Target rim speeds (m/s), already capped by the caller.
  void setWheelSpeeds(double left, double right) override;
  void startControlStep() override;
  // Before every physics sub-step: motor impulse limits are per step, so
  // they are scaled here.
  void beforeSubStep(const SubStep& step) override { applyMotors(step.dt); }
  // After every sub-step: adds the motor torques times the sub-step to the
  // control step's sums, which startControlStep() clears.
  void afterSubStep(const SubStep& step) override { measure(step.dt); }
  void endControlStep(double dt) override;
  DriveForces forces() const override { return forces_; }

  // The world's solver calls this with every contact manifold it is about
  // to solve: tracks drive their contacts, wheels keep one point on the
  // ground each (see the .cpp). The batch collects the sides whose tracks
  // touch static ground, for bindContactRows.
  struct Batch {
    std::vector<std::pair<DynamicWheeledRobot*, bool>> sides;  // the robot, left side?
  };
  static void prepareContacts(btPersistentManifold** manifolds, int count, Batch& batch);
  // And this once it has made its rows from them: those sides' motors find
  // their wheel's and track's rows, to share their torque by load.
  static void bindContactRows(Batch& batch, btConstraintArray& contact_rows, btConstraintArray& friction_rows);

  Vec3 position() const override;  // chassis centre of the footprint, on the ground
  Eigen::Quaterniond orientation() const override;
  btRigidBody* rigidBody() override { return chassis_.get(); }
  double frameHeight() const override { return spec_.wheel_radius; }  // the chassis' frame: axle height
  // J both motors gave their wheels and tracks this control step, braking
  // counted as work too (the motors are not regenerative).
  double motorWork() const override { return left_.work_sum + right_.work_sum; }
  // Its drive sensors, and its gripper if it has one.
  void* part(PartKind kind) override;

 private:
  class Axle;  // a wheel's hinge and motor (see the .cpp)
  // A wheel's or track's contact point in this sub-step's solve.
  struct Contact {
    const btManifoldPoint* point;
    int index;                         // its row among the solver's contacts, as expected
    const btSolverConstraint* normal;  // its rows in the solver
    btSolverConstraint* along;         // (tracks) friction along the belt
    double sign;                       // (tracks) +1: that friction pushes the chassis forwards
  };
  struct Side {
    std::unique_ptr<btRigidBody> wheel;
    std::unique_ptr<Axle> hinge;
    JointFeedback feedback;
    double target = 0;         // rim speed (m/s), + forwards
    double budget = 0;         // N m s the motor can give in this sub-step
    double torque_sum = 0;     // N m s, over this control step
    double work_sum = 0;       // J the motor gave, over this control step
    std::vector<Contact> wheel_contacts, track_contacts;  // this sub-step's
  };
  void applyMotors(double dt);
  void measure(double dt);
  void addWheel(Side& side, double y, int group);
  double spinOf(const Side& side) const;
  bool driveTrackContact(btManifoldPoint& point, bool chassis_is_a, const Side& side) const;
  void shareTorque(Side& side) const;
  template <class F>
  static void forEachSolvedContact(btPersistentManifold** manifolds, int count, F&& f);

  btDiscreteDynamicsWorld& world_;
  Grips& grips_;
  BodyId id_;
  BodySpec spec_;
  btCylinderShapeZ hull_;
  btCapsuleShapeX track_;
  btCompoundShape chassis_shape_{false, 3};
  btCylinderShape wheel_shape_;
  std::unique_ptr<btRigidBody> chassis_;  // its frame: on the axis, at axle height
  Side left_, right_;                     // left at body +y
  DriveForces forces_;                    // of the last control step
};

}  // namespace swarmsim::world
