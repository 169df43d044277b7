#pragma once
// A flying robot (eye-bot) as one Bullet rigid body: main rotor thrust, four
// ducted fans, air drag and the on-board flight controller that turns a
// FlightTarget into rotor and fan commands every physics sub-step; the
// ceiling magnet as a joint to the world; the battery the rotors drain.
// Internal to src/world (includes Bullet).
#include <array>
#include <memory>

#include "world/joint_feedback.h"
#include "world/rigid_robot.h"

namespace swarmsim::world {

class FlyingRobot final : public RigidRobot {
 public:
  // Adds the body to `world`, standing with its bottom at height `ground`.
  FlyingRobot(btDiscreteDynamicsWorld& world, const BodySpec& spec, const Pose2& start, double ground,
              int group, int mask, int user_index);
  ~FlyingRobot() override;  // lets go of the ceiling

  void setTarget(const FlightTarget& target) { target_ = target; }
  void setMagnet(bool on);
  // The flight controller sets rotor and fan forces, and the air drags.
  void applyForces(double dt, double gravity) override;
  // The battery drains; the magnet holds to the ceiling if it touches a
  // ferromagnetic part of it, and lets go when pulled harder than it holds.
  void afterStep(double dt, double gravity, const CeilingDefinition& ceiling) override;

  bool attached() const { return magnet_joint_ != nullptr; }
  double battery() const { return battery_; }
  // A fault: the rotors stop and the magnet lets go of the ceiling.
  void emptyBattery();
  double thrust() const { return actual_.thrust; }

 private:
  struct Forces {
    double thrust = 0;             // N along the body's axis
    std::array<double, 4> fans{};  // N, each tangential (CCW positive)
    btVector3 tilt_torque{0, 0, 0};  // N m, world frame, roll and pitch control
  };
  Forces commanded(double gravity) const;
  void attach();
  void detach();

  BodySpec spec_;
  btCylinderShapeZ hull_;
  FlightTarget target_;
  Forces actual_;      // after the rotors' and fans' lag
  double battery_;     // J
  bool magnet_on_ = false;
  bool may_attach_ = false;  // off after a pull-off, until the magnet leaves the ceiling
  std::unique_ptr<btGeneric6DofSpring2Constraint> magnet_joint_;
  JointFeedback magnet_feedback_;
};

}  // namespace swarmsim::world
