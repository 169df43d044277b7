#pragma once
// What a run measures, observed once per control step from a read-only view
// of the simulation. See docs/outputs.md for every metric's definition.
#include <cstdint>
#include <string>
#include <vector>

#include "world/geometry.h"

namespace swarmsim::simulation {

class Simulation;

struct TimeseriesRow {
  long step = 0;
  std::vector<long> robots_per_subtask;  // indexed like Metrics::subtasks()
  long carrying = 0;
  long delivered = 0;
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
  // Called after each step's physics.
  void observe(const Simulation& simulation);

  long preyDelivered() const { return delivered_; }
  long preyPassed() const { return passed_; }
  long interferenceSteps() const { return interference_steps_; }
  long partitionSteps() const { return partition_steps_; }
  const std::vector<std::string>& subtasks() const { return subtasks_; }
  const std::vector<TimeseriesRow>& timeseries() const { return rows_; }
  const InterferenceMap& interferenceMap() const { return map_; }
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
  std::vector<TimeseriesRow> rows_;
  InterferenceMap map_;
};

}  // namespace swarmsim::simulation
