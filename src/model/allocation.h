#pragma once
// How a swarm splits between the two subtasks of a sequential task, and when
// that split has settled (docs/outputs.md, "Allocation"). Shared by every
// tier, so that the model, the abstract agents and the physics runs measure
// convergence the same way.
#include <optional>
#include <span>

namespace swarmsim::model {

// Storers / harvesters; nullopt without harvesters.
std::optional<double> storerHarvesterRatio(double storers, double harvesters);
// Storers / (storers + harvesters); nullopt without robots.
std::optional<double> storerShare(double storers, double harvesters);

struct ConvergenceRule {
  double tolerance = 0.05;  // of the storer share (0.05: half a robot in ten)
  double window = 60;       // s of trailing average
};

// The time, counted from `from`, after which the storer share averaged over
// the trailing window stays within the tolerance of its settled value (its
// average over the second half of [from, to)) until `to`. `times` (s,
// increasing) and `shares` are samples; a sample without robots (NaN)
// breaks no rule but counts in no average. nullopt when the segment is
// shorter than two windows or the share never settles.
std::optional<double> convergenceTime(std::span<const double> times, std::span<const double> shares,
                                      double from, double to, const ConvergenceRule& rule);

}  // namespace swarmsim::model
