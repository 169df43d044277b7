#include "simulation/metrics.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::simulation {

Metrics::Metrics(const world::Box2& arena, double map_cell, bool keep_map, long timeseries_every)
    : timeseries_every_(timeseries_every), keep_map_(keep_map) {
  map_.origin = arena.min;
  map_.cell = map_cell;
  if (keep_map) {
    map_.columns = static_cast<long>(std::ceil((arena.max.x() - arena.min.x()) / map_cell));
    map_.rows = static_cast<long>(std::ceil((arena.max.y() - arena.min.y()) / map_cell));
    map_.counts.assign(static_cast<std::size_t>(map_.columns * map_.rows), 0);
  }
}

void Metrics::countPreyEvents(long delivered, long passed) {
  delivered_ += delivered;
  passed_ += passed;
}

std::size_t Metrics::subtaskIndex(std::string_view name) {
  const auto it = std::find(subtasks_.begin(), subtasks_.end(), name);
  if (it != subtasks_.end()) return static_cast<std::size_t>(it - subtasks_.begin());
  subtasks_.emplace_back(name);
  current_.push_back(0);
  finished_.push_back(0);
  for (auto& row : rows_) {
    row.robots_per_subtask.push_back(0);
    row.finished_per_subtask.push_back(0);
  }
  return subtasks_.size() - 1;
}

void Metrics::bin(const world::Vec2& p) {
  const auto column = static_cast<long>(std::floor((p.x() - map_.origin.x()) / map_.cell));
  const auto row = static_cast<long>(std::floor((p.y() - map_.origin.y()) / map_.cell));
  if (column < 0 || row < 0 || column >= map_.columns || row >= map_.rows) return;
  ++map_.counts[static_cast<std::size_t>(row * map_.columns + column)];
}

void Metrics::countRobot(std::string_view subtask, bool perceives_obstacle,
                         bool in_partition_manoeuvre, bool carrying, const world::Vec2& sensed_at) {
  ++current_[subtaskIndex(subtask)];
  if (perceives_obstacle) {
    ++interference_steps_;
    if (keep_map_) bin(sensed_at);
  }
  if (in_partition_manoeuvre) ++partition_steps_;
  if (carrying) ++carrying_;
}

void Metrics::countRobots(std::string_view subtask, long robots, long waiting, long carrying) {
  current_[subtaskIndex(subtask)] += robots;
  partition_steps_ += waiting;
  carrying_ += carrying;
}

void Metrics::countFinished(std::string_view subtask) { ++finished_[subtaskIndex(subtask)]; }

void Metrics::addObject(std::string name, std::string type, const world::Vec3& at) {
  if (std::find(object_types_.begin(), object_types_.end(), type) == object_types_.end())
    object_types_.push_back(type);
  objects_.push_back({std::move(name), std::move(type), at, at, at.z(), 0, false, std::nullopt});
}

void Metrics::objectAt(std::size_t object, const world::Vec3& at, bool stored, double time) {
  ObjectTrack& track = objects_[object];
  track.path += (at - track.now).norm();
  track.now = at;
  track.highest = std::max(track.highest, at.z());
  track.stored = stored;
  if (stored && !track.stored_at) track.stored_at = time;
}

void Metrics::endStep(long step, bool finished) {
  if (step % timeseries_every_ == 0 || finished) {
    std::vector<long> stored(object_types_.size(), 0);
    for (const ObjectTrack& o : objects_)
      if (o.stored)
        ++stored[static_cast<std::size_t>(
            std::find(object_types_.begin(), object_types_.end(), o.type) - object_types_.begin())];
    rows_.push_back({step, std::move(stored), current_, finished_, carrying_, delivered_, observed_});
  }
  std::fill(current_.begin(), current_.end(), 0);
  carrying_ = 0;
}

void Metrics::observeColumns(std::vector<std::string> names) {
  observed_.assign(names.size(), 0);
  observed_columns_ = std::move(names);
}

void Metrics::populationChanged(double time) {
  if (population_changes_.empty() || population_changes_.back() != time)
    population_changes_.push_back(time);
}

long Metrics::addRobot(std::size_t group, bool bodies) { return ledger_.add(group, bodies); }

void Metrics::countRobotStep(long robot, long step, std::string_view subtask, bool switching_over,
                             const GripSample& grip) {
  const std::size_t k = subtaskIndex(subtask);
  ledger_.switchingOver(robot, step, switching_over, k);
  ledger_.workOn(robot, step, k);
  ledger_.grips(robot, grip);
}

void Metrics::robotWorksOn(long robot, long step, std::string_view subtask) {
  ledger_.workOn(robot, step, subtaskIndex(subtask));
}

void Metrics::robotStopped(long robot, long step, RobotFate fate) { ledger_.stop(robot, step, fate); }

}  // namespace swarmsim::simulation
