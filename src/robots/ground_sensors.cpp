// Ground sensors under the base, reading the floor's grey level.
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct GroundSensorsParams {
  long count = 4;
  double offset = 0.04;  // m from the body centre
};

class GroundSensors : public Sensor {
 public:
  // The first sensor sits 45 degrees left of the front, the rest evenly CCW.
  explicit GroundSensors(const GroundSensorsParams& p) : p_(p) {
    for (long k = 0; k < p.count; ++k) {
      const double a = M_PI / 4 + 2 * M_PI * k / p.count;
      offsets_.emplace_back(p.offset * std::cos(a), p.offset * std::sin(a));
    }
  }

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const world::Vec2 centre(context.pose.x, context.pose.y);
    out.ground.resize(offsets_.size());
    for (std::size_t k = 0; k < offsets_.size(); ++k)
      out.ground[k] = {withNoise(context.world.groundAt(centre + toWorld(context.heading, offsets_[k])), context)};
  }

  double bodyReach() const override { return 0; }

 private:
  GroundSensorsParams p_;
  std::vector<world::Vec2> offsets_;  // body frame, m
};

}  // namespace

void registerGroundSensors(SensorRegistry& registry) {
  using P = GroundSensorsParams;
  registry.add<GroundSensors, P>(
      std::string(device_types::kGroundSensors),
      "ground sensors under the base: grey level of the floor (0 black, 1 white)",
      ParamSchema<P>()
          .integer("count", &P::count, "number of sensors, evenly spaced from 45 deg left", 1, 16)
          .number("offset", &P::offset, "distance from the body centre (m)", 0, 1));
}

}  // namespace swarmsim::robots
