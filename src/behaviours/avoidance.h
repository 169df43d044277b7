#pragma once
// Obstacle avoidance with a short memory, for robots that meet head-on in
// crowds: a robot turns on the spot away from what blocks its way ahead (not
// what lies beside it), keeps turning the same way until the way is clear,
// then drives straight for a few steps before heading for its goal again.
// Without the memory two robots facing each other turn away and straight
// back, and a corner holds a robot that turns left and right in turn.
#include <optional>
#include <span>

#include "control/random.h"
#include "control/readings.h"

namespace swarmsim::behaviours {

// Bearings within half_width of centre (rad).
struct Sector {
  double centre;
  double half_width;
};

class Avoidance {
 public:
  // `threshold`: proximity value above which a reading is an obstacle.
  Avoidance(double threshold, RandomStream& random) : threshold_(threshold), random_(&random) {}

  // The bearing (rad) to drive towards this step on the way to `goal`.
  // Readings inside `ignored` (a robot to be touched) are no obstacle.
  double bearing(double goal, std::span<const ProximityReading> proximity,
                 std::optional<Sector> ignored);

 private:
  // Which side blocks the way ahead (> 0 left, < 0 right, 0 dead ahead);
  // nullopt when the way ahead is clear.
  std::optional<double> blockedSide(std::span<const ProximityReading> proximity,
                                    std::optional<Sector> ignored) const;

  double threshold_;
  RandomStream* random_;
  int turning_ = 0;          // +1 turning left, -1 turning right, 0 not blocked
  long straight_steps_ = 0;  // control steps left to drive straight after a turn
};

}  // namespace swarmsim::behaviours
