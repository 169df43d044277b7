#include "behaviours/avoidance.h"

#include <cmath>
#include <numbers>

#include "behaviours/steering.h"

namespace swarmsim::behaviours {

namespace {
constexpr double kPi = std::numbers::pi;
// Half-width of the sector that counts as "the way ahead" (rad, about 34 deg):
// what lies beside the path, however close, does not stop a robot, so that
// robots keep moving through a crowd. Chosen off the sensor spacing of both
// the 16 and the 24 sensor rings.
constexpr double kAheadHalfWidth = 0.6;
// Straight run after a turn, control steps (0.04 to 0.12 m at 0.1 m/s):
// random, so that two robots that met part instead of meeting again.
constexpr long kStraightStepsMin = 2;
constexpr long kStraightStepsMax = 6;
}  // namespace

double Avoidance::bearing(double goal, std::span<const ProximityReading> proximity,
                          std::optional<Sector> ignored) {
  if (const auto side = blockedSide(proximity, ignored)) {
    if (turning_ == 0) {
      const bool turn_left = *side == 0 ? random_->uniform() < 0.5 : *side < 0;
      turning_ = turn_left ? 1 : -1;
      straight_steps_ = random_->uniformInt(kStraightStepsMin, kStraightStepsMax);
    }
    return turning_ * kPi / 2;
  }
  turning_ = 0;
  if (straight_steps_ > 0) {
    --straight_steps_;
    return 0;
  }
  return goal;
}

std::optional<double> Avoidance::blockedSide(std::span<const ProximityReading> proximity,
                                             std::optional<Sector> ignored) const {
  std::optional<double> side;
  for (const ProximityReading& r : proximity) {
    if (r.value <= threshold_ || std::abs(wrapBearing(r.angle)) > kAheadHalfWidth) continue;
    if (ignored && std::abs(wrapBearing(r.angle - ignored->centre)) <= ignored->half_width)
      continue;
    side = side.value_or(0) + r.value * std::sin(r.angle);
  }
  return side;
}

}  // namespace swarmsim::behaviours
