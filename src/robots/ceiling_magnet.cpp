// The magnet on the eye-bot's top: the actuator switches it, the sensor
// tells whether it holds the robot to the ceiling; the world makes and
// breaks the hold. The actuator's parameters are the body's FlightSpec
// magnet fields (the model loader reads them through ceilingMagnet()).
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

ParamSchema<world::FlightSpec> magnetSchema() {
  using P = world::FlightSpec;
  return ParamSchema<P>()
      .number("force", &P::magnet_force, "the magnet lets go of the ceiling above this pull (N)",
              0.01, 1e4)
      .number("reach", &P::magnet_reach,
              "the magnet holds when the robot's top is this close to the ceiling (m)", 0, 1);
}

class CeilingMagnet : public Actuator {
 public:
  explicit CeilingMagnet(const world::FlightSpec&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    if (auto* flight = context.world.part<world::FlightControl>(context.body)) flight->setMagnet(commands.magnet_on);
  }
};

struct MagnetSensorParams {};

class MagnetSensor : public Sensor {
 public:
  explicit MagnetSensor(const MagnetSensorParams&) {}
  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto* flight = context.world.part<world::FlightControl>(context.body);
    out.attached = flight && flight->state().attached;
  }
  double bodyReach() const override { return 0; }
};

}  // namespace

void ceilingMagnet(const std::vector<ParamEntry>& params, world::FlightSpec& flight) {
  magnetSchema().apply(params, flight);
}

void registerCeilingMagnet(SensorRegistry& sensors, ActuatorRegistry& actuators) {
  actuators.add<CeilingMagnet, world::FlightSpec>(
      std::string(device_types::kCeilingMagnet),
      "ceiling magnet: Commands::magnet_on holds the robot to a ferromagnetic ceiling it touches",
      magnetSchema());
  sensors.add<MagnetSensor, MagnetSensorParams>(
      std::string(device_types::kCeilingMagnet),
      "whether the ceiling magnet holds the robot to the ceiling",
      ParamSchema<MagnetSensorParams>());
}

}  // namespace swarmsim::robots
