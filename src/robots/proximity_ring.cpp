// IR proximity sensors evenly spaced in a ring around the body.
#include <algorithm>
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct ProximityRingParams {
  long count = 24;
  double range = 0.15;       // m, from the body's rim
  double height = 0.06;      // m above the floor
  double first_angle = 0.0;  // rad, CCW from the front
};

class ProximityRing : public Sensor {
 public:
  explicit ProximityRing(const ProximityRingParams& p) : p_(p), ring_(p.count, p.first_angle) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    auto& distances = out.scratch_distances;
    distances.resize(ring_.angles.size());
    context.world.rimRayDistances(context.body, p_.height, ring_.directions, p_.range, context.nearby,
                                  distances);
    out.proximity.resize(ring_.angles.size());
    for (std::size_t k = 0; k < ring_.angles.size(); ++k) {
      const double ideal = distances[k] >= p_.range ? 0.0 : 1.0 - distances[k] / p_.range;
      out.proximity[k] = {ring_.angles[k], std::clamp(withNoise(ideal, context), 0.0, 1.0)};
    }
  }

  double bodyReach() const override { return p_.range; }

 private:
  ProximityRingParams p_;
  SensorRing ring_;
};

}  // namespace

void registerProximityRing(SensorRegistry& registry) {
  using P = ProximityRingParams;
  registry.add<ProximityRing, P>(
      std::string(device_types::kProximityRing),
      "IR proximity ring: value 1 - d/range for the nearest wall or body within range, else 0",
      ParamSchema<P>()
          .integer("count", &P::count, "number of sensors, evenly spaced", 1, 256)
          .number("range", &P::range, "detection range from the rim (m)", 0.001, 5)
          .number("height", &P::height, "height above the floor (m)", 0, 2)
          .number("first_angle", &P::first_angle, "angle of the first sensor (rad, CCW from front)",
                  -2 * M_PI, 2 * M_PI));
}

}  // namespace swarmsim::robots
