// The omnidirectional camera: coloured LEDs of robots around, walls block.
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct OmnidirectionalCameraParams {
  double range = 0.6;    // m, centre to centre
  double height = 0.29;  // m, the mirror's height (documentation and rendering)
  std::string link;      // the URDF link it sits on; empty: the body's axis
};

class OmnidirectionalCamera : public Sensor {
 public:
  explicit OmnidirectionalCamera(const OmnidirectionalCameraParams& p) : p_(p) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    out.camera.clear();
    forEachRobotInSight(
        context, p_.range, [&](world::BodyId other) { return !context.signals[other].leds.isOff(); },
        [&](world::BodyId other, double distance, double angle) {
          out.camera.push_back({context.signals[other].leds, angle, withNoise(distance, context)});
        });
  }

  double bodyReach() const override { return p_.range; }

 private:
  OmnidirectionalCameraParams p_;
};

}  // namespace

void registerOmnidirectionalCamera(SensorRegistry& registry) {
  using P = OmnidirectionalCameraParams;
  registry.add<OmnidirectionalCamera, P>(
      std::string(device_types::kOmnidirectionalCamera),
      "omnidirectional camera: LED colour, angle and distance of lit robots in range, walls block",
      ParamSchema<P>()
          .number("range", &P::range, "how far LEDs are seen, centre to centre (m)", 0.01, 20)
          .number("height", &P::height, "height of the camera mirror (m)", 0, 3)
          .text("link", &P::link,
                "the URDF link it sits on (none: the body's axis); angles and distances then from that "
                "link, along its heading"));
}

}  // namespace swarmsim::robots
