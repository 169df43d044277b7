// The colour LED ring that other robots' cameras see.
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct LedRingParams {
  long count = 8;
};

class LedRing : public Actuator {
 public:
  explicit LedRing(const LedRingParams&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    context.signals.leds = commands.leds;
  }
};

}  // namespace

void registerLedRing(ActuatorRegistry& registry) {
  registry.add<LedRing, LedRingParams>(
      std::string(device_types::kLedRing), "colour LED ring, all LEDs one colour (Commands::leds)",
      ParamSchema<LedRingParams>().integer("count", &LedRingParams::count, "number of LEDs", 1, 64));
}

}  // namespace swarmsim::robots
