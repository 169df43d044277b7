#include "simulation/robot_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarmsim::simulation {

GripSample sampleGrip(const world::World& world, world::BodyId body) {
  const auto* gripper = world.part<world::GripperControl>(body);
  const world::GripperState state = gripper ? gripper->state() : world::GripperState{};
  return {state.gripping, world.grippedBy(body) > 0, state.broke, gripper ? gripper->held() : std::nullopt};
}

const char* fateName(RobotFate fate) {
  switch (fate) {
    case RobotFate::working: return "working";
    case RobotFate::disabled: return "disabled";
    case RobotFate::removed: return "removed";
    case RobotFate::faulted: return "faulted";
  }
  return "?";
}

long RobotLedger::add(std::size_t group, bool bodies) {
  RobotRecord& r = records_.emplace_back();
  r.group = group;
  r.bodies = bodies;
  return static_cast<long>(records_.size() - 1);
}

void RobotLedger::endSpan(RobotRecord& r, long step) {
  if (r.subtask == kNoSubtask) return;
  if (r.closed_steps.size() <= r.subtask) r.closed_steps.resize(r.subtask + 1, 0);
  r.closed_steps[r.subtask] += step - r.since;
}

void RobotLedger::workOn(long robot, long step, std::size_t subtask) {
  RobotRecord& r = records_[static_cast<std::size_t>(robot)];
  if (r.fate != RobotFate::working || r.subtask == subtask) return;
  if (r.subtask != kNoSubtask) ++r.switches;
  endSpan(r, step);
  r.subtask = subtask;
  r.since = step;
}

void RobotLedger::switchingOver(long robot, long step, bool over, std::size_t subtask_now) {
  RobotRecord& r = records_[static_cast<std::size_t>(robot)];
  if (over && r.switch_over < 0) {
    r.switch_over = static_cast<long>(switch_overs_.size());
    switch_overs_.push_back({robot, step, -1, r.subtask, kNoSubtask, false});
  } else if (!over && r.switch_over >= 0) {
    SwitchOver& s = switch_overs_[static_cast<std::size_t>(r.switch_over)];
    s.end = step;
    s.to = subtask_now;
    s.complete = true;
    r.switch_over = -1;
  }
}

void RobotLedger::grips(long robot, const GripSample& grip) {
  RobotRecord& r = records_[static_cast<std::size_t>(robot)];
  if (grip.gripping || grip.gripped) ++r.assembled_steps;
  // A gripper holds one grip at a time, made when it closes (before the
  // step) and broken during it: a new body held, or a break without one
  // held before, is a grip made.
  if ((grip.gripping && grip.holds != r.holds) || (grip.broke && !r.holds)) ++r.grips_made;
  if (grip.broke) ++r.grips_broken;
  r.holds = grip.gripping ? grip.holds : std::nullopt;
}

void RobotLedger::stop(long robot, long step, RobotFate fate) {
  RobotRecord& r = records_[static_cast<std::size_t>(robot)];
  endSpan(r, step);
  if (r.switch_over >= 0) {
    SwitchOver& s = switch_overs_[static_cast<std::size_t>(r.switch_over)];
    s.end = step;
    s.to = r.subtask;
    r.switch_over = -1;
  }
  r.subtask = kNoSubtask;
  r.fate = fate;
}

std::optional<double> specialisation(const std::vector<long>& steps, std::size_t subtasks) {
  const long total = std::accumulate(steps.begin(), steps.end(), 0L);
  if (subtasks < 2 || total <= 0) return std::nullopt;
  const double k = static_cast<double>(subtasks);
  double distance = 0;
  for (std::size_t s = 0; s < subtasks; ++s) {
    const double f = s < steps.size() ? static_cast<double>(steps[s]) / static_cast<double>(total) : 0;
    distance += std::abs(f - 1 / k);
  }
  return std::clamp(distance * k / (2 * (k - 1)), 0.0, 1.0);
}

std::optional<double> divisionOfLabourIndex(const std::vector<std::vector<long>>& steps) {
  std::vector<double> per_subtask;
  double total = 0;
  for (const auto& row : steps) {
    if (per_subtask.size() < row.size()) per_subtask.resize(row.size(), 0);
    for (std::size_t k = 0; k < row.size(); ++k) {
      per_subtask[k] += static_cast<double>(row[k]);
      total += static_cast<double>(row[k]);
    }
  }
  if (total <= 0) return std::nullopt;
  double entropy = 0;
  for (double n : per_subtask)
    if (n > 0) entropy -= n / total * std::log(n / total);
  if (entropy <= 0) return std::nullopt;
  double mutual = 0;
  for (const auto& row : steps) {
    const double robot = static_cast<double>(std::accumulate(row.begin(), row.end(), 0L));
    for (std::size_t k = 0; k < row.size(); ++k)
      if (row[k] > 0) {
        const double n = static_cast<double>(row[k]);
        mutual += n / total * std::log(n * total / (robot * per_subtask[k]));
      }
  }
  return std::clamp(mutual / entropy, 0.0, 1.0);
}

namespace {

std::optional<double> meanOf(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::optional<double> share(long part, long whole) {
  if (whole <= 0) return std::nullopt;
  return static_cast<double>(part) / static_cast<double>(whole);
}

}  // namespace

DivisionOfLabour divisionOfLabour(const RobotLedger& ledger, std::size_t subtasks, long now,
                                  double dt, std::size_t groups) {
  DivisionOfLabour d;
  const auto& records = ledger.records();
  d.switch_overs = ledger.switchOvers();
  for (SwitchOver& s : d.switch_overs)
    if (s.end < 0) {
      s.end = now;
      s.to = records[static_cast<std::size_t>(s.robot)].subtask;
    }
  std::vector<std::vector<double>> delays(records.size());  // s, complete intervals
  std::vector<double> all_delays;
  for (const SwitchOver& s : d.switch_overs) {
    if (!s.complete) {
      ++d.tsd_open;
      continue;
    }
    const double seconds = static_cast<double>(s.end - s.start) * dt;
    delays[static_cast<std::size_t>(s.robot)].push_back(seconds);
    all_delays.push_back(seconds);
  }

  d.groups.resize(groups);
  std::vector<std::vector<double>> group_specialisation(groups);
  std::vector<std::vector<std::vector<long>>> group_matrix(groups);
  std::vector<std::vector<double>> group_delays(groups);
  std::vector<long> group_assembled(groups, 0);
  std::vector<double> run_specialisation;
  std::vector<std::vector<long>> run_matrix;
  for (std::size_t id = 0; id < records.size(); ++id) {
    const RobotRecord& r = records[id];
    RobotResult& out = d.robots.emplace_back();
    out.group = r.group;
    out.bodies = r.bodies;
    out.fate = r.fate;
    out.steps = r.closed_steps;
    out.steps.resize(subtasks, 0);
    if (r.subtask < out.steps.size()) out.steps[r.subtask] += now - r.since;
    out.working_steps = std::accumulate(out.steps.begin(), out.steps.end(), 0L);
    out.switches = r.switches;
    out.specialisation = specialisation(out.steps, subtasks);
    out.assembled_steps = r.assembled_steps;
    out.grips_made = r.grips_made;
    out.grips_broken = r.grips_broken;
    out.tsd_count = static_cast<long>(delays[id].size());
    out.tsd_mean = meanOf(delays[id]);

    d.bodies = d.bodies || r.bodies;
    GroupResult& g = d.groups[r.group];
    ++g.robots;
    g.robot_steps += out.working_steps;
    g.steps.resize(subtasks, 0);
    for (std::size_t k = 0; k < subtasks; ++k) g.steps[k] += out.steps[k];
    g.switches += out.switches;
    if (out.specialisation) {
      group_specialisation[r.group].push_back(*out.specialisation);
      run_specialisation.push_back(*out.specialisation);
    }
    group_matrix[r.group].push_back(out.steps);
    run_matrix.push_back(out.steps);
    group_delays[r.group].insert(group_delays[r.group].end(), delays[id].begin(), delays[id].end());
    group_assembled[r.group] += out.assembled_steps;
    d.robot_steps += out.working_steps;
    d.switches += out.switches;
    d.assembled_steps += out.assembled_steps;
    d.grips_made += out.grips_made;
    d.grips_broken += out.grips_broken;
  }
  for (std::size_t k = 0; k < groups; ++k) {
    GroupResult& g = d.groups[k];
    g.steps.resize(subtasks, 0);
    g.specialisation_mean = meanOf(group_specialisation[k]);
    g.division_of_labour_index = divisionOfLabourIndex(group_matrix[k]);
    if (d.bodies) g.assembled_share = share(group_assembled[k], g.robot_steps);
    g.tsd_count = static_cast<long>(group_delays[k].size());
    g.tsd_mean = meanOf(group_delays[k]);
  }
  d.specialisation_mean = meanOf(run_specialisation);
  d.division_of_labour_index = divisionOfLabourIndex(run_matrix);
  if (d.bodies) d.assembled_share = share(d.assembled_steps, d.robot_steps);
  d.tsd_count = static_cast<long>(all_delays.size());
  d.tsd_mean = meanOf(all_delays);
  if (!all_delays.empty()) {
    std::sort(all_delays.begin(), all_delays.end());
    const std::size_t n = all_delays.size();
    d.tsd_median = n % 2 ? all_delays[n / 2] : (all_delays[n / 2 - 1] + all_delays[n / 2]) / 2;
    d.tsd_max = all_delays.back();
  }
  return d;
}

}  // namespace swarmsim::simulation
