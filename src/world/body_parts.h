#pragma once
// The parts through which kind-specific commands and readings reach a
// body: a kind of body offers some of them, and World::part<P>(id) finds
// one (nullptr when the body has none or has left the world). No physics
// engine here.
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

#include "world/geometry.h"

namespace swarmsim::world {

using BodyId = std::uint32_t;

// One per part below: what World::part<P> asks a body for.
enum class PartKind : std::uint8_t { gripper, drive, flight, rope, arms, joints };

// How a turret is driven.
enum class TurretMode : std::uint8_t {
  locked,  // held at its angle (a grip holds it too)
  free,    // turns freely: a grip does not hold it
  speed,   // turns at a target speed (rad/s), up to the motor's limits
};

// A gripper's state as its own sensors see it.
struct GripperState {
  double turret_angle = 0;  // rad, CCW from the body's front
  bool closed = false;
  bool gripping = false;    // holds another body's ring
  bool broke = false;       // a grip broke in the last control step
};

// A gripper on a turret (dynamic wheeled bodies with a GripperSpec).
// Closing while the jaw touches another body's ring makes a rigid joint
// there; opening releases it; it breaks above break_force.
class GripperControl {
 public:
  static constexpr PartKind kKind = PartKind::gripper;
  virtual void setClosed(bool closed) = 0;
  virtual void setTurret(TurretMode mode, double speed) = 0;
  virtual GripperState state() const = 0;
  // The body whose ring it holds, if any.
  virtual std::optional<BodyId> held() const = 0;

 protected:
  virtual ~GripperControl() = default;
};

// What a dynamic body's torque and traction sensors measure, averaged over
// the last control step.
struct DriveForces {
  double left_torque = 0, right_torque = 0;  // N m the motors apply to the wheels (+: forwards)
  Vec2 traction{0, 0};  // N, horizontal force of the grips on the body, body frame
  double turret_torque = 0;  // N m about the turret axis, from the grip it holds
};

// A dynamic wheeled body's torque and traction sensors.
class DriveSensors {
 public:
  static constexpr PartKind kKind = PartKind::drive;
  virtual DriveForces forces() const = 0;

 protected:
  virtual ~DriveSensors() = default;
};

// What a flying body's flight controller tracks, in the world frame: the
// body frame's origin (the centre of its bottom) and heading.
struct FlightTarget {
  enum class Mode : std::uint8_t {
    off,       // rotors and fans off: the body rests, hangs or falls
    position,  // fly to `position`, turn to `yaw`
    velocity,  // fly at `velocity` (m/s), turn to `yaw`
  };
  Mode mode = Mode::off;
  Vec3 position{0, 0, 0};
  Vec3 velocity{0, 0, 0};
  double yaw = 0;  // rad
};

// A flying body's state as its own instruments see it.
struct FlightState {
  Vec3 velocity{0, 0, 0};  // m/s, world frame
  double altitude = 0;     // m, bottom above the ground below it
  bool attached = false;   // the magnet holds it to the ceiling
  double battery = 0;      // J left
  double thrust = 0;       // N, the main rotor's now
};

// A flying body's flight controller, ceiling magnet and battery. The
// target is held until changed; the magnet, switched on, holds to a
// ferromagnetic ceiling it touches (now or later) until switched off or
// pulled off.
class FlightControl {
 public:
  static constexpr PartKind kKind = PartKind::flight;
  virtual void setTarget(const FlightTarget& target) = 0;
  virtual void setMagnet(bool on) = 0;
  // The battery is empty from now on (a fault).
  virtual void emptyBattery() = 0;
  virtual FlightState state() const = 0;

 protected:
  virtual ~FlightControl() = default;
};

// What a climbing body's rope launcher and winch are told.
struct RopeCommand {
  bool launched = false;  // shoot the rope (once per switch to true) and keep it; false lets go
  double length = std::numeric_limits<double>::infinity();  // m, the winch's target
  double fans = 0;  // [-1, 1] of the fans' torque, counter-clockwise seen from above
};

struct RopeState {
  bool attached = false;  // the rope's end holds to the ceiling
  bool missed = false;    // the last launch found no ferromagnetic ceiling within the rope's length
  double length = 0;      // m, rope paid out, 0 when not attached
  double tension = 0;     // N, averaged over the last control step
};

// A climbing body's rope launcher, winch and fans.
class RopeControl {
 public:
  static constexpr PartKind kKind = PartKind::rope;
  virtual void command(const RopeCommand& command) = 0;
  virtual RopeState state() const = 0;

 protected:
  virtual ~RopeControl() = default;
};

// Targets for a climbing body's arms; hands [0] left, [1] right.
struct ArmCommand {
  double reach = 0;   // m, clamped to [min_reach, max_reach]
  double hand = 0;    // rad about the arm, right-handed about the forward axis
  bool claw_closed = false;  // closed, it grips the first thing the hand touches
};
struct ArmsCommand {
  double nose = 0;  // rad, right-handed about the body's forward axis: + raises the left hand
  std::array<ArmCommand, 2> arms;
};

// What the arms' encoders, force sensors and claws tell.
struct ArmState {
  double reach = 0, hand = 0;  // m, rad
  double force = 0;            // N along the arm, + pushing the hand out
  double hand_torque = 0;      // N m about the arm
  bool claw_closed = false;
  bool gripping = false;       // the claw holds something
  bool claw_broke = false;     // its hold broke in the last control step
  bool touching = false;       // the claw's IR: the hand touches something
};
struct ArmsState {
  double nose = 0;         // rad
  double nose_torque = 0;  // N m about the forward axis
  std::array<ArmState, 2> arms;
};

// How a joint's motor is driven (JointControl).
enum class JointDrive : std::uint8_t {
  off,       // no motor: the joint's friction and damping only
  position,  // to a target (rad or m) at up to its velocity limit
  velocity,  // at a target (rad/s or m/s)
  effort,    // with a target force (N m or N)
};

// What a joint's encoder and force sensor tell.
struct JointState {
  double position = 0;  // rad or m from the URDF's zero
  double velocity = 0;  // rad/s or m/s
  double effort = 0;    // N m or N along the axis, averaged over the last control step
};

// The movable joints of an articulated body (ArticulatedSpec), by the
// spec's index; every motor capped at its joint's effort and velocity.
class JointControl {
 public:
  static constexpr PartKind kKind = PartKind::joints;
  virtual std::size_t jointCount() const = 0;
  // The index of the joint of that name, or jointCount().
  virtual std::size_t joint(std::string_view name) const = 0;
  // Held until changed.
  virtual void drive(std::size_t joint, JointDrive mode, double target) = 0;
  virtual JointState state(std::size_t joint) const = 0;

 protected:
  virtual ~JointControl() = default;
};

// A link of a robot that the world moves as a body of its own: its frame's
// origin and axes in the world frame.
struct LinkPose {
  Vec3 position{0, 0, 0};
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// A climbing body's arms (an ArmsSpec).
class ArmsControl {
 public:
  static constexpr PartKind kKind = PartKind::arms;
  virtual void command(const ArmsCommand& command) = 0;
  virtual ArmsState state() const = 0;
  // The obstacle (an object, a shelf part) a claw holds, the left hand's
  // first; nothing when neither holds one.
  virtual std::optional<std::size_t> heldObstacle() const = 0;
  // Hand k ([0] left): its centre and orientation.
  virtual LinkPose hand(int k) const = 0;

 protected:
  virtual ~ArmsControl() = default;
};

}  // namespace swarmsim::world
