// IR sensors at the rim looking down: they see holes (troughs, a drop-off)
// before the robot drives into them.
#include <algorithm>
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct GroundProximityParams {
  long count = 8;
  double offset = 0.05;  // m from the body's axis
  double height = 0.02;  // m above the wheels' ground
  double range = 0.05;   // m below ground level where the reading reaches 0
};

class GroundProximity : public Sensor {
 public:
  // The first sensor looks down in front of the robot, the rest evenly CCW.
  explicit GroundProximity(const GroundProximityParams& p) : p_(p), ring_(p.count, 0) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const world::Vec3 base = context.world.position(context.body);
    const Eigen::Quaterniond attitude = context.world.orientation(context.body);
    out.ground_proximity.resize(ring_.angles.size());
    for (std::size_t k = 0; k < ring_.angles.size(); ++k) {
      const world::Vec2& d = ring_.directions[k];
      const world::Vec3 at = base + attitude * world::Vec3(p_.offset * d.x(), p_.offset * d.y(), p_.height);
      const double drop = at.z() - p_.height - context.world.groundHeight({at.x(), at.y()});
      const double value = 1 - std::clamp(drop, 0.0, p_.range) / p_.range;
      out.ground_proximity[k] = {ring_.angles[k], std::min(1.0, withNoise(value, context))};
    }
  }

  double bodyReach() const override { return 0; }

 private:
  GroundProximityParams p_;
  SensorRing ring_;
};

}  // namespace

void registerGroundProximity(SensorRegistry& registry) {
  using P = GroundProximityParams;
  registry.add<GroundProximity, P>(
      std::string(device_types::kGroundProximity),
      "IR sensors at the rim looking down: 1 over ground at the wheels' level, 0 over a hole "
      "at least `range` deep",
      ParamSchema<P>()
          .integer("count", &P::count, "number of sensors, evenly spaced from the front", 1, 32)
          .number("offset", &P::offset, "distance from the body's axis (m)", 0, 1)
          .number("height", &P::height, "height above the wheels' ground (m)", 0, 1)
          .number("range", &P::range, "depth below ground level that reads 0 (m)", 0.001, 1));
}

}  // namespace swarmsim::robots
