#pragma once
// Division of labour robot by robot: control steps on each subtask, subtask
// switches, time assembled, grips, and task-switching delays (t_TSD). Kept
// by Metrics as the tiers report, summarised for robots.csv, switches.csv
// and metrics.json (docs/outputs.md, "Division of labour").
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "world/world.h"

namespace swarmsim::simulation {

// A body's grips after a step, as the world holds them.
struct GripSample {
  bool gripping = false;  // its gripper holds another body
  bool gripped = false;   // some gripper holds its ring
  bool broke = false;     // its own grip broke during the step
  std::optional<world::BodyId> holds;  // the body its gripper holds
};
GripSample sampleGrip(const world::World& world, world::BodyId body);

// How a robot's run ended.
enum class RobotFate { working, disabled, removed, faulted };  // faulted: by the watchdog
const char* fateName(RobotFate fate);

inline constexpr std::size_t kNoSubtask = static_cast<std::size_t>(-1);

// One t_TSD interval: the control steps [start, end) in which the
// controller reported switching_over.
struct SwitchOver {
  long robot = 0;
  long start = 0, end = -1;         // end -1: still open
  std::size_t from = kNoSubtask;    // reported the step before it began
  std::size_t to = kNoSubtask;      // reported the first step after it (or its last one, if cut off)
  bool complete = false;            // ended by the controller, not by the run's end or an event
};

struct RobotRecord {
  std::size_t group = 0;
  bool bodies = false;  // physics tier: grips and controller statuses are measured
  RobotFate fate = RobotFate::working;
  std::vector<long> closed_steps;   // per subtask (Metrics::subtasks()), in ended spans
  std::size_t subtask = kNoSubtask;  // of the span going on
  long since = 0;                    // its first step
  long switches = 0;
  long assembled_steps = 0, grips_made = 0, grips_broken = 0;
  std::optional<world::BodyId> holds;
  long switch_over = -1;  // index of its open SwitchOver, or -1
};

// Robot ids are dense from 0 in the order robots are added, as both tiers
// number them.
class RobotLedger {
 public:
  long add(std::size_t group, bool bodies);
  // The robot works on `subtask` from control step `step` on; a change of
  // subtask is a switch.
  void workOn(long robot, long step, std::size_t subtask);
  // Step `step`'s switching_over; call before workOn for the same step.
  void switchingOver(long robot, long step, bool over, std::size_t subtask_now);
  void grips(long robot, const GripSample& grip);
  // Removed or disabled before control step `step`.
  void stop(long robot, long step, RobotFate fate);

  const std::vector<RobotRecord>& records() const { return records_; }
  const std::vector<SwitchOver>& switchOvers() const { return switch_overs_; }

 private:
  void endSpan(RobotRecord& r, long step);
  std::vector<RobotRecord> records_;
  std::vector<SwitchOver> switch_overs_;  // in the order they began
};

// What the ledger says at the end of a run (or `now` steps into it).
struct RobotResult {
  std::size_t group = 0;
  bool bodies = false;
  RobotFate fate = RobotFate::working;
  long working_steps = 0;
  std::vector<long> steps;  // per subtask
  long switches = 0;
  std::optional<double> specialisation;
  long assembled_steps = 0, grips_made = 0, grips_broken = 0;
  long tsd_count = 0;                // complete intervals
  std::optional<double> tsd_mean;    // s
};

struct GroupResult {
  long robots = 0;
  long robot_steps = 0;
  std::vector<long> steps;  // per subtask, summed over its robots
  long switches = 0;
  std::optional<double> specialisation_mean, division_of_labour_index;
  std::optional<double> assembled_share;  // of its robot-time; physics tier only
  long tsd_count = 0;
  std::optional<double> tsd_mean;
};

struct DivisionOfLabour {
  std::vector<RobotResult> robots;
  std::vector<GroupResult> groups;  // indexed like the scenario's groups
  std::vector<SwitchOver> switch_overs;  // open ones closed at `now`
  bool bodies = false;  // the tier measured grips and t_TSD
  long robot_steps = 0, switches = 0;
  std::optional<double> specialisation_mean, division_of_labour_index;
  long assembled_steps = 0, grips_made = 0, grips_broken = 0;
  std::optional<double> assembled_share;
  long tsd_count = 0, tsd_open = 0;
  std::optional<double> tsd_mean, tsd_median, tsd_max;  // s
};

// `subtasks`: how many the run saw; `now`: control steps done; `dt`: s per
// step; `groups`: how many the scenario has.
DivisionOfLabour divisionOfLabour(const RobotLedger& ledger, std::size_t subtasks, long now,
                                  double dt, std::size_t groups);

// A robot's specialisation from its steps per subtask (docs/outputs.md):
// the distance of its time profile from an even split over the K subtasks,
// 0 for an even split, 1 for one subtask only; nullopt when K < 2 or it
// never worked.
std::optional<double> specialisation(const std::vector<long>& steps, std::size_t subtasks);
// Gorelick et al.'s normalised mutual entropy I(robot; subtask) / H(subtask)
// of a robots x subtasks matrix of steps; nullopt when H(subtask) = 0.
std::optional<double> divisionOfLabourIndex(const std::vector<std::vector<long>>& steps);

}  // namespace swarmsim::simulation
