// The hand-bot's rope launcher, winch and fans: the actuators hand the
// controller's rope and fan settings to the world, which shoots the rope,
// winds it and turns the hanging body; the rope sensor reads the launcher.
// Their parameters are the body's ClimbingSpec (the model loader reads them
// through climbingSpec() and climbingFans()).
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

ParamSchema<world::ClimbingSpec> launcherSchema() {
  using P = world::ClimbingSpec;
  return ParamSchema<P>()
      .number("rope_length", &P::rope_length, "all the rope there is (m)", 0.01, 100)
      .number("max_tension", &P::max_tension, "the winch slips and pays out above this pull (N)",
              0.01, 1e4)
      .number("winch_speed", &P::winch_speed, "the winch's speed, winding in or paying out (m/s)",
              0.001, 10)
      .number("rope_stiffness", &P::rope_stiffness, "the rope's stiffness against stretching (N/m)",
              1, 1e7)
      .number("rope_damping", &P::rope_damping, "the rope's damping (N per m/s of stretching)", 0,
              1e5);
}

ParamSchema<world::ClimbingSpec> fansSchema() {
  using P = world::ClimbingSpec;
  return ParamSchema<P>().number("fan_torque", &P::fan_torque,
                                 "about the rope, both fans at full speed (N m)", 0.0001, 100);
}

// The world takes the fans' setting with the rope's; a body without fans
// has no fan torque, so the setting turns nothing.
class RopeLauncher : public Actuator {
 public:
  explicit RopeLauncher(const world::ClimbingSpec&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    if (auto* rope = context.world.part<world::RopeControl>(context.body))
      rope->command({commands.rope_launched, commands.rope_length, commands.fans});
  }
};

// Gives the body its fans (ClimbingSpec::fan_torque); their setting
// reaches the world through the rope launcher.
class Fans : public Actuator {
 public:
  explicit Fans(const world::ClimbingSpec&) {}
  void apply(const Commands&, ActuationContext&) const override {}
};

struct RopeSensorParams {};

class RopeSensor : public Sensor {
 public:
  explicit RopeSensor(const RopeSensorParams&) {}
  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto* control = context.world.part<world::RopeControl>(context.body);
    const world::RopeState rope = control ? control->state() : world::RopeState{};
    out.rope = RopeReading{rope.attached, rope.missed, withNoise(rope.length, context),
                           withNoise(rope.tension, context)};
  }
  double bodyReach() const override { return 0; }
};

}  // namespace

world::ClimbingSpec climbingSpec(const std::vector<ParamEntry>& params) {
  world::ClimbingSpec spec;
  launcherSchema().apply(params, spec);
  spec.present = true;
  return spec;
}

void climbingFans(const std::vector<ParamEntry>& params, world::ClimbingSpec& climbing) {
  fansSchema().apply(params, climbing);
}

void registerRopeLauncher(SensorRegistry& sensors, ActuatorRegistry& actuators) {
  actuators.add<RopeLauncher, world::ClimbingSpec>(
      std::string(device_types::kRopeLauncher),
      "rope launcher and winch: Commands::rope_launched shoots the rope straight up to a "
      "ferromagnetic ceiling, Commands::rope_length is the winch's target",
      launcherSchema());
  actuators.add<Fans, world::ClimbingSpec>(
      std::string(device_types::kFans),
      "fans that turn the robot about its rope: Commands::fans, -1 to 1 (CCW from above)",
      fansSchema());
  sensors.add<RopeSensor, RopeSensorParams>(
      std::string(device_types::kRope),
      "the rope: attached to the ceiling, the last launch missed, length paid out, tension",
      ParamSchema<RopeSensorParams>());
}

}  // namespace swarmsim::robots
