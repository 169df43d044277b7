#include "simulation/allocation.h"

#include <cmath>
#include <vector>

namespace swarmsim::simulation {

std::optional<double> storerHarvesterRatio(double storers, double harvesters) {
  if (harvesters <= 0) return std::nullopt;
  return storers / harvesters;
}

std::optional<double> storerShare(double storers, double harvesters) {
  if (storers + harvesters <= 0) return std::nullopt;
  return storers / (storers + harvesters);
}

std::optional<double> convergenceTime(std::span<const double> times, std::span<const double> shares,
                                      double from, double to, const ConvergenceRule& rule) {
  if (to - from < 2 * rule.window) return std::nullopt;
  // The segment's samples, [first, last).
  std::size_t first = 0;
  while (first < times.size() && times[first] <= from) ++first;
  std::size_t last = first;
  while (last < times.size() && times[last] <= to) ++last;
  double settled_sum = 0;
  long settled_count = 0;
  const double half = (from + to) / 2;
  for (std::size_t i = first; i < last; ++i)
    if (times[i] >= half && !std::isnan(shares[i])) {
      settled_sum += shares[i];
      ++settled_count;
    }
  if (settled_count == 0) return std::nullopt;
  const double settled = settled_sum / static_cast<double>(settled_count);
  // Centred averages from half a window into the segment to half a window
  // before its end; the last one out of tolerance decides.
  const double half_window = rule.window / 2;
  std::optional<double> converged;
  double sum = 0;
  long count = 0;
  std::size_t head = first, tail = first;  // the window is [tail, head)
  for (std::size_t i = first; i < last; ++i) {
    if (times[i] < from + half_window) continue;
    if (times[i] > to - half_window) break;
    for (; head < last && times[head] < times[i] + half_window; ++head)
      if (!std::isnan(shares[head])) sum += shares[head], ++count;
    for (; times[tail] < times[i] - half_window; ++tail)
      if (!std::isnan(shares[tail])) sum -= shares[tail], --count;
    const bool within = count > 0 && std::abs(sum / static_cast<double>(count) - settled) <= rule.tolerance;
    if (!within) converged.reset();
    else if (!converged) converged = times[i] - from;
  }
  return converged;
}

SettledAllocation settleAllocation(std::span<const double> times, std::span<const double> storers,
                                   std::span<const double> harvesters,
                                   std::span<const double> changes, double end,
                                   const ConvergenceRule& rule) {
  std::vector<double> shares;
  for (std::size_t i = 0; i < times.size(); ++i)
    shares.push_back(storerShare(storers[i], harvesters[i]).value_or(NAN));
  std::vector<double> starts{0};
  for (double t : changes)
    if (t > starts.back()) starts.push_back(t);
  SettledAllocation settled;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const double to = k + 1 < starts.size() ? starts[k + 1] : end;
    settled.segments.push_back({starts[k], convergenceTime(times, shares, starts[k], to, rule)});
  }
  double storer_sum = 0, harvester_sum = 0;
  const double half = (starts.back() + end) / 2;
  for (std::size_t i = 0; i < times.size(); ++i)
    if (times[i] >= half) storer_sum += storers[i], harvester_sum += harvesters[i];
  settled.ratio = storerHarvesterRatio(storer_sum, harvester_sum);
  settled.share = storerShare(storer_sum, harvester_sum);
  return settled;
}

}  // namespace swarmsim::simulation
