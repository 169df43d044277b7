#pragma once
// The robot's side of the controller API: what sensors report and what
// actuators accept, as plain values. Nothing here knows about the simulator,
// so the same controller source can be compiled against a real robot's
// drivers that fill these structs. Angles are radians, counter-clockwise,
// 0 = the robot's front; distances are metres.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

#include "control/colour.h"

namespace swarmsim {

// One IR proximity sensor. value in [0, 1]: 0 = nothing within range,
// rising linearly to 1 at contact (value = 1 - d / range, d from the body).
struct ProximityReading {
  double angle;
  double value;
};

// One ambient light sensor. value >= 0, 0 when no light is within range or
// the light is behind the sensor (see docs/sensors.md for the curve).
struct LightReading {
  double angle;
  double value;
};

// One ground sensor under the base: the grey level of the floor under it,
// in [0, 1] (0 black, 1 white).
struct GroundReading {
  double value;
};

// A coloured LED seen by the omnidirectional camera.
struct CameraBlob {
  Colour colour;
  double angle;
  double distance;
};

inline constexpr std::size_t kMessageBytes = 10;
using Message = std::array<std::uint8_t, kMessageBytes>;

// A range-and-bearing packet from a robot in line of sight: where its
// emitter is from this robot's receiver, in the body frame.
struct RangeAndBearingPacket {
  double range;      // m, emitter to receiver
  double bearing;    // rad in the robot's horizontal plane
  double elevation;  // rad above that plane (+ up, - down)
  Message data;
};

// What the downward fish-eye camera (eye-bot) sees below.
enum class SeenKind : std::uint8_t {
  robot,   // a robot with its LEDs on
  object,  // a loose or fixed object
  shelf,   // a shelf's board
};
struct ImageBlob {
  SeenKind kind;
  Colour colour;  // the robot's LEDs; the object's or the shelf's paint
  // Position in the image, in [-1, 1]: x to the image's right, y to its top,
  // the image circle's rim the field of view's edge (equidistant fish-eye:
  // the distance from the centre grows with the angle off the optical axis).
  // With pan and tilt at 0 the top is the robot's front and the right its
  // right.
  double x, y;
  // m: where the line of sight meets the ground, from the point under the
  // camera, forward and left in the robot's heading frame: the estimate the
  // robot makes from its height above the ground and the direction. Taller
  // things read farther than they are; NaN when the line of sight does not
  // point below the horizon.
  double forward, left;
};
// What a hand-bot's nose or hand camera sees (a square pinhole image).
struct ViewBlob {
  SeenKind kind;
  Colour colour;  // the robot's LEDs; the object's or the shelf's paint
  // Position in the image, in [-1, 1] at the field of view's edges: x to
  // the image's right, y to its top (the nose's or the hand's up).
  double x, y;
  // Its apparent width over the image's: a robot's body, an object's
  // largest side, a shelf part's thickness. Grows as it comes closer.
  double size;
};
// Where the camera's pan-and-tilt head points (rad): pan about the body's
// vertical axis, counter-clockwise; tilt from straight down towards the pan
// direction (at pan 0, + looks forwards).
struct PanTiltReading {
  double pan = 0, tilt = 0;
};

// A robot above, seen by the upward camera: bearing and elevation of the
// centre of its bottom from the camera on top of this robot, body frame.
struct OverheadBlob {
  Colour colour;     // its LEDs; off when unlit
  double bearing;    // rad in the robot's horizontal plane
  double elevation;  // rad above that plane
};

// One reading of the rotating distance scanner.
struct ScanReading {
  double angle;     // rad, the ray's direction in the robot's horizontal plane
  double distance;  // m from the body's rim to what the ray hits; infinity: nothing within range
};

// The gripper on the rotating turret, as its own sensors see it.
struct GripperReading {
  double turret_angle = 0;  // rad from the robot's front, CCW
  bool closed = false;
  bool gripping = false;    // holds another robot's ring
  bool broke = false;       // a grip broke in the last control step
};

// The torque and traction sensors: external forces felt through the wheels,
// the gripper and the turret, averaged over the last control step.
struct ForceReading {
  double left_wheel_torque = 0;   // N m the left motor applies (+: forwards)
  double right_wheel_torque = 0;
  double traction_x = 0;          // N, pull of the grips on the body: x forwards,
  double traction_y = 0;          // y to the left
  double turret_torque = 0;       // N m about the turret axis from the grip it holds
};

// The altimeter (eye-bot): a range finder to the ground below and a
// barometer.
struct AltimeterReading {
  double altitude = 0;  // m from the robot's bottom to the ground below, up to the sensor's range
  double pressure = 0;  // Pa, falling with height
};

// The optical-flow sensor (eye-bot) and the odometry the flight controller
// integrates from it and the altimeter: the robot's pose in its odometry
// frame, whose origin is where the robot stood when it was switched on, x
// its front then, z up from that floor.
struct OpticalFlowReading {
  double forward = 0, left = 0;  // m/s over the ground, body frame
  double x = 0, y = 0, z = 0;    // m, odometry frame: the robot's bottom centre
  double yaw = 0;                // rad, odometry frame
};

// The hand-bot's rope launcher and winch.
struct RopeReading {
  bool attached = false;  // the rope's end holds to the ceiling
  bool missed = false;    // the last launch found no ferromagnetic ceiling within reach
  double length = 0;      // m paid out
  double tension = 0;     // N
};

// The hand-bot's arms: joint encoders, joint force and torque sensors, claws.
// Hands [0] left, [1] right.
struct HandReading {
  double reach = 0;        // m, the hand's centre ahead of the body's axis
  double angle = 0;        // rad about the arm
  double force = 0;        // N along the arm, + pushing out
  double torque = 0;       // N m about the arm
  bool claw_closed = false;
  bool gripping = false;   // the claw holds something
  bool claw_broke = false;  // its hold broke in the last control step
  bool touching = false;    // the claw's IR: the hand touches something
};
struct ArmsReading {
  double nose = 0;         // rad about the body's forward axis
  double nose_torque = 0;  // N m
  std::array<HandReading, 2> hands;
};

// Everything a controller may read in one control step. A span is empty, an
// optional unset, when the robot has no such sensor.
struct Readings {
  std::span<const ProximityReading> proximity;
  std::span<const LightReading> light;
  std::span<const GroundReading> ground;
  std::span<const CameraBlob> camera;
  std::span<const RangeAndBearingPacket> range_and_bearing;
  // IR sensors looking down at the rim: value 1 over ground level with the
  // wheels, falling to 0 over a hole at least their range deep.
  std::span<const ProximityReading> ground_proximity;
  std::optional<GripperReading> gripper;
  std::optional<ForceReading> forces;
  std::optional<int> gripped_by;  // the grippable ring: how many grippers hold it
  bool carrying_prey = false;     // the prey holder's own sensor
  std::string_view prey_type;     // the type of prey carried (its source's); empty: untyped or none
  std::optional<AltimeterReading> altimeter;
  std::optional<OpticalFlowReading> optical_flow;
  std::optional<double> battery;  // charge left, [0, 1]
  std::optional<bool> attached;   // the ceiling magnet holds the robot to the ceiling
  std::optional<RopeReading> rope;
  std::optional<ArmsReading> arms;
  std::span<const ImageBlob> downward_camera;
  std::optional<PanTiltReading> camera_pan_tilt;  // the downward camera's head
  std::span<const OverheadBlob> upward_camera;
  // The readings the scanner swept in the last control step (docs/sensors.md).
  std::span<const ScanReading> distance_scanner;
  std::span<const ViewBlob> nose_camera;                 // hand-bot
  std::array<std::span<const ViewBlob>, 2> hand_cameras;  // [0] left, [1] right
};

// What the flight controller (eye-bot) tracks; positions and headings in
// the odometry frame (OpticalFlowReading).
enum class FlightMode : std::uint8_t {
  off,       // rotors off: the robot rests on the floor, hangs from its magnet, or falls
  position,  // fly to (x, y, z), turn to yaw
  velocity,  // fly at (vx, vy, vz), turn to yaw
};

struct FlightCommand {
  FlightMode mode = FlightMode::off;
  double x = 0, y = 0, z = 0;     // m
  double vx = 0, vy = 0, vz = 0;  // m/s
  double yaw = 0;                 // rad
};

// The hand-bot's arm targets; joints move there at their speed limits.
struct HandCommand {
  double reach = 0;  // m, clamped to the model's range
  double angle = 0;  // rad about the arm
  bool claw_closed = false;  // closing on what the hand touches grips it
};
struct ArmsCommand {
  double nose = 0;  // rad about the body's forward axis, clamped to the model's range
  std::array<HandCommand, 2> hands;
};

// How the turret is driven.
enum class TurretDrive : std::uint8_t {
  locked,  // held at its angle: a gripped robot cannot swing about it
  free,    // turns freely with what it holds
  speed,   // turns at Commands::turret_speed
};

// How the prey holder should act this step (prey is an object the robot
// carries; see docs/scenario.md "Prey").
enum class PreyIntent : std::uint8_t {
  hold,     // keep what is carried, take nothing
  grab,     // take prey: from a source zone under the robot, or from a
            // touching robot that offers it
  release,  // offer carried prey: dropped if over a nest, else handed to a
            // touching robot that grabs
};

// Everything a controller may command in one control step. Commands are
// buffered: they take effect after every robot has decided.
struct Commands {
  double left_wheel_speed = 0.0;   // m/s at the rim, capped by the model
  double right_wheel_speed = 0.0;  // m/s at the rim, capped by the model
  Colour leds = colours::off;      // the whole LED ring
  PreyIntent prey = PreyIntent::hold;
  bool send_message = false;       // range and bearing: broadcast `message`
  Message message{};
  bool gripper_closed = false;     // closing on a touching ring grips it
  TurretDrive turret = TurretDrive::locked;
  double turret_speed = 0;         // rad/s, CCW, capped by the model (TurretDrive::speed)
  FlightCommand flight;            // capped by the model's flight controller limits
  bool magnet_on = false;          // the ceiling magnet: holds to a ferromagnetic ceiling it touches
  bool rope_launched = false;      // hand-bot: shoot the rope up (on each switch to true) and keep it; false lets go
  double rope_length = std::numeric_limits<double>::infinity();  // m, the winch's target
  double fans = 0;                 // hand-bot: [-1, 1] of the fans' torque, counter-clockwise from above
  ArmsCommand arms;
  // The downward camera's pan-and-tilt targets (rad, as PanTiltReading),
  // clamped to the model's limits and reached at its speed.
  double camera_pan = 0, camera_tilt = 0;
};

}  // namespace swarmsim
