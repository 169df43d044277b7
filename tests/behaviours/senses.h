#pragma once
// Hand-built sensor readings to drive a controller step by step.
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "control/controller.h"
#include "control/readings.h"

namespace swarmsim::behaviours::testing {

inline constexpr double kPi = std::numbers::pi;

struct Senses {
  std::vector<ProximityReading> proximity;
  std::vector<LightReading> light;
  std::vector<GroundReading> ground;
  std::vector<CameraBlob> camera;
  bool carrying = false;
  std::optional<ForceReading> forces;

  // 16 clear proximity sensors, 8 dark light sensors, 4 ground sensors on floor.
  Senses() : ground(4, GroundReading{1.0}) {
    for (int k = 0; k < 16; ++k) proximity.push_back({2 * kPi * k / 16, 0.0});
    for (int k = 0; k < 8; ++k) light.push_back({2 * kPi * k / 8, 0.0});
  }
  // The light ring as lit by a light at `bearing` (rad).
  Senses& lightAt(double bearing) {
    for (auto& r : light) r.value = std::max(0.0, std::cos(r.angle - bearing));
    return *this;
  }
  // Every ground sensor reads `grey`.
  Senses& on(double grey) {
    for (auto& g : ground) g.value = grey;
    return *this;
  }
  // The proximity sensor nearest to `bearing` reads `value`.
  Senses& obstacleAt(double bearing, double value) {
    const auto k = static_cast<std::size_t>(std::lround(bearing / (2 * kPi) * 16 + 16)) % 16;
    proximity[k].value = value;
    return *this;
  }
  Senses& blob(Colour colour, double bearing, double distance) {
    camera.push_back({colour, bearing, distance});
    return *this;
  }
  // Both wheel motors apply `torque` (N m).
  Senses& wheelTorque(double torque) {
    forces = ForceReading{torque, torque};
    return *this;
  }
  Senses& holding(bool prey) {
    carrying = prey;
    return *this;
  }
  Readings readings() const {
    Readings r;
    r.proximity = proximity;
    r.light = light;
    r.ground = ground;
    r.camera = camera;
    r.carrying_prey = carrying;
    r.forces = forces;
    return r;
  }
};

inline constexpr double kFloor = 1.0;
inline constexpr double kExchange = 0.5;
inline constexpr double kNest = 0.25;
inline constexpr double kSource = 0.0;

inline Commands step(Controller& controller, const Senses& senses) {
  Commands out;
  controller.step(senses.readings(), out);
  return out;
}

}  // namespace swarmsim::behaviours::testing
