#pragma once
// A scenario as its YAML file describes it, after parameter substitution and
// validation. Immutable: every run of the scenario builds its own world from
// it.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "control/params.h"
#include "scenario/events.h"
#include "tasks/task_graph.h"
#include "world/body_spec.h"
#include "world/world_definition.h"

namespace swarmsim::scenario {

struct ControllerDefinition {
  std::string name;
  SourceLocation where;                // of the `name` key
  std::vector<ParamEntry> params;      // as written, after ${} substitution
  std::vector<SourceLocation> params_where;  // one per entry
};

struct RobotGroupDefinition {
  std::string name;
  std::string model;         // absolute path of the URDF file
  SourceLocation model_where;
  long count = 0;
  world::Polygon placement;  // where robots start, uniformly at random, non-overlapping
  SourceLocation placement_where;
  std::optional<double> heading;  // rad, every robot's at the start; random without it
  world::LevelOfDetail level_of_detail = world::LevelOfDetail::kinematic;
  // N m per wheel at rest, instead of the model's wheel joints' effort
  // (dynamic only): "weak" and "strong" robots of one URDF (E4).
  std::optional<double> wheel_torque;
  ControllerDefinition controller;
};

// A view of the run for videos and stills (docs/rendering.md).
struct CameraDefinition {
  enum class Kind { top_down, perspective, follow, orbit };
  std::string name;
  Kind kind = Kind::top_down;
  world::Vec3 position{0, 0, 2};  // m, perspective
  world::Vec3 target{0, 0, 0};    // m, perspective; orbit: its centre (default: the arena's)
  double fov = 50;                // degrees, vertical; all but top_down
  long robot = 0;                 // follow: the robot's id
  double distance = 1.0;          // m, follow: behind the robot; orbit: radius
  double height = 0.8;            // m, follow: above the floor; orbit: above its target
  double period = 120;            // s of simulated time per orbit turn; 0 = still
  double azimuth = -60;           // degrees, orbit: where it starts, from +x
  bool fit_arena = false;         // orbit: target, distance and height frame the arena
  double margin = 0.05;           // top_down: share of the arena size kept around it
  SourceLocation where;
};

// A number drawn on every frame, e.g. "harvesters: 7".
struct OverlayCounter {
  // each_subtask: one line per subtask seen so far, labelled with its name.
  enum class Value { delivered, carrying, robots, subtask, each_subtask };
  std::string label;
  Value value = Value::delivered;
  std::string subtask;  // Value::subtask: robots working on it
};

struct VideoDefinition {
  std::string file = "video.mp4";  // relative to the output folder
  std::string camera = "top";
  long width = 1280, height = 720;  // pixels
  double fps = 25;
  double speed = 10;   // simulated seconds per video second
  double from = 0;     // s of simulated time
  double to = -1;      // s, -1 = the end of the run
  SourceLocation where;
};

// When the split between the subtasks of a sequential task counts as
// settled (simulation/allocation.h, docs/outputs.md).
struct ConvergenceRule {
  double tolerance = 0.1;  // of the storer share: one robot in ten
  double window = 180;     // s, centred average: longer than a robot's round trip
};

struct OutputsDefinition {
  long timeseries_every = 1;    // control steps between two timeseries rows
  bool interference_map = true;
  double interference_cell = 0.01;  // m
  ConvergenceRule convergence;
  // Run- and group-level division-of-labour keys in metrics.json (and so in
  // sweep indexes); off, metrics.json stays as E1 and E2 read it.
  bool division_of_labour = false;
  std::optional<VideoDefinition> video;
};

// How much of the world a run simulates (docs/tiers.md); the controller
// interface and the result files are the same in each.
enum class Tier {
  physics,   // bodies, sensors and actuators in the 3D world
  abstract,  // agents with travel times and a hand-over queue, no bodies
};

// What the physics watchdog does with a robot whose motion the physics has
// lost (docs/physics.md, "The watchdog").
enum class OnPhysicsFault {
  stop,    // the run ends with an error, and writes no metrics.json
  remove,  // the robot leaves the world (as a remove event's does), and the run goes on
};

// An observer of the run (its `observers` list, docs/scenario.md).
struct ObserverDefinition {
  std::string type;  // a registered observer type
  std::string name;  // what its columns and metrics are prefixed with; the type by default
  std::vector<ParamEntry> params;
  std::vector<SourceLocation> params_where;  // one per entry
  SourceLocation where;  // of the `type` key
};

struct ScenarioDefinition {
  std::string name;
  std::string description;
  std::string file;  // absolute path of the YAML file
  std::uint64_t seed = 1;
  long control_steps = 18000;
  double sensor_noise = 0.1;     // relative, uniform
  double handover_distance = 0.02;  // m, max gap between two bodies passing prey
  Tier tier = Tier::physics;
  SourceLocation tier_where;
  OnPhysicsFault on_physics_fault = OnPhysicsFault::stop;
  world::WorldDefinition world;
  std::vector<RobotGroupDefinition> groups;
  std::vector<EventDefinition> events;  // in the order they fire
  std::vector<std::string> plugins;  // the absolute paths of its `plugins` list
  std::vector<ObserverDefinition> observers;
  tasks::TaskGraph tasks;  // empty when the scenario declares none
  OutputsDefinition outputs;
  std::vector<CameraDefinition> cameras;  // named in the file; built-in ones are not listed
  std::vector<OverlayCounter> overlay;  // default: each subtask, then prey delivered
  std::map<std::string, std::string> parameters;  // final values, after --param
  std::string resolved_yaml;  // the file with every ${name} substituted
  std::uint64_t hash = 0;     // of resolved_yaml and the seed (FNV-1a 64)

  long robotCount() const;  // at the start
  // Every robot the run may have: those at the start and those events add.
  long robotCapacity() const;
};

}  // namespace swarmsim::scenario
