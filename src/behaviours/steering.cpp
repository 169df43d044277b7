#include "behaviours/steering.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmsim::behaviours {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

double wrapBearing(double bearing) {
  return std::abs(bearing) <= kPi ? bearing : std::remainder(bearing, 2 * kPi);
}

double towardLight(const std::optional<double>& light) { return light.value_or(0); }
double awayFromLight(const std::optional<double>& light) {
  return light ? wrapBearing(*light + kPi) : 0;
}

std::optional<double> lightBearing(std::span<const LightReading> light) {
  double x = 0, y = 0;
  for (const LightReading& r : light) {
    if (r.value == 0) continue;  // most of the ring faces away: skip its trigonometry
    x += r.value * std::cos(r.angle);
    y += r.value * std::sin(r.angle);
  }
  if (x == 0 && y == 0) return std::nullopt;
  return std::atan2(y, x);
}

double proximityToward(std::span<const ProximityReading> proximity, double bearing,
                       double half_width) {
  double strongest = 0;
  for (const ProximityReading& r : proximity)
    if (std::abs(wrapBearing(r.angle - bearing)) <= half_width) strongest = std::max(strongest, r.value);
  return strongest;
}

bool perceivesObstacle(std::span<const ProximityReading> proximity, double threshold) {
  return std::any_of(proximity.begin(), proximity.end(),
                     [threshold](const ProximityReading& r) { return r.value > threshold; });
}

std::optional<CameraBlob> nearestShowing(std::span<const CameraBlob> camera, Colour colour,
                                         double within) {
  std::optional<CameraBlob> nearest;
  for (const CameraBlob& blob : camera)
    if (blob.colour == colour && blob.distance <= within && (!nearest || blob.distance < nearest->distance))
      nearest = blob;
  return nearest;
}

WheelSpeeds wheelsToward(double bearing, double speed) {
  const double turn = 4 * wrapBearing(bearing) / kPi;
  return {speed * std::clamp(1 - turn, -1.0, 1.0), speed * std::clamp(1 + turn, -1.0, 1.0)};
}

}  // namespace swarmsim::behaviours
