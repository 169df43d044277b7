#pragma once
// A flying robot (eye-bot) as one Bullet rigid body: main rotor thrust, four
// ducted fans, air drag and the on-board flight controller that turns a
// FlightTarget into rotor and fan commands every physics sub-step; the
// ceiling magnet as a joint to the world; the battery the rotors drain.
// Internal to src/world (includes Bullet).
#include <array>
#include <memory>

#include "world/grips.h"
#include "world/rigid_robot.h"

namespace swarmsim::world {

class FlyingRobot final : public RigidRobot, public FlightControl {
 public:
  // Adds the body to `context.bullet`, standing on the ground at `start`.
  FlyingRobot(const BodyContext& context, const BodySpec& spec, const Pose2& start, BodyId id);

  // A target that is not a number stops the rotors rather than the world.
  void setTarget(const FlightTarget& target) override;
  void setMagnet(bool on) override;
  // A fault: the rotors stop and the magnet lets go of the ceiling.
  void emptyBattery() override;
  FlightState state() const override;
  // The flight controller sets rotor and fan forces, and the air drags.
  void beforeSubStep(const SubStep& step) override;
  // The battery drains; the magnet holds to the ceiling if it touches a
  // ferromagnetic part of it, and lets go when pulled harder than it holds.
  void afterSubStep(const SubStep& step) override;
  // What its battery lost.
  double energyUsed(double before, double dt, const PowerSpec& power) const override;
  void* part(PartKind kind) override {
    return kind == PartKind::flight ? static_cast<FlightControl*>(this) : nullptr;
  }

 private:
  struct Forces {
    double thrust = 0;             // N along the body's axis
    std::array<double, 4> fans{};  // N, each tangential (CCW positive)
    btVector3 tilt_torque{0, 0, 0};  // N m, world frame, roll and pitch control
  };
  Forces commanded(double gravity) const;

  const TerrainDefinition& terrain_;  // for the altitude
  BodySpec spec_;
  btCylinderShapeZ hull_;
  FlightTarget target_;
  Forces actual_;      // after the rotors' and fans' lag
  double battery_;     // J
  bool magnet_on_ = false;
  bool may_attach_ = false;  // off after a pull-off, until the magnet leaves the ceiling
  MagnetHold magnet_;  // lets go of the ceiling before the body leaves the world
};

}  // namespace swarmsim::world
