// Ambient light sensors in a ring, facing outwards.
#include <algorithm>
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct LightRingParams {
  long count = 8;
  double range = 5.0;   // m
  double height = 0.1;  // m above the floor
};

// Reading of one sensor for one light: intensity * cos(incidence) / (1 + d^2)
// within range, 0 behind the sensor or beyond range.
double lightReading(const world::Vec3& sensor, const world::Vec3& facing,
                    const world::LightDefinition& light, double range) {
  const world::Vec3 to_light = light.position - sensor;
  const double d = to_light.norm();
  if (d > range || d == 0) return 0;
  const double incidence = facing.dot(to_light) / d;
  return incidence > 0 ? light.intensity * incidence / (1 + d * d) : 0;
}

class LightRing : public Sensor {
 public:
  explicit LightRing(const LightRingParams& p) : p_(p), ring_(p.count, 0) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto& lights = context.world.definition().lights;
    const double rim = context.world.spec(context.body).radius;
    out.light.resize(ring_.angles.size());
    for (std::size_t k = 0; k < ring_.angles.size(); ++k) {
      const world::Vec2 d = toWorld(context.heading, ring_.directions[k]);
      const world::Vec3 facing(d.x(), d.y(), 0);
      const world::Vec3 sensor =
          world::Vec3(context.pose.x, context.pose.y, p_.height) + facing * rim;
      double value = 0;
      for (const auto& light : lights) value += lightReading(sensor, facing, light, p_.range);
      out.light[k] = {ring_.angles[k], std::max(0.0, withNoise(value, context))};
    }
  }

  double bodyReach() const override { return 0; }

 private:
  LightRingParams p_;
  SensorRing ring_;
};

}  // namespace

void registerLightRing(SensorRegistry& registry) {
  using P = LightRingParams;
  registry.add<LightRing, P>(
      std::string(device_types::kLightRing),
      "ambient light ring: sum over lights of intensity * cos(incidence) / (1 + d^2), within range",
      ParamSchema<P>()
          .integer("count", &P::count, "number of sensors, evenly spaced from the front", 1, 64)
          .number("range", &P::range, "distance beyond which a light is not sensed (m)", 0.01, 100)
          .number("height", &P::height, "height above the floor (m)", 0, 2));
}

}  // namespace swarmsim::robots
