#pragma once
// Zone recognition from the ground sensors: which floor zone the robot is on.
#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "control/readings.h"

namespace swarmsim::behaviours {

// Each reading votes for its nearest grey level; the zone changes only when
// more than half of the sensors agree on it. Nearest-level voting absorbs
// the sensors' multiplicative noise, the majority absorbs a robot straddling
// a zone edge (it keeps the zone it had until most of it has crossed). Z's
// values are 0 .. N-1, levels[k] the grey level of zone Z(k); the levels
// must differ.
template <class Z, std::size_t N>
class GroundRecogniser {
 public:
  GroundRecogniser(std::array<double, N> levels, Z start) : levels_(levels), current_(start) {}

  // Reads this step's ground sensors; returns the zone the robot is on.
  Z update(std::span<const GroundReading> ground) {
    std::array<std::size_t, N> votes{};
    for (const GroundReading& reading : ground) ++votes[nearest(reading.value)];
    for (std::size_t k = 0; k < N; ++k)
      if (2 * votes[k] > ground.size()) current_ = static_cast<Z>(k);
    return current_;
  }

 private:
  std::size_t nearest(double grey) const {
    std::size_t best = 0;
    for (std::size_t k = 1; k < N; ++k)
      if (std::abs(grey - levels_[k]) < std::abs(grey - levels_[best])) best = k;
    return best;
  }

  std::array<double, N> levels_;
  Z current_;
};

// The foraging arena's zones (E1 to E4).
enum class Zone { floor, exchange, nest, source };

// The grey level each zone is painted with, in [0, 1].
struct ZoneLevels {
  double floor = 1.0;
  double exchange = 0.5;
  double nest = 0.25;
  double source = 0.0;
};

class ZoneRecogniser : public GroundRecogniser<Zone, 4> {
 public:
  explicit ZoneRecogniser(ZoneLevels l)
      : GroundRecogniser({l.floor, l.exchange, l.nest, l.source}, Zone::floor) {}
};

}  // namespace swarmsim::behaviours
