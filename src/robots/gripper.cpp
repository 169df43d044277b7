// The gripper on the rotating turret: the actuator opens and closes it and
// drives the turret, the sensor reads their state. Its parameters are the
// body's GripperSpec (the model loader reads them through gripperSpec()).
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

ParamSchema<world::GripperSpec> gripperSchema() {
  using P = world::GripperSpec;
  return ParamSchema<P>()
      .number("reach", &P::reach, "from the body's axis to the jaw (m)", 0.001, 2)
      .number("height", &P::height, "of the jaw above the floor (m)", 0, 2)
      .number("break_force", &P::break_force, "a grip pulled harder than this breaks (N)", 0.01,
              1e5)
      .number("turret_speed", &P::turret_speed, "the turret motor's top speed (rad/s)", 0.001, 100)
      .number("turret_torque", &P::turret_torque, "the turret motor's torque limit (N m)", 0.001,
              1e3);
}

class Gripper : public Actuator {
 public:
  explicit Gripper(const world::GripperSpec&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    world::GripperControl* gripper = context.world.part<world::GripperControl>(context.body);
    if (!gripper) return;  // a kinematic body's gripper does nothing
    gripper->setClosed(commands.gripper_closed);
    const auto mode = commands.turret == TurretDrive::free    ? world::TurretMode::free
                      : commands.turret == TurretDrive::speed ? world::TurretMode::speed
                                                              : world::TurretMode::locked;
    gripper->setTurret(mode, commands.turret_speed);
  }
};

struct GripperSensorParams {};

class GripperSensor : public Sensor {
 public:
  explicit GripperSensor(const GripperSensorParams&) {}
  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto* gripper = context.world.part<world::GripperControl>(context.body);
    const world::GripperState state = gripper ? gripper->state() : world::GripperState{};
    out.gripper = GripperReading{state.turret_angle, state.closed, state.gripping, state.broke};
  }
  double bodyReach() const override { return 0; }
};

}  // namespace

world::GripperSpec gripperSpec(const std::vector<ParamEntry>& params) {
  world::GripperSpec spec;
  gripperSchema().apply(params, spec);
  spec.present = true;
  return spec;
}

void registerGripper(SensorRegistry& sensors, ActuatorRegistry& actuators) {
  actuators.add<Gripper, world::GripperSpec>(
      std::string(device_types::kGripper),
      "gripper on a rotating turret: Commands::gripper_closed grips a touching ring; "
      "Commands::turret locks, frees or turns the turret (dynamic level of detail)",
      gripperSchema());
  sensors.add<GripperSensor, GripperSensorParams>(
      std::string(device_types::kGripper),
      "the gripper's state: turret angle, closed, gripping, a grip broke",
      ParamSchema<GripperSensorParams>());
}

}  // namespace swarmsim::robots
