#pragma once
// How a swarm splits between the two subtasks of a sequential task, and when
// that split has settled (docs/outputs.md, "Allocation"). Shared by every
// tier, so that the model, the abstract agents and the physics runs measure
// convergence the same way.
#include <optional>
#include <span>

#include "scenario/scenario.h"

namespace swarmsim::model {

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
std::optional<double> convergenceTime(std::span<const double> times, std::span<const double> shares,
                                      double from, double to, const ConvergenceRule& rule);

}  // namespace swarmsim::model
