#pragma once
// Observers (what ARGoS calls loop functions, read-only): after every
// control step an observer reads the run's state (RunView) and keeps its
// own measures, which become columns of timeseries.csv and entries of
// metrics.json under its name. It may end the run early, with a reason.
//
// An observer never changes the world: a run's results depend only on its
// scenario and seed whether or not it is observed, and a controller
// validated in observed runs behaves the same on a robot, where no observer
// exists. To change the world during a run, use the scenario's events
// (docs/scenario.md, "Events").
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "colour.h"
#include "fields.h"

namespace swarmsim {

// Where a robot is in the run.
enum class RobotPresence : std::uint8_t {
  working,
  disabled,  // stopped where it broke down: an obstacle, no longer working
  removed,   // out of the world; its pose is where it left
};
constexpr std::array<std::string_view, 3> enumeratorNames(RobotPresence) {
  return {"working", "disabled", "removed"};
}

// One robot after a control step, in the world frame (m, rad; z up).
struct RobotView {
  std::uint32_t id = 0;  // its id in the run (0-based, ControllerContext::robot_id)
  std::string_view group, model, controller;
  RobotPresence presence = RobotPresence::working;
  double x = 0, y = 0, z = 0;  // its body's bottom centre
  double yaw = 0;              // heading, CCW from +x
  Colour leds;
  std::string_view subtask;    // its controller's status: the subtask it works on
  bool carrying_prey = false;
  std::string_view prey_type;  // of the prey carried; empty: untyped or none
  std::int32_t held_object = -1;  // index into RunView::objects of an object it holds; -1: none
  std::int32_t gripped_robot = -1;  // id of the robot its gripper holds; -1: none
  static constexpr auto fields() {
    using R = RobotView;
    return std::tuple{field("id", &R::id), field("group", &R::group), field("model", &R::model),
        field("controller", &R::controller), field("presence", &R::presence), field("x", &R::x),
        field("y", &R::y), field("z", &R::z), field("yaw", &R::yaw), field("leds", &R::leds),
        field("subtask", &R::subtask), field("carrying_prey", &R::carrying_prey),
        field("prey_type", &R::prey_type), field("held_object", &R::held_object),
        field("gripped_robot", &R::gripped_robot)};
  }
};

// A loose object of the scenario (one with a mass).
struct ObjectView {
  std::string_view name, type;
  double x = 0, y = 0, z = 0;  // its centre
  bool stored = false;         // resting on the ground of a nest zone
  static constexpr auto fields() {
    using O = ObjectView;
    return std::tuple{field("name", &O::name), field("type", &O::type), field("x", &O::x),
        field("y", &O::y), field("z", &O::z), field("stored", &O::stored)};
  }
};

struct Point2 {
  double x = 0, y = 0;
  static constexpr auto fields() {
    return std::tuple{field("x", &Point2::x), field("y", &Point2::y)};
  }
};

// A floor zone of the scenario.
struct ZoneView {
  std::string_view name;
  std::string_view role;  // source, exchange, nest or plain
  double ground = 0;      // its grey level, [0, 1]
  std::span<const Point2> outline;  // its polygon, counter-clockwise
  static constexpr auto fields() {
    using Z = ZoneView;
    return std::tuple{field("name", &Z::name), field("role", &Z::role), field("ground", &Z::ground),
        field("outline", &Z::outline)};
  }
};

// The run after a control step. Robots are indexed by id.
struct RunView {
  long step = 0;    // control steps done (0: before the first)
  double time = 0;  // s simulated
  std::span<const RobotView> robots;
  std::span<const ObjectView> objects;
  std::span<const ZoneView> zones;
  long prey_delivered = 0;  // so far
  static constexpr auto fields() {
    using V = RunView;
    return std::tuple{field("step", &V::step), field("time", &V::time), field("robots", &V::robots),
        field("objects", &V::objects), field("zones", &V::zones),
        field("prey_delivered", &V::prey_delivered)};
  }
};

// Given to an observer when it is created.
struct ObserverContext {
  double control_step = 0;  // s between two observe() calls
  long control_steps = 0;   // of the whole run, unless an observer ends it early
  std::uint64_t seed = 0;   // the run's
  static constexpr auto fields() {
    using C = ObserverContext;
    return std::tuple{field("control_step", &C::control_step),
        field("control_steps", &C::control_steps), field("seed", &C::seed)};
  }
};

// One entry an observer adds to metrics.json (as "NAME.metric"); NaN is
// written as null.
struct ObserverMetric {
  std::string name;
  double value = 0;
  static constexpr auto fields() {
    return std::tuple{field("name", &ObserverMetric::name), field("value", &ObserverMetric::value)};
  }
};

class Observer {
 public:
  virtual ~Observer() = default;
  // Its columns of timeseries.csv (written as "NAME.column"), asked once
  // before the run starts.
  virtual std::vector<std::string> columns() const { return {}; }
  // Once before the first control step (run.step 0) and after each one:
  // reads the run and writes one value per column into `row` (kept when
  // timeseries.csv takes a row).
  virtual void observe(const RunView& run, std::span<double> row) = 0;
  // Why the run should end now (checked after each observe()), or nothing
  // to let it go on. The run then ends as finished, with its results.
  virtual std::optional<std::string> stopReason() const { return std::nullopt; }
  // Its entries of metrics.json, asked once at the end of the run.
  virtual std::vector<ObserverMetric> metrics() const = 0;
};

static_assert(describesEveryMember<RobotView>() && describesEveryMember<ObjectView>() &&
              describesEveryMember<Point2>() && describesEveryMember<ZoneView>() &&
              describesEveryMember<RunView>() && describesEveryMember<ObserverContext>() &&
              describesEveryMember<ObserverMetric>());

}  // namespace swarmsim
