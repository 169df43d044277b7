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
    for (long k = 0; k < p.count; ++k) angles_.push_back(M_PI / 4 + 2 * M_PI * k / p.count);
  }

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    out.ground.resize(angles_.size());
    for (std::size_t k = 0; k < angles_.size(); ++k) {
      const double a = context.pose.yaw + angles_[k];
      const world::Vec2 at(context.pose.x + p_.offset * std::cos(a),
                           context.pose.y + p_.offset * std::sin(a));
      out.ground[k] = {withNoise(context.world.groundAt(at), context)};
    }
  }

  double range() const override { return p_.offset; }

 private:
  GroundSensorsParams p_;
  std::vector<double> angles_;
};

}  // namespace

void registerGroundSensors(SensorRegistry& registry) {
  using P = GroundSensorsParams;
  registry.add<GroundSensors, P>(
      "ground_sensors", "ground sensors under the base: grey level of the floor (0 black, 1 white)",
      ParamSchema<P>()
          .integer("count", &P::count, "number of sensors, evenly spaced from 45 deg left", 1, 16)
          .number("offset", &P::offset, "distance from the body centre (m)", 0, 1));
}

}  // namespace swarmsim::robots
