#pragma once
// Something that happens to a group at a given time of the run: robots leave,
// break down or join, or their controllers' parameters change
// (docs/scenario.md, "Events"). Each action is a type of its own; where the
// tiers apply them they visit EventAction, so a new action that a tier does
// not handle does not compile.
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "common/diagnostic.h"
#include "control/params.h"
#include "world/geometry.h"

namespace swarmsim::scenario {

// A part of a robot that fails (docs/scenario.md, "Faults"): what the
// robot's controller sees or can do changes, and nothing else.
struct FaultDefinition {
  enum class Kind {
    sensor,   // a sensor type sticks, gets noisy or goes silent
    wheels,   // the wheel motors give a share of the speed commanded
    gripper,  // the gripper no longer closes
    battery,  // an eye-bot's battery is empty
  };
  enum class Mode { stuck, noisy, silent };
  Kind kind = Kind::sensor;
  std::string sensor;  // sensor: its device type, as the model declares it
  Mode mode = Mode::stuck;  // sensor
  double noise = 0.5;       // sensor, noisy: relative uniform noise from then on
  double strength = 1;      // wheels: the share of the commanded speed, [0, 1]
};

// The robots an action strikes: `count` drawn at random among the group's
// working robots, or those named by id.
struct StruckRobots {
  long count = 0;
  std::vector<long> robots;  // these robot ids instead of a draw
};

// Robots leave the arena.
struct RemoveAction : StruckRobots {};

// Robots stop where they are: still obstacles, no longer working.
struct DisableAction : StruckRobots {};

// New robots join, placed at random in `placement`.
struct AddAction {
  long count = 0;
  world::Polygon placement;  // the group's own unless the event gives one
};

// Controller parameters change.
struct SetAction {
  std::vector<ParamEntry> params;  // the group's whole parameter list from now on
};

// Robots get an impulse (a test of the physics watchdog).
struct PushAction : StruckRobots {
  static constexpr bool needs_bodies = true;
  world::Vec3 impulse{0, 0, 0};  // N s, at each robot's centre of mass
};

// A part of the robots fails.
struct FaultAction : StruckRobots {
  static constexpr bool needs_bodies = true;
  FaultDefinition fault;
};

using EventAction =
    std::variant<RemoveAction, DisableAction, AddAction, SetAction, PushAction, FaultAction>;

// Actions on bodies: the loader refuses them in the abstract tier.
template <class A>
concept BodyAction = A::needs_bodies;

struct EventDefinition {
  EventAction action;
  double at = 0;          // s of simulated time
  long step = 0;          // fires before this control step (at / control_step, rounded)
  std::size_t group = 0;  // index into ScenarioDefinition::groups
  SourceLocation where;

  long robotsAdded() const;  // an add event's count; 0 for the others
};

}  // namespace swarmsim::scenario
