// The infrared range-and-bearing device: the receiver is a sensor, the
// emitter an actuator. A message sent in one step is received in the next.
// It works in 3D between any robots that carry one (the foot-bot's, the
// eye-bot's): range, bearing and elevation from receiver to emitter.
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct ReceiverParams {
  double range = 3.0;   // m, emitter to receiver
  double height = 0.1;  // m above the body's bottom (on a link: above its origin)
  std::string link;     // the URDF link it sits on; empty: the body's axis
};

class RangeAndBearingReceiver : public Sensor {
 public:
  explicit RangeAndBearingReceiver(const ReceiverParams& p) : p_(p) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    out.range_and_bearing.clear();
    const world::LinkPose on = context.mount ? *context.mount
                                             : world::LinkPose{context.world.position(context.body),
                                                               context.world.orientation(context.body)};
    const world::Vec3 receiver = on.position + on.orientation * world::Vec3(0, 0, p_.height);
    const Eigen::Quaterniond to_body = on.orientation.conjugate();
    forEachRobotInView(
        context, receiver,
        [&](world::BodyId other) -> std::optional<world::Vec3> {
          const Signals& emitter = context.signals[other];
          if (!emitter.broadcasting) return std::nullopt;
          const world::Vec3 at = onAxis(context.world, other, emitter.emitter_height);
          if ((at - receiver).squaredNorm() > p_.range * p_.range) return std::nullopt;
          return at;
        },
        [&](world::BodyId other, const world::Vec3& offset) {
          const auto [bearing, elevation] = bearingElevation(to_body * offset);
          out.range_and_bearing.push_back({withNoise(offset.norm(), context), bearing, elevation,
                                           context.signals[other].message});
        });
  }

  double bodyReach() const override { return p_.range; }

 private:
  ReceiverParams p_;
};

struct EmitterParams {
  double height = 0.1;  // m above the body's bottom
};

class RangeAndBearingEmitter : public Actuator {
 public:
  explicit RangeAndBearingEmitter(const EmitterParams& p) : p_(p) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    context.signals.broadcasting = true;
    context.signals.emitter_height = p_.height;
    context.signals.message = commands.send_message ? commands.message : Message{};
  }

 private:
  EmitterParams p_;
};

}  // namespace

void registerRangeAndBearing(SensorRegistry& sensors, ActuatorRegistry& actuators) {
  sensors.add<RangeAndBearingReceiver, ReceiverParams>(
      std::string(device_types::kRangeAndBearing),
      "range-and-bearing receiver: range, bearing, elevation and message of emitters in line of "
      "sight (walls and shelves block)",
      ParamSchema<ReceiverParams>()
          .number("range", &ReceiverParams::range, "reception range, emitter to receiver (m)", 0.01,
                  50)
          .number("height", &ReceiverParams::height,
                  "the receiver above the body's bottom, or above its link's origin (m)", 0, 3)
          .text("link", &ReceiverParams::link,
                "the URDF link it sits on (none: the body's axis); its bearings then in that link's frame"));
  actuators.add<RangeAndBearingEmitter, EmitterParams>(
      std::string(device_types::kRangeAndBearing),
      "range-and-bearing emitter: makes the robot visible and sends Commands::message",
      ParamSchema<EmitterParams>().number("height", &EmitterParams::height,
                                          "the emitter above the body's bottom (m)", 0, 3));
}

}  // namespace swarmsim::robots
