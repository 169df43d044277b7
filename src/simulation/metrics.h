#pragma once
// What a run measures, told once per control step what every robot reports,
// by whichever tier runs it. See docs/outputs.md for every metric's
// definition.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "simulation/robot_metrics.h"
#include "world/geometry.h"

namespace swarmsim::simulation {

// A loose object's way through the run (physics tier): where it started, how
// high it went, how far it travelled, whether and when it was stored.
struct ObjectTrack {
  std::string name, type;
  world::Vec3 start{0, 0, 0}, now{0, 0, 0};
  double highest = 0;  // m, its centre's highest z
  double path = 0;     // m, its centre's travel, control step to control step
  bool stored = false;
  std::optional<double> stored_at;  // s, when it was first stored
};

// A robot the physics watchdog caught (docs/physics.md, "The watchdog").
struct PhysicsFault {
  long step = 0;  // the control step after which it was caught
  double time = 0;  // s
  long robot = 0;
  std::string group;
  std::string cause;
};

struct TimeseriesRow {
  long step = 0;
  std::vector<long> stored_per_type;  // objects stored now, indexed like Metrics::objectTypes()
  std::vector<long> robots_per_subtask;  // indexed like Metrics::subtasks()
  std::vector<long> finished_per_subtask;  // units finished so far, likewise
  long carrying = 0;
  long delivered = 0;
  std::vector<double> observed;  // the observers' columns (Metrics::observedColumns())
};

// What an observer measured over the run: a metrics.json entry.
struct ObservedMetric {
  std::string name;  // "OBSERVER.metric"
  double value = 0;
};

// Obstacle perceptions binned over the arena's bounding box.
struct InterferenceMap {
  world::Vec2 origin{0, 0};  // m, lower-left corner of cell (0, 0)
  double cell = 0.01;        // m
  long columns = 0, rows = 0;
  std::vector<std::uint32_t> counts;  // row-major: counts[row * columns + column]
};

class Metrics {
 public:
  Metrics(const world::Box2& arena, double map_cell, bool keep_map, long timeseries_every);

  void countPreyEvents(long delivered, long passed);
  // After each step: every working robot's report, then endStep().
  void countRobot(std::string_view subtask, bool perceives_obstacle, bool in_partition_manoeuvre,
                  bool carrying, const world::Vec2& sensed_at);
  // `robots` robots at once, of which `waiting` in a partition manoeuvre and
  // `carrying` with prey (a tier without bodies: no interference).
  void countRobots(std::string_view subtask, long robots, long waiting, long carrying);
  // A robot finished a unit of `subtask` (ControllerStatus::finished).
  void countFinished(std::string_view subtask);
  // Loose objects (physics tier): each added once, then told each step
  // where it is and whether it lies stored (at rest in a nest zone).
  void addObject(std::string name, std::string type, const world::Vec3& at);
  void objectAt(std::size_t object, const world::Vec3& at, bool stored, double time);
  // J all the robots spent in the run (physics tier), told at its end.
  void energySpent(double joules) { energy_ = joules; }
  std::optional<double> energy() const { return energy_; }
  void endStep(long step, bool finished);
  // The observers' timeseries columns ("OBSERVER.column"), declared before
  // the first step; observedRow() is where they write this step's values,
  // kept in each timeseries row.
  void observeColumns(std::vector<std::string> names);
  std::span<double> observedRow() { return observed_; }
  const std::vector<std::string>& observedColumns() const { return observed_columns_; }
  // What the observers measured, told at the end of the run.
  void observed(std::vector<ObservedMetric> metrics) { observed_metrics_ = std::move(metrics); }
  const std::vector<ObservedMetric>& observedMetrics() const { return observed_metrics_; }
  // Robots left, broke down or joined at `time` (s): convergence is measured
  // again from there.
  void populationChanged(double time);

  // Robot by robot (robot_metrics.h); ids in the order robots are added.
  // `bodies`: the tier measures grips and controller statuses.
  long addRobot(std::size_t group, bool bodies);
  // Physics tier, after each step: control step `step` of a working robot.
  void countRobotStep(long robot, long step, std::string_view subtask, bool switching_over,
                      const GripSample& grip);
  // Abstract tier: the robot works on `subtask` from control step `step` on.
  void robotWorksOn(long robot, long step, std::string_view subtask);
  // Removed or disabled before control step `step`.
  void robotStopped(long robot, long step, RobotFate fate);
  const RobotLedger& ledger() const { return ledger_; }
  const PhysicsFault& physicsFault(PhysicsFault fault) { return faults_.emplace_back(std::move(fault)); }
  const std::vector<PhysicsFault>& physicsFaults() const { return faults_; }

  long preyDelivered() const { return delivered_; }
  long preyPassed() const { return passed_; }
  long interferenceSteps() const { return interference_steps_; }
  long partitionSteps() const { return partition_steps_; }
  const std::vector<std::string>& subtasks() const { return subtasks_; }
  const std::vector<ObjectTrack>& objects() const { return objects_; }
  // The objects' types, in order of first appearance ("" for untyped ones).
  const std::vector<std::string>& objectTypes() const { return object_types_; }
  const std::vector<TimeseriesRow>& timeseries() const { return rows_; }
  const InterferenceMap& interferenceMap() const { return map_; }
  const std::vector<double>& populationChanges() const { return population_changes_; }
  bool keepsMap() const { return keep_map_; }

 private:
  std::size_t subtaskIndex(std::string_view name);
  void bin(const world::Vec2& p);

  long delivered_ = 0, passed_ = 0;
  long interference_steps_ = 0, partition_steps_ = 0;
  long timeseries_every_;
  bool keep_map_;
  std::vector<std::string> subtasks_;  // in order of first appearance
  std::vector<long> current_;          // robots per subtask, this step
  std::vector<long> finished_;         // units per subtask, so far
  std::vector<ObjectTrack> objects_;
  std::optional<double> energy_;
  std::vector<std::string> object_types_;
  long carrying_ = 0;                  // this step
  std::vector<double> population_changes_;  // s
  std::vector<TimeseriesRow> rows_;
  InterferenceMap map_;
  RobotLedger ledger_;
  std::vector<PhysicsFault> faults_;
  std::vector<std::string> observed_columns_;
  std::vector<double> observed_;
  std::vector<ObservedMetric> observed_metrics_;
};

}  // namespace swarmsim::simulation
