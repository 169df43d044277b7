// The infrared range-and-bearing device: the receiver is a sensor, the
// emitter an actuator. A message sent in one step is received in the next.
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct ReceiverParams {
  double range = 3.0;  // m, centre to centre
};

class RangeAndBearingReceiver : public Sensor {
 public:
  explicit RangeAndBearingReceiver(const ReceiverParams& p) : p_(p) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    out.range_and_bearing.clear();
    forEachRobotInSight(
        context, p_.range, [&](world::BodyId other) { return context.signals[other].broadcasting; },
        [&](world::BodyId other, double range, double bearing) {
          out.range_and_bearing.push_back(
              {withNoise(range, context), bearing, context.signals[other].message});
        });
  }

  double bodyReach() const override { return p_.range; }

 private:
  ReceiverParams p_;
};

struct EmitterParams {};

class RangeAndBearingEmitter : public Actuator {
 public:
  explicit RangeAndBearingEmitter(const EmitterParams&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    context.signals.broadcasting = true;
    context.signals.message = commands.send_message ? commands.message : Message{};
  }
};

}  // namespace

void registerRangeAndBearing(SensorRegistry& sensors, ActuatorRegistry& actuators) {
  sensors.add<RangeAndBearingReceiver, ReceiverParams>(
      "range_and_bearing",
      "range-and-bearing receiver: range, bearing and message of emitters in line of sight",
      ParamSchema<ReceiverParams>().number("range", &ReceiverParams::range,
                                           "reception range, centre to centre (m)", 0.01, 50));
  actuators.add<RangeAndBearingEmitter, EmitterParams>(
      "range_and_bearing",
      "range-and-bearing emitter: makes the robot visible and sends Commands::message",
      ParamSchema<EmitterParams>());
}

}  // namespace swarmsim::robots
