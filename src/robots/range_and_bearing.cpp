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
    const world::Vec2 self(context.pose.x, context.pose.y);
    const world::Vec2 heading(std::cos(context.pose.yaw), std::sin(context.pose.yaw));
    auto& near = out.scratch_bodies;
    near.clear();
    context.world.bodiesNear(self, p_.range, context.body, near);
    out.range_and_bearing.clear();
    for (world::BodyId other : near) {
      const Signals& emitter = context.signals[other];
      if (!emitter.broadcasting) continue;
      const world::Pose2 p = context.world.pose(other);
      const world::Vec2 offset = world::Vec2(p.x, p.y) - self;
      const double range = offset.norm();
      if (range > p_.range || context.world.wallsBlock(self, {p.x, p.y})) continue;
      const double bearing = relativeAngle(heading, offset);
      out.range_and_bearing.push_back({withNoise(range, context), bearing, emitter.message});
    }
  }

  double range() const override { return p_.range; }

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
