#pragma once
// What a robot body is made of, as the model loader derives it and the
// world builds it: plain figures, no physics engine and no World, so that
// everything above the world can read them.
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "world/articulated_spec.h"
#include "world/geometry.h"

namespace swarmsim::world {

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
  // Set: the body is the links and joints its URDF gives (at the dynamic
  // level of detail; at the kinematic one, the wheel fields above).
  std::shared_ptr<const ArticulatedSpec> articulated;
};

// Why a body on wheels cannot be built at the dynamic level of detail (its
// chassis, tracks and wheels would not fit together), or nothing when it
// can; checked when a scenario is prepared, so that no model reaches the
// world with a body that Bullet would simulate wrongly.
std::optional<std::string> dynamicWheeledProblem(const BodySpec& spec);

}  // namespace swarmsim::world
