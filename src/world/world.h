#pragma once
// The physical world of one run: arena walls, floor zones, lights and robot
// bodies, stepped by Bullet. This is the only part of swarmsim that includes
// Bullet; its public headers do not, so nothing above it can.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "world/geometry.h"
#include "world/world_definition.h"

namespace swarmsim::world {

using BodyId = std::uint32_t;

// How faithfully a robot body is simulated; the controller cannot tell.
enum class LevelOfDetail {
  kinematic,  // planar motion from wheel speeds, overlaps pushed apart
  dynamic,    // Bullet rigid bodies, wheel motors with torque limits, friction
};

// The ring around a body that other robots' grippers latch on to.
struct GrippableRing {
  bool present = false;
  double radius = 0.06;   // m, of its outer surface
  double height = 0.12;   // m, its centre above the floor
  double thickness = 0.012;  // m, top to bottom
};

// A gripper on a turret that turns about the body's vertical axis (dynamic
// bodies only). The jaw reaches `reach` from the axis, at `height`.
struct GripperSpec {
  bool present = false;
  double reach = 0.07;         // m, from the body's axis to the jaw
  double height = 0.12;        // m above the floor
  double break_force = 20;     // N: a grip pulled harder than this breaks
  double turret_speed = 1.0;   // rad/s, the turret motor's top speed
  double turret_torque = 0.5;  // N m, the turret motor's limit
};

// A flying body (eye-bot): a main rotor's thrust along the body's axis and
// four ducted fans in the horizontal plane through the centre of mass, under
// an on-board flight controller that tracks set-points (FlightTarget); a
// ceiling magnet on top; a battery the rotors drain. docs/physics.md,
// "Flight".
struct FlightSpec {
  bool present = false;
  double centre_height = 0.28;  // m, centre of mass above the body's bottom
  Vec3 inertia{0.035, 0.035, 0.03};  // kg m^2, principal, about the centre of mass
  double max_thrust = 20;       // N, main rotor
  double fan_force = 1.0;       // N, each fan, either way
  double fan_radius = 0.2;      // m, fans from the axis; each pushes tangentially
  double tilt_torque = 1.0;     // N m, the rotor's roll and pitch control, each axis
  double time_constant = 0.1;   // s, rotors' and fans' first-order lag
  double drag = 0.6;            // N per m/s of air speed
  double angular_drag = 0.05;   // N m per rad/s
  double max_speed = 0.5;       // m/s, horizontal, the flight controller's limit
  double max_climb = 0.3;       // m/s, vertical, the flight controller's limit
  // Energy: flying draws idle_power plus hover_power at hover thrust (rotor
  // power grows with thrust^1.5); attached with the rotors off, idle_power.
  double battery = 144'000;     // J (40 Wh)
  double idle_power = 20;       // W: electronics, 2 h on the ceiling
  double hover_power = 100;     // W: about 20 min of flight
  double magnet_force = 30;     // N: the magnet lets go of the ceiling above this
  double magnet_reach = 0.01;   // m: the magnet holds when the top is this close to the ceiling
};

// A climbing body's arms: a nose at the front of the upper body turns both
// arms together about the body's forward axis; each arm pushes its hand
// straight forward, the hand turns about the arm, and its claw, closed,
// grips the first thing its hand touches (an object or a shelf), as a joint
// that breaks above claw_force. Joints are driven to position targets at their speed and
// force limits. docs/physics.md, "Climbing".
struct ArmsSpec {
  bool present = false;
  double nose_height = 0.27;                 // m above the body's bottom: the nose's axis
  double arm_spacing = 0.2;                  // m between the hands' centres
  double min_reach = 0.2, max_reach = 0.35;  // m, a hand's centre ahead of the body's axis
  double nose_range = 1.57;                  // rad either way
  double nose_speed = 1.0, nose_torque = 3.0;  // rad/s, N m
  double arm_speed = 0.1, arm_force = 30;      // m/s, N
  double hand_speed = 2.0, hand_torque = 0.5;  // rad/s, N m
  double hand_mass = 0.15;                   // kg each, with its claw
  Vec3 hand_size{0.06, 0.06, 0.06};          // m
  double claw_force = 50;                    // N: a claw's hold breaks above this, more than its arm pushes
};

// What a robot spends besides its flight (a flying body's flight model
// drains its battery): its electronics, always, and its motors' mechanical
// work (wheels, winch) at an efficiency. docs/physics.md, "Energy".
struct PowerSpec {
  double idle = 0;                // W
  double motor_efficiency = 1.0;  // mechanical work over electrical energy, (0, 1]
};

// A climbing body (hand-bot): it stands on a round base, whose rim is its
// grippable ring, under a box-shaped upper body; a rope launcher on top
// shoots a rope straight up that sticks to a ferromagnetic ceiling, and a
// winch sets the rope's length, carrying the robot up to its tension limit;
// fans turn it about the rope. docs/physics.md, "Climbing".
struct ClimbingSpec {
  bool present = false;
  double centre_height = 0.15;       // m, centre of mass above the body's bottom
  Vec3 inertia{0.02, 0.02, 0.02};    // kg m^2, principal, about the centre of mass
  double base_height = 0.16;         // m: the base (BodySpec::radius) from the floor up
  double body_width = 0.3;           // m, the upper body across (y)
  double body_depth = 0.14;          // m, the upper body front to back (x)
  double rope_length = 3.0;          // m, all the rope there is
  double max_tension = 40;           // N: above this the winch slips and pays out
  double winch_speed = 0.1;          // m/s, winding in or paying out
  double rope_stiffness = 3000;      // N/m, the rope's stretch
  double rope_damping = 40;          // N per m/s of stretching
  double fan_torque = 0.05;          // N m about the rope, both fans at full speed
  ArmsSpec arms;
};

// A robot body: its footprint and mass, and what it moves with (wheels,
// flight, a rope) and grips with.
struct BodySpec {
  double radius = 0.058;           // m, footprint
  double height = 0.1;             // m
  double mass = 0.7;               // kg
  double wheel_radius = 0.02;      // m
  double wheel_separation = 0.1;   // m, between the wheels' contact points
  double wheel_width = 0.015;      // m
  double wheel_mass = 0.05;        // kg each
  double max_wheel_speed = 0.1;    // m/s at the rim
  double max_wheel_torque = 0.15;  // N m per wheel at rest (dynamic)
  // m/s at the rim where a motor's torque has fallen to 0 (dynamic): the
  // torque falls linearly with speed, as a DC motor's does. Infinite: an
  // ideal motor.
  double no_load_wheel_speed = std::numeric_limits<double>::infinity();
  double friction = 1.0;           // wheel-floor friction coefficient (dynamic)
  LevelOfDetail level_of_detail = LevelOfDetail::kinematic;
  GrippableRing ring;
  GripperSpec gripper;
  FlightSpec flight;  // present: a flying body; the wheel fields are unused
  ClimbingSpec climbing;  // present: a climbing body; the wheel fields are unused
  PowerSpec power;    // unused by a flying body, whose flight model drains its battery
};

// Why a body on wheels cannot be built at the dynamic level of detail (its
// chassis, tracks and wheels would not fit together), or nothing when it
// can; checked when a scenario is prepared, so that no model reaches the
// world with a body that Bullet would simulate wrongly.
std::optional<std::string> dynamicWheeledProblem(const BodySpec& spec);

// What a dynamic body's torque and traction sensors measure, averaged over
// the last control step. Zero for kinematic bodies.
struct DriveForces {
  double left_torque = 0, right_torque = 0;  // N m the motors apply to the wheels (+: forwards)
  Vec2 traction{0, 0};  // N, horizontal force of the grips on the body, body frame
  double turret_torque = 0;  // N m about the turret axis, from the grip it holds
};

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
  int gripped_by = 0;       // how many grippers hold this body's ring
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

// A link of a robot that the world moves as a body of its own: its frame's
// origin and axes in the world frame.
struct LinkPose {
  Vec3 position{0, 0, 0};
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct FlightState {
  Vec3 velocity{0, 0, 0};  // m/s, world frame
  double altitude = 0;     // m, bottom above the ground below it
  bool attached = false;   // the magnet holds it to the ceiling
  double battery = 0;      // J left
  double thrust = 0;       // N, the main rotor's now
};

// A body whose motion the physics has lost (src/world/motion_check.h).
struct MotionFault {
  BodyId body;
  std::string cause;  // e.g. "a joint is torn 0.12 m apart"
};

class World {
 public:
  explicit World(const WorldDefinition& definition);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldDefinition& definition() const;

  // Adds a robot body standing on the floor at `start`.
  BodyId addRobot(const BodySpec& spec, const Pose2& start);
  // Gives a dynamic body an impulse (N s) at its centre of mass; a
  // kinematic one has no momentum to change.
  void push(BodyId body, const Vec3& impulse);
  // Takes the body out of the world for good: nothing collides with it or
  // senses it any more; its id stays taken and its last pose readable.
  void removeBody(BodyId body);
  bool removed(BodyId body) const;
  // Every body's footprint centre on the floor, by BodyId, as of the last
  // step; valid until the next step() or addRobot().
  std::span<const Vec2> centres() const;

  // Wheel rim speeds (m/s), capped at the body's maximum; kept until changed.
  void setWheelSpeeds(BodyId body, double left, double right);

  // Gripper and turret (bodies with a GripperSpec, dynamic only; ignored
  // otherwise). Closing while the jaw touches another body's ring makes a
  // rigid joint there; opening releases it; it breaks above break_force.
  void setGripper(BodyId body, bool closed);
  void setTurret(BodyId body, TurretMode mode, double speed = 0);
  GripperState gripper(BodyId body) const;
  DriveForces driveForces(BodyId body) const;
  // The body that `body`'s gripper holds, if any.
  std::optional<BodyId> grippedBody(BodyId body) const;

  // Flying bodies (a FlightSpec; ignored for others). The target is held
  // until changed; the magnet, switched on, holds to a ferromagnetic ceiling
  // it touches (now or later) until switched off or pulled off.
  void setFlightTarget(BodyId body, const FlightTarget& target);
  void setMagnet(BodyId body, bool on);
  // The battery of a flying body is empty from now on (a fault); others have none.
  void emptyBattery(BodyId body);
  FlightState flight(BodyId body) const;
  // Climbing bodies (hand-bot); others ignore it and read as no rope.
  void setRope(BodyId body, const RopeCommand& command);
  RopeState rope(BodyId body) const;
  // Climbing bodies with arms; others ignore it and read as no arms.
  void setArms(BodyId body, const ArmsCommand& command);
  ArmsState arms(BodyId body) const;
  // The obstacle (an object, a shelf part) a claw of `body` holds, the left
  // hand's first; nothing when neither holds one.
  std::optional<std::size_t> heldObstacle(BodyId body) const;
  // Where hand `k` is ([0] left): its centre and orientation; the body's
  // pose for bodies without arms.
  Vec3 handPosition(BodyId body, int k) const;
  Eigen::Quaterniond handOrientation(BodyId body, int k) const;
  // The links that move on the body, for videos: a climbing body's arms have
  // three, in this order: the nose (its axis at the upper body's front, the
  // body's axes turned by the nose angle), the left hand and the right hand
  // (their centres and orientations, as handPosition and handOrientation).
  // Other bodies, and removed ones, have none.
  std::size_t movingLinkCount(BodyId body) const;
  LinkPose movingLink(BodyId body, std::size_t k) const;  // k < movingLinkCount(body)
  // Where and how the body was added: the frame its odometry starts from.
  const Pose2& startPose(BodyId body) const;

  // Advances one control step (definition().physics.control_step seconds).
  void step();
  double time() const;  // s since the start
  // As of the last step, each body whose state is not a number, that moves
  // or spins as no robot can, or whose joints (wheels, gripper, magnet,
  // arms) are torn apart: one per body, by id.
  std::vector<MotionFault> motionFaults() const;
  // J the body has spent so far: docs/physics.md, "Energy". A removed
  // body's stays what it was.
  double energyUsed(BodyId body) const;

  Pose2 pose(BodyId body) const;
  Vec3 position(BodyId body) const;
  Eigen::Quaterniond orientation(BodyId body) const;
  const BodySpec& spec(BodyId body) const;

  // --- Queries for sensors. All are read-only and exact (analytic). ---

  // Bodies whose footprint comes within `radius` of `centre`, `exclude`
  // left out; appends to `out` in an order fixed by the bodies' positions.
  void bodiesNear(const Vec2& centre, double radius, BodyId exclude,
                  std::vector<BodyId>& out) const;
  // Horizontal rays from the rim of `from` at `height` above its bottom,
  // along body-frame unit `directions`: distance from the rim to the first
  // wall, obstacle (objects, shelves' boards and posts) or body among
  // `candidates` (e.g. from bodiesNear), or `max_range` when none is closer.
  // out.size() == directions.size().
  void rimRayDistances(BodyId from, double height, std::span<const Vec2> directions,
                       double max_range, std::span<const BodyId> candidates,
                       std::span<double> out) const;
  // True when an arena wall crosses the straight line a-b.
  bool wallsBlock(const Vec2& a, const Vec2& b) const;
  // True when no arena wall crosses the line between two bodies' centres.
  bool inLineOfSight(BodyId a, BodyId b) const;
  // True when neither an arena wall (below its top) nor a fixed obstacle
  // (shelves' boards and posts, fixed objects) lies across the segment a-b;
  // touching a surface, as a point on it does, does not count.
  bool inLineOfSight(const Vec3& a, const Vec3& b) const;
  // The grey level of the floor at p: the topmost zone containing p, or the
  // arena floor.
  double groundAt(const Vec2& p) const;
  // The topmost zone containing p, or nullptr.
  const ZoneDefinition* zoneAt(const Vec2& p) const;
  // True when a disc of `radius` at `centre` lies inside the arena, clear
  // of the walls and of every body.
  bool isFree(const Vec2& centre, double radius) const;
  // The ground's height at p (m; terrain.h), negative in a trough.
  double groundHeight(const Vec2& p) const;

  // Loose obstacles, indexed as in definition().obstacles: their centre of
  // mass and orientation now, and what each is.
  Vec3 obstaclePosition(std::size_t index) const;
  Eigen::Quaterniond obstacleOrientation(std::size_t index) const;
  ObstacleRole obstacleRole(std::size_t index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::world
