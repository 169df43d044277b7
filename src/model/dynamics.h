#pragma once
// Tier 1, second half (docs/model.md): a deterministic mean-field model of
// how the swarm's split between harvesters and storers evolves from the start
// under the sigmoid switching rule. Robots are fluid masses on delay lines
// (the travel legs of the flow balance) and in two waiting populations kept
// by waiting time t_w (offering harvesters, seeking storers).
#include <optional>
#include <vector>

#include "common/result.h"
#include "simulation/allocation.h"
#include "model/flow_model.h"
#include "scenario/scenario.h"

namespace swarmsim::model {

struct AllocationDynamics {
  struct Sample {
    long step = 0;                       // control steps done
    double time = 0;                     // s
    double harvesters = 0, storers = 0;  // expected robots in each subtask
    double delivered = 0;                // expected prey delivered so far
  };
  // Every outputs.timeseries_every control steps and after the last, as the
  // simulation's timeseries.csv.
  std::vector<Sample> samples;
  double settled_share = 0;  // storers / robots, averaged over the run's second half
  double settled_ratio = 0;  // storers / harvesters of the same averages (inf without harvesters)
  double prey = 0;           // P, delivered by the end of the run
  // The scenario's (outputs.convergence), as the simulation tiers use it.
  scenario::ConvergenceRule convergence_rule;
  std::optional<double> convergence_time;  // s, by convergence_rule from the start
  // From the start and from each event that removes, disables or adds robots.
  std::vector<simulation::SettledAllocation::Segment> segments;
  long events_ignored = 0;  // not modelled: parameter changes (`set`), pushes, faults
};

// Needs a scenario predictFlow accepts, whose robots switch by the sigmoid
// rule (switching: sigmoid, strategy: partitioned); `flow` is its prediction.
Result<AllocationDynamics> predictAllocation(const scenario::ScenarioDefinition& scenario,
                                             const FlowPrediction& flow);

}  // namespace swarmsim::model
