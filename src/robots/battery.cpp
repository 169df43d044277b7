// The eye-bot's battery gauge: the charge left as a fraction of a full
// battery (the body's FlightSpec::battery). Exact: a gauge's error is not
// modelled.
#include <algorithm>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct BatteryParams {};

class Battery : public Sensor {
 public:
  explicit Battery(const BatteryParams&) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const double full = context.world.spec(context.body).flight.battery;
    const auto* flight = context.world.part<world::FlightControl>(context.body);
    out.battery = std::clamp((flight ? flight->state().battery : 0.0) / full, 0.0, 1.0);
  }

  double bodyReach() const override { return 0; }
};

}  // namespace

void registerBattery(SensorRegistry& registry) {
  registry.add<Battery, BatteryParams>(
      std::string(device_types::kBattery), "charge left, from 0 (empty) to 1 (full)",
      ParamSchema<BatteryParams>());
}

}  // namespace swarmsim::robots
