// The omnidirectional camera: coloured LEDs of robots around, walls block.
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct OmnidirectionalCameraParams {
  double range = 0.6;    // m, centre to centre
  double height = 0.29;  // m, the mirror's height (documentation and rendering)
};

class OmnidirectionalCamera : public Sensor {
 public:
  explicit OmnidirectionalCamera(const OmnidirectionalCameraParams& p) : p_(p) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const world::Vec2 self(context.pose.x, context.pose.y);
    const world::Vec2 heading(std::cos(context.pose.yaw), std::sin(context.pose.yaw));
    auto& near = out.scratch_bodies;
    near.clear();
    context.world.bodiesNear(self, p_.range, context.body, near);
    out.camera.clear();
    for (world::BodyId other : near) {
      const Colour leds = context.signals[other].leds;
      if (leds.isOff()) continue;
      const world::Pose2 p = context.world.pose(other);
      const world::Vec2 offset = world::Vec2(p.x, p.y) - self;
      const double distance = offset.norm();
      if (distance > p_.range || context.world.wallsBlock(self, {p.x, p.y})) continue;
      const double angle = relativeAngle(heading, offset);
      out.camera.push_back({leds, angle, withNoise(distance, context)});
    }
  }

  double range() const override { return p_.range; }

 private:
  OmnidirectionalCameraParams p_;
};

}  // namespace

void registerOmnidirectionalCamera(SensorRegistry& registry) {
  using P = OmnidirectionalCameraParams;
  registry.add<OmnidirectionalCamera, P>(
      "omnidirectional_camera",
      "omnidirectional camera: LED colour, angle and distance of lit robots in range, walls block",
      ParamSchema<P>()
          .number("range", &P::range, "how far LEDs are seen, centre to centre (m)", 0.01, 20)
          .number("height", &P::height, "height of the camera mirror (m)", 0, 3));
}

}  // namespace swarmsim::robots
