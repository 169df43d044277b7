#pragma once
// Sensors and actuators: the simulated hardware between a controller and the
// world. Sensors turn world queries into Readings; actuators turn Commands
// into world changes. Each type registers once (builtin_devices.cpp) and is
// declared per robot model in its URDF.
#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "control/device_types.h"
#include "control/random.h"
#include "control/readings.h"
#include "control/registry.h"
#include "robots/robot_model.h"
#include "world/world.h"

namespace swarmsim::robots {

// What every robot shows to the others' sensors, and the state of its own
// devices that are not physics: written by actuators in the actuation phase,
// read by sensors in the next sensing phase.
struct Signals {
  Colour leds = colours::off;
  bool carrying_prey = false;  // written by the simulation's prey handling
  std::string_view prey_type;  // of the prey carried: its source's `prey` (the world's zones own it)
  PreyIntent prey_intent = PreyIntent::hold;  // read by the prey handling
  bool broadcasting = false;  // has a range-and-bearing emitter
  double emitter_height = 0;  // m, the emitter above the body's bottom
  Message message{};
  double camera_pan = 0, camera_tilt = 0;  // rad, the downward camera's head now
};

// What sensors write into each step, reused (no allocation once warm): the
// readings, and scratch space for the sensing queries.
struct ReadingBuffers : ReadingStore {
  std::vector<world::BodyId> nearby;  // see SensingContext::nearby
  std::vector<double> scratch_distances;
};

struct SensingContext {
  const world::World& world;
  world::BodyId body;
  world::Pose2 pose;
  world::Vec2 heading;               // unit vector along pose.yaw
  std::span<const Signals> signals;  // every robot's, indexed by BodyId
  // Every body within the robot's sensing reach (its radius plus its
  // sensors' longest bodyReach), found once per step.
  std::span<const world::BodyId> nearby;
  RandomStream& random;              // the robot's own stream
  double noise;                      // relative uniform noise: reading *= 1 + U(-noise, noise)
  // A sensor on a link (DeviceDeclaration::mount): the link's frame in the
  // world now; nullptr: the sensor sits on the body.
  const world::LinkPose* mount = nullptr;
};

// Where a mounted sensor is now: its body's pose, or the part's the mount is on,
// times the mount's place there.
world::LinkPose mountPose(const world::World& world, world::BodyId body, const SensorMount& mount);

// A reading with the scenario's uniform multiplicative noise. Zero stays
// zero without a draw (most of a ring reads nothing most of the time).
inline double withNoise(double value, const SensingContext& context) {
  if (value == 0) return 0;
  return value * (1.0 + context.random.uniform(-context.noise, context.noise));
}

// `count` sensors evenly spaced counter-clockwise from `first_angle` (rad):
// their angles and body-frame unit directions.
struct SensorRing {
  SensorRing(long count, double first_angle) {
    for (long k = 0; k < count; ++k) {
      angles.push_back(first_angle + 2 * M_PI * static_cast<double>(k) / static_cast<double>(count));
      directions.emplace_back(std::cos(angles.back()), std::sin(angles.back()));
    }
  }
  std::vector<double> angles;
  std::vector<world::Vec2> directions;
};

// Rotates a body-frame vector into the world frame.
inline world::Vec2 toWorld(const world::Vec2& heading, const world::Vec2& v) {
  return {heading.x() * v.x() - heading.y() * v.y(), heading.y() * v.x() + heading.x() * v.y()};
}

// The angle of `offset` seen from a robot facing unit `heading`, in (-pi, pi].
inline double relativeAngle(const world::Vec2& heading, const world::Vec2& offset) {
  return world::fastAtan2(heading.x() * offset.y() - heading.y() * offset.x(), heading.dot(offset));
}

// Calls seen(other, distance, angle) for every robot whose centre is within
// `range` of this robot's centre with no wall in between, if wanted(other)
// says it emits what the sensor detects.
// A sensor on a link (context.mount) looks from the link, along its heading.
template <class Wanted, class Seen>
void forEachRobotInSight(const SensingContext& context, double range, Wanted&& wanted,
                         Seen&& seen) {
  const world::Vec2 self = context.mount ? world::Vec2(context.mount->position.head<2>())
                                         : world::Vec2(context.pose.x, context.pose.y);
  world::Vec2 heading = context.heading;
  if (context.mount) {
    const world::Vec3 ahead = context.mount->orientation * world::Vec3::UnitX();
    heading = world::Vec2(ahead.x(), ahead.y()).normalized();
  }
  const auto centres = context.world.centres();
  for (world::BodyId other : context.nearby) {
    if (!wanted(other)) continue;
    const world::Vec2 offset = centres[other] - self;
    const double distance = offset.norm();
    if (distance > range) continue;
    if (context.mount ? context.world.wallsBlock(self, centres[other]) : !context.world.inLineOfSight(context.body, other))
      continue;
    seen(other, distance, relativeAngle(heading, offset));
  }
}

// An RGB colour in [0, 1] (a scenario's paint) as a camera sees it.
inline Colour paint(const world::Vec3& rgb) {
  const auto channel = [](double c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
  };
  return {channel(rgb.x()), channel(rgb.y()), channel(rgb.z())};
}

// The point `height` above a body's bottom centre, on its axis (world frame).
inline world::Vec3 onAxis(const world::World& world, world::BodyId body, double height) {
  return world.position(body) + world.orientation(body) * world::Vec3(0, 0, height);
}

// The direction of a body-frame offset: bearing in the body's horizontal
// plane (rad, CCW from the front) and elevation above that plane (rad).
struct BearingElevation {
  double bearing, elevation;
};
inline BearingElevation bearingElevation(const world::Vec3& offset) {
  return {world::fastAtan2(offset.y(), offset.x()),
          world::fastAtan2(offset.z(), offset.head<2>().norm())};
}

// Calls seen(other, offset) for every robot among context.nearby that
// point(other) gives a point of (world frame; std::nullopt when the sensor
// cannot detect it: out of range, unlit) and that no wall or shelf hides
// from `eye`; offset = the point - eye, world frame.
template <class Point, class Seen>
void forEachRobotInView(const SensingContext& context, const world::Vec3& eye, Point&& point,
                        Seen&& seen) {
  for (world::BodyId other : context.nearby)
    if (const std::optional<world::Vec3> p = point(other); p && context.world.inLineOfSight(eye, *p))
      seen(other, world::Vec3(*p - eye));
}

class Sensor {
 public:
  virtual ~Sensor() = default;
  virtual void read(const SensingContext& context, ReadingBuffers& out) const = 0;
  // How far from the rim this sensor detects other bodies (m); 0 for
  // sensors that do not. Sets SensingContext::nearby's reach.
  virtual double bodyReach() const = 0;
};

// What a silent sensor (a fault) leaves its robot: `sensor`, read once into
// empty buffers, shows which readings are its own; in `buffers` those lists
// are emptied and those rings read zero. A single reading (the gripper's,
// the battery's) stays as last read: silent, it reads as stuck.
void silence(const Sensor& sensor, const SensingContext& context, ReadingBuffers& buffers);

struct ActuationContext {
  world::World& world;
  world::BodyId body;
  Signals& signals;  // this robot's
};

class Actuator {
 public:
  virtual ~Actuator() = default;
  virtual void apply(const Commands& commands, ActuationContext& context) const = 0;
};

using SensorRegistry = Registry<Sensor>;
using ActuatorRegistry = Registry<Actuator>;

struct DeviceRegistries {
  const SensorRegistry& sensors;
  const ActuatorRegistry& actuators;
};

// Every built-in sensor and actuator type.
DeviceRegistries builtinDevices();

// The body parts that the gripper and grippable_ring declarations describe,
// from entries that passed their type's check (for the model loader).
world::GripperSpec gripperSpec(const std::vector<ParamEntry>& params);
world::GrippableRing grippableRing(const std::vector<ParamEntry>& params);
// The flying body the flight declaration describes (present), and the
// ceiling_magnet declaration's fields of it.
world::FlightSpec flightSpec(const std::vector<ParamEntry>& params);
void ceilingMagnet(const std::vector<ParamEntry>& params, world::FlightSpec& flight);
// The climbing body the rope_launcher declaration describes (present), and
// the fans declaration's field of it.
world::ClimbingSpec climbingSpec(const std::vector<ParamEntry>& params);
void climbingFans(const std::vector<ParamEntry>& params, world::ClimbingSpec& climbing);
// The claws of the arms declaration (present); the URDF joints it names give
// the rest of the arms.
world::ArmsSpec armsSpec(const std::vector<ParamEntry>& params);

// What the flight actuator asks of the world's flight controller: `command`,
// in the odometry frame of a robot added at `start`, in the world frame.
// Mode off when a value the mode uses is not finite.
world::FlightTarget flightTarget(const FlightCommand& command, const world::Pose2& start);
// What the arms actuator asks of the world's arms.
world::ArmsCommand armsCommand(const ArmsCommand& command);

}  // namespace swarmsim::robots
