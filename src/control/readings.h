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
#include <tuple>
#include <vector>

#include "colour.h"
#include "fields.h"

namespace swarmsim {

// One IR proximity sensor. value in [0, 1]: 0 = nothing within range,
// rising linearly to 1 at contact (value = 1 - d / range, d from the body).
struct ProximityReading {
  double angle;
  double value;
  static constexpr auto fields() {
    return std::tuple{field("angle", &ProximityReading::angle),
        field("value", &ProximityReading::value)};
  }
};

// One ambient light sensor. value >= 0, 0 when no light is within range or
// the light is behind the sensor (see docs/sensors.md for the curve).
struct LightReading {
  double angle;
  double value;
  static constexpr auto fields() {
    return std::tuple{field("angle", &LightReading::angle), field("value", &LightReading::value)};
  }
};

// One ground sensor under the base: the grey level of the floor under it,
// in [0, 1] (0 black, 1 white).
struct GroundReading {
  double value;
  static constexpr auto fields() {
    return std::tuple{field("value", &GroundReading::value)};
  }
};

// A coloured LED seen by the omnidirectional camera.
struct CameraBlob {
  Colour colour;
  double angle;
  double distance;
  static constexpr auto fields() {
    return std::tuple{field("colour", &CameraBlob::colour), field("angle", &CameraBlob::angle),
        field("distance", &CameraBlob::distance)};
  }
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
  static constexpr auto fields() {
    return std::tuple{field("range", &RangeAndBearingPacket::range),
        field("bearing", &RangeAndBearingPacket::bearing),
        field("elevation", &RangeAndBearingPacket::elevation),
        field("data", &RangeAndBearingPacket::data)};
  }
};

// What the downward fish-eye camera (eye-bot) sees below.
enum class SeenKind : std::uint8_t {
  robot,   // a robot with its LEDs on
  object,  // a loose or fixed object
  shelf,   // a shelf's board
};
constexpr std::array<std::string_view, 3> enumeratorNames(SeenKind) {
  return {"robot", "object", "shelf"};
}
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
  static constexpr auto fields() {
    return std::tuple{field("kind", &ImageBlob::kind), field("colour", &ImageBlob::colour),
        field("x", &ImageBlob::x), field("y", &ImageBlob::y), field("forward", &ImageBlob::forward),
        field("left", &ImageBlob::left)};
  }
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
  static constexpr auto fields() {
    return std::tuple{field("kind", &ViewBlob::kind), field("colour", &ViewBlob::colour),
        field("x", &ViewBlob::x), field("y", &ViewBlob::y), field("size", &ViewBlob::size)};
  }
};
// Where the camera's pan-and-tilt head points (rad): pan about the body's
// vertical axis, counter-clockwise; tilt from straight down towards the pan
// direction (at pan 0, + looks forwards).
struct PanTiltReading {
  double pan = 0, tilt = 0;
  static constexpr auto fields() {
    return std::tuple{field("pan", &PanTiltReading::pan), field("tilt", &PanTiltReading::tilt)};
  }
};

// A robot above, seen by the upward camera: bearing and elevation of the
// centre of its bottom from the camera on top of this robot, body frame.
struct OverheadBlob {
  Colour colour;     // its LEDs; off when unlit
  double bearing;    // rad in the robot's horizontal plane
  double elevation;  // rad above that plane
  static constexpr auto fields() {
    return std::tuple{field("colour", &OverheadBlob::colour),
        field("bearing", &OverheadBlob::bearing), field("elevation", &OverheadBlob::elevation)};
  }
};

// One reading of the rotating distance scanner.
struct ScanReading {
  double angle;     // rad, the ray's direction in the robot's horizontal plane
  double distance;  // m from the body's rim to what the ray hits; infinity: nothing within range
  static constexpr auto fields() {
    return std::tuple{field("angle", &ScanReading::angle),
        field("distance", &ScanReading::distance)};
  }
};

// The gripper on the rotating turret, as its own sensors see it.
struct GripperReading {
  double turret_angle = 0;  // rad from the robot's front, CCW
  bool closed = false;
  bool gripping = false;    // holds another robot's ring
  bool broke = false;       // a grip broke in the last control step
  static constexpr auto fields() {
    return std::tuple{field("turret_angle", &GripperReading::turret_angle),
        field("closed", &GripperReading::closed), field("gripping", &GripperReading::gripping),
        field("broke", &GripperReading::broke)};
  }
};

// The torque and traction sensors: external forces felt through the wheels,
// the gripper and the turret, averaged over the last control step.
struct ForceReading {
  double left_wheel_torque = 0;   // N m the left motor applies (+: forwards)
  double right_wheel_torque = 0;
  double traction_x = 0;          // N, pull of the grips on the body: x forwards,
  double traction_y = 0;          // y to the left
  double turret_torque = 0;       // N m about the turret axis from the grip it holds
  static constexpr auto fields() {
    return std::tuple{field("left_wheel_torque", &ForceReading::left_wheel_torque),
        field("right_wheel_torque", &ForceReading::right_wheel_torque),
        field("traction_x", &ForceReading::traction_x),
        field("traction_y", &ForceReading::traction_y),
        field("turret_torque", &ForceReading::turret_torque)};
  }
};

// The altimeter (eye-bot): a range finder to the ground below and a
// barometer.
struct AltimeterReading {
  double altitude = 0;  // m from the robot's bottom to the ground below, up to the sensor's range
  double pressure = 0;  // Pa, falling with height
  static constexpr auto fields() {
    return std::tuple{field("altitude", &AltimeterReading::altitude),
        field("pressure", &AltimeterReading::pressure)};
  }
};

// The optical-flow sensor (eye-bot) and the odometry the flight controller
// integrates from it and the altimeter: the robot's pose in its odometry
// frame, whose origin is where the robot stood when it was switched on, x
// its front then, z up from that floor.
struct OpticalFlowReading {
  double forward = 0, left = 0;  // m/s over the ground, body frame
  double x = 0, y = 0, z = 0;    // m, odometry frame: the robot's bottom centre
  double yaw = 0;                // rad, odometry frame
  static constexpr auto fields() {
    return std::tuple{field("forward", &OpticalFlowReading::forward),
        field("left", &OpticalFlowReading::left), field("x", &OpticalFlowReading::x),
        field("y", &OpticalFlowReading::y), field("z", &OpticalFlowReading::z),
        field("yaw", &OpticalFlowReading::yaw)};
  }
};

// The hand-bot's rope launcher and winch.
struct RopeReading {
  bool attached = false;  // the rope's end holds to the ceiling
  bool missed = false;    // the last launch found no ferromagnetic ceiling within reach
  double length = 0;      // m paid out
  double tension = 0;     // N
  static constexpr auto fields() {
    return std::tuple{field("attached", &RopeReading::attached),
        field("missed", &RopeReading::missed), field("length", &RopeReading::length),
        field("tension", &RopeReading::tension)};
  }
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
  static constexpr auto fields() {
    return std::tuple{field("reach", &HandReading::reach), field("angle", &HandReading::angle),
        field("force", &HandReading::force), field("torque", &HandReading::torque),
        field("claw_closed", &HandReading::claw_closed), field("gripping", &HandReading::gripping),
        field("claw_broke", &HandReading::claw_broke), field("touching", &HandReading::touching)};
  }
};
struct ArmsReading {
  double nose = 0;         // rad about the body's forward axis
  double nose_torque = 0;  // N m
  std::array<HandReading, 2> hands;
  static constexpr auto fields() {
    return std::tuple{field("nose", &ArmsReading::nose),
        field("nose_torque", &ArmsReading::nose_torque), field("hands", &ArmsReading::hands)};
  }
};

// One joint of the joint_state sensor, in the order its declaration names
// them: where the joint is, how fast it moves, and the effort its motor and
// its limit give it, averaged over the last control step.
struct JointReading {
  double position = 0;  // rad (revolute, continuous) or m (prismatic) from the URDF's zero
  double velocity = 0;  // rad/s or m/s
  double effort = 0;    // N m or N along the joint's axis, + turning or pushing it forwards
  static constexpr auto fields() {
    return std::tuple{field("position", &JointReading::position),
        field("velocity", &JointReading::velocity), field("effort", &JointReading::effort)};
  }
};

// Everything a controller may read in one control step, as lists of `List`
// (a span in Readings, a vector in a ReadingStore). A list is empty, an
// optional unset, when the robot has no such sensor. Its field list is the
// one list of readings: storage, silenced sensors, traces and the ABI check
// follow it. New readings go at the end (docs/sdk.md, "Compatibility").
template <template <class> class List>
struct ReadingsOf {
  List<ProximityReading> proximity;
  List<LightReading> light;
  List<GroundReading> ground;
  List<CameraBlob> camera;
  List<RangeAndBearingPacket> range_and_bearing;
  // IR sensors looking down at the rim: value 1 over ground level with the
  // wheels, falling to 0 over a hole at least their range deep.
  List<ProximityReading> ground_proximity;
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
  List<ImageBlob> downward_camera;
  std::optional<PanTiltReading> camera_pan_tilt;  // the downward camera's head
  List<OverheadBlob> upward_camera;
  // The readings the scanner swept in the last control step (docs/sensors.md).
  List<ScanReading> distance_scanner;
  List<ViewBlob> nose_camera;                 // hand-bot
  std::array<List<ViewBlob>, 2> hand_cameras;  // [0] left, [1] right
  List<JointReading> joints;                   // the joint_state sensor's joints

  static constexpr auto fields() {
    using R = ReadingsOf;
    return std::tuple{field("proximity", &R::proximity), field("light", &R::light),
        field("ground", &R::ground), field("camera", &R::camera),
        field("range_and_bearing", &R::range_and_bearing),
        field("ground_proximity", &R::ground_proximity), field("gripper", &R::gripper),
        field("forces", &R::forces), field("gripped_by", &R::gripped_by),
        field("carrying_prey", &R::carrying_prey), field("prey_type", &R::prey_type),
        field("altimeter", &R::altimeter), field("optical_flow", &R::optical_flow),
        field("battery", &R::battery), field("attached", &R::attached), field("rope", &R::rope),
        field("arms", &R::arms), field("downward_camera", &R::downward_camera),
        field("camera_pan_tilt", &R::camera_pan_tilt), field("upward_camera", &R::upward_camera),
        field("distance_scanner", &R::distance_scanner), field("nose_camera", &R::nose_camera),
        field("hand_cameras", &R::hand_cameras), field("joints", &R::joints)};
  }
};

template <class T>
using ReadingView = std::span<const T>;
template <class T>
using ReadingList = std::vector<T>;

// What a controller is given: views of readings stored elsewhere.
using Readings = ReadingsOf<ReadingView>;
// Storage for readings (a robot's driver, a test, the simulator's sensors);
// view() gives a controller its Readings.
using ReadingStore = ReadingsOf<ReadingList>;

namespace detail {
template <class T>
ReadingView<T> viewOf(const ReadingList<T>& list) {
  return list;
}
template <class T, std::size_t N>
std::array<ReadingView<T>, N> viewOf(const std::array<ReadingList<T>, N>& lists) {
  std::array<ReadingView<T>, N> views;
  for (std::size_t k = 0; k < N; ++k) views[k] = lists[k];
  return views;
}
template <class T>
const T& viewOf(const T& value) {
  return value;
}
}  // namespace detail

inline Readings view(const ReadingStore& store) {
  Readings readings;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    static constexpr auto to = Readings::fields();
    static constexpr auto from = ReadingStore::fields();
    ((readings.*std::get<I>(to).member = detail::viewOf(store.*std::get<I>(from).member)), ...);
  }(std::make_index_sequence<kFieldCount<Readings>>());
  return readings;
}

// What the flight controller (eye-bot) tracks; positions and headings in
// the odometry frame (OpticalFlowReading).
enum class FlightMode : std::uint8_t {
  off,       // rotors off: the robot rests on the floor, hangs from its magnet, or falls
  position,  // fly to (x, y, z), turn to yaw
  velocity,  // fly at (vx, vy, vz), turn to yaw
};
constexpr std::array<std::string_view, 3> enumeratorNames(FlightMode) {
  return {"off", "position", "velocity"};
}

struct FlightCommand {
  FlightMode mode = FlightMode::off;
  double x = 0, y = 0, z = 0;     // m
  double vx = 0, vy = 0, vz = 0;  // m/s
  double yaw = 0;                 // rad
  static constexpr auto fields() {
    return std::tuple{field("mode", &FlightCommand::mode), field("x", &FlightCommand::x),
        field("y", &FlightCommand::y), field("z", &FlightCommand::z),
        field("vx", &FlightCommand::vx), field("vy", &FlightCommand::vy),
        field("vz", &FlightCommand::vz), field("yaw", &FlightCommand::yaw)};
  }
};

// The hand-bot's arm targets; joints move there at their speed limits.
struct HandCommand {
  double reach = 0;  // m, clamped to the model's range
  double angle = 0;  // rad about the arm
  bool claw_closed = false;  // closing on what the hand touches grips it
  static constexpr auto fields() {
    return std::tuple{field("reach", &HandCommand::reach), field("angle", &HandCommand::angle),
        field("claw_closed", &HandCommand::claw_closed)};
  }
};
struct ArmsCommand {
  double nose = 0;  // rad about the body's forward axis, clamped to the model's range
  std::array<HandCommand, 2> hands;
  static constexpr auto fields() {
    return std::tuple{field("nose", &ArmsCommand::nose), field("hands", &ArmsCommand::hands)};
  }
};

// How the turret is driven.
enum class TurretDrive : std::uint8_t {
  locked,  // held at its angle: a gripped robot cannot swing about it
  free,    // turns freely with what it holds
  speed,   // turns at Commands::turret_speed
};
constexpr std::array<std::string_view, 3> enumeratorNames(TurretDrive) {
  return {"locked", "free", "speed"};
}

// How the prey holder should act this step (prey is an object the robot
// carries; see docs/scenario.md "Prey").
enum class PreyIntent : std::uint8_t {
  hold,     // keep what is carried, take nothing
  grab,     // take prey: from a source zone under the robot, or from a
            // touching robot that offers it
  release,  // offer carried prey: dropped if over a nest, else handed to a
            // touching robot that grabs
};
constexpr std::array<std::string_view, 3> enumeratorNames(PreyIntent) {
  return {"hold", "grab", "release"};
}

// How the joint_motor drives one joint, within the URDF's limits: its
// <limit effort> caps the force and <limit velocity> the speed.
enum class JointMode : std::uint8_t {
  off,       // no motor: the joint moves freely, against its friction and damping
  position,  // to `target` (rad or m), at up to the joint's velocity limit
  velocity,  // at `target` (rad/s or m/s)
  effort,    // with `target` (N m or N), capped at the effort limit
};
constexpr std::array<std::string_view, 4> enumeratorNames(JointMode) {
  return {"off", "position", "velocity", "effort"};
}

struct JointCommand {
  JointMode mode = JointMode::off;
  double target = 0;
  // Unused commands are left out of decision traces.
  constexpr bool unused() const { return mode == JointMode::off && target == 0; }
  static constexpr auto fields() {
    return std::tuple{field("mode", &JointCommand::mode), field("target", &JointCommand::target)};
  }
};

// The most joints one joint_motor drives.
inline constexpr std::size_t kMaxMotorJoints = 32;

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
  // The joint_motor's joints, in the order its declaration names them.
  std::array<JointCommand, kMaxMotorJoints> joints{};
  static constexpr auto fields() {
    return std::tuple{field("left_wheel_speed", &Commands::left_wheel_speed),
        field("right_wheel_speed", &Commands::right_wheel_speed), field("leds", &Commands::leds),
        field("prey", &Commands::prey), field("send_message", &Commands::send_message),
        field("message", &Commands::message), field("gripper_closed", &Commands::gripper_closed),
        field("turret", &Commands::turret), field("turret_speed", &Commands::turret_speed),
        field("flight", &Commands::flight), field("magnet_on", &Commands::magnet_on),
        field("rope_launched", &Commands::rope_launched),
        field("rope_length", &Commands::rope_length), field("fans", &Commands::fans),
        field("arms", &Commands::arms), field("camera_pan", &Commands::camera_pan),
        field("camera_tilt", &Commands::camera_tilt), field("joints", &Commands::joints)};
  }
};

static_assert(describesEveryMember<ProximityReading>() && describesEveryMember<LightReading>() &&
              describesEveryMember<GroundReading>() && describesEveryMember<CameraBlob>() &&
              describesEveryMember<RangeAndBearingPacket>() && describesEveryMember<ImageBlob>() &&
              describesEveryMember<ViewBlob>() && describesEveryMember<PanTiltReading>() &&
              describesEveryMember<OverheadBlob>() && describesEveryMember<ScanReading>() &&
              describesEveryMember<GripperReading>() && describesEveryMember<ForceReading>() &&
              describesEveryMember<AltimeterReading>() &&
              describesEveryMember<OpticalFlowReading>() && describesEveryMember<RopeReading>() &&
              describesEveryMember<HandReading>() && describesEveryMember<ArmsReading>() && describesEveryMember<JointReading>() &&
              describesEveryMember<Readings>() && describesEveryMember<ReadingStore>());
static_assert(describesEveryMember<FlightCommand>() && describesEveryMember<HandCommand>() &&
              describesEveryMember<ArmsCommand>() && describesEveryMember<JointCommand>() &&
              describesEveryMember<Commands>());

}  // namespace swarmsim
