#pragma once
// Heading arithmetic for a differential-drive robot: where the light is,
// whether an obstacle is near, and the wheel speeds that turn towards a
// bearing. Bearings are radians, counter-clockwise, 0 = the robot's front.
#include <limits>
#include <optional>
#include <span>

#include "control/readings.h"

namespace swarmsim::behaviours {

struct WheelSpeeds {
  double left;   // m/s
  double right;  // m/s
};

// The bearing wrapped to [-pi, pi].
double wrapBearing(double bearing);

// Bearing of the light: the ring's readings summed as vectors; nullopt when
// no sensor sees it.
std::optional<double> lightBearing(std::span<const LightReading> light);

// The bearing to head for the light, or away from it; straight on (0) when
// no sensor sees it.
double towardLight(const std::optional<double>& light);
double awayFromLight(const std::optional<double>& light);

// The strongest proximity reading within `half_width` (rad) of `bearing`.
double proximityToward(std::span<const ProximityReading> proximity, double bearing,
                       double half_width);

// True when any proximity reading exceeds `threshold`.
bool perceivesObstacle(std::span<const ProximityReading> proximity, double threshold);

// The nearest blob of `colour` the camera sees within `within` m, if any.
std::optional<CameraBlob> nearestShowing(std::span<const CameraBlob> camera, Colour colour,
                                         double within = std::numeric_limits<double>::infinity());

// Wheel speeds that drive at `speed` (m/s) towards `bearing`: straight at 0,
// pivoting on one wheel at +-pi/4, turning on the spot beyond +-pi/2.
WheelSpeeds wheelsToward(double bearing, double speed);

}  // namespace swarmsim::behaviours
