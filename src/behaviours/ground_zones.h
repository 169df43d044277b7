#pragma once
// Zone recognition from the ground sensors: which floor zone the robot is on.
#include <span>

#include "control/readings.h"

namespace swarmsim::behaviours {

enum class Zone { floor, exchange, nest, source };

// The grey level each zone is painted with, in [0, 1]; the levels must differ.
struct ZoneLevels {
  double floor = 1.0;
  double exchange = 0.5;
  double nest = 0.25;
  double source = 0.0;

  double of(Zone zone) const;
  // The zone whose level is closest to `grey`.
  Zone nearest(double grey) const;
};

// Each reading votes for its nearest level; the zone changes only when more
// than half of the sensors agree on it. Nearest-level voting absorbs the
// sensors' multiplicative noise, the majority absorbs a robot straddling a
// zone edge (it keeps the zone it had until most of it has crossed).
class ZoneRecogniser {
 public:
  explicit ZoneRecogniser(ZoneLevels levels) : levels_(levels) {}
  // Reads this step's ground sensors; returns the zone the robot is on.
  Zone update(std::span<const GroundReading> ground);

 private:
  ZoneLevels levels_;
  Zone current_ = Zone::floor;
};

}  // namespace swarmsim::behaviours
