#pragma once
// How a swarm splits between the two subtasks of a sequential task, and when
// that split has settled (docs/outputs.md, "Allocation"). Shared by every
// tier, so that the model, the abstract agents and the physics runs measure
// convergence the same way.
#include <optional>
#include <span>
#include <vector>

#include "scenario/scenario.h"

namespace swarmsim::simulation {

// Storers / harvesters; nullopt without harvesters.
std::optional<double> storerHarvesterRatio(double storers, double harvesters);
// Storers / (storers + harvesters); nullopt without robots.
std::optional<double> storerShare(double storers, double harvesters);

using scenario::ConvergenceRule;

// The time, counted from `from`, after which the storer share averaged over
// a window centred on each sample stays within the tolerance of its settled
// value (its average over the second half of the segment) until `to`. The
// segment holds the samples after `from` up to `to`: a sample taken at an
// event's time shows the swarm before it. The earliest possible answer is
// half a window. `times` (s, increasing) and `shares` are samples; a sample
// without robots (NaN) counts in no average. nullopt when the segment is
// shorter than two windows or the share never settles.
// How a run's allocation settled, by the rules above.
struct SettledAllocation {
  // From the mean counts over the second half of the last segment.
  std::optional<double> ratio, share;
  struct Segment {
    double from;                             // s
    std::optional<double> convergence_time;  // s after `from`
  };
  std::vector<Segment> segments;  // from the start and from each population change
};

// `storers` and `harvesters` sampled at `times`; `changes`: when robots left
// or joined (s, increasing; one at 0 starts no segment); `end`: the run's.
SettledAllocation settleAllocation(std::span<const double> times, std::span<const double> storers,
                                   std::span<const double> harvesters,
                                   std::span<const double> changes, double end,
                                   const ConvergenceRule& rule);

std::optional<double> convergenceTime(std::span<const double> times, std::span<const double> shares,
                                      double from, double to, const ConvergenceRule& rule);

}  // namespace swarmsim::simulation
