// The eye-bot's flight: the actuator hands the controller's set-points, in
// the robot's odometry frame, to the world's on-board flight controller, in
// the world frame. Its parameters are the body's FlightSpec (the model
// loader reads them through flightSpec()).
#include <cmath>

#include "robots/device.h"
#include "robots/odometry.h"

namespace swarmsim::robots {

namespace {

ParamSchema<world::FlightSpec> flightSchema() {
  using P = world::FlightSpec;
  return ParamSchema<P>()
      .number("max_thrust", &P::max_thrust, "the main rotor's full thrust (N)", 0.01, 1e4)
      .number("fan_force", &P::fan_force, "each steering fan's full thrust, either way (N)", 0.001,
              1e3)
      .number("fan_radius", &P::fan_radius, "from the body's axis to the fans (m)", 0.001, 5)
      .number("tilt_torque", &P::tilt_torque, "the rotor's roll and pitch control, each axis (N m)",
              0.001, 1e3)
      .number("time_constant", &P::time_constant, "the rotors' and fans' first-order lag (s)",
              0.001, 10)
      .number("drag", &P::drag, "air drag (N per m/s of air speed)", 0, 1e3)
      .number("angular_drag", &P::angular_drag, "drag against turning (N m per rad/s)", 0, 1e3)
      .number("max_speed", &P::max_speed, "the flight controller's horizontal speed limit (m/s)",
              0.001, 50)
      .number("max_climb", &P::max_climb, "the flight controller's vertical speed limit (m/s)",
              0.001, 50)
      .number("battery", &P::battery, "the energy of a full battery (J)", 1, 1e9)
      .number("idle_power", &P::idle_power, "the electronics' draw, flying or not (W)", 0, 1e4)
      .number("hover_power", &P::hover_power, "the rotors' draw at hover thrust (W)", 0, 1e5);
}

class Flight : public Actuator {
 public:
  explicit Flight(const world::FlightSpec&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    if (auto* flight = context.world.part<world::FlightControl>(context.body))
      flight->setTarget(flightTarget(commands.flight, context.world.startPose(context.body)));
  }
};

}  // namespace

world::FlightSpec flightSpec(const std::vector<ParamEntry>& params) {
  world::FlightSpec spec;
  flightSchema().apply(params, spec);
  spec.present = true;
  return spec;
}

world::FlightTarget flightTarget(const FlightCommand& command, const world::Pose2& start) {
  const OdometryFrame odometry(start);
  world::FlightTarget target;
  switch (command.mode) {
    case FlightMode::off:
      return target;
    case FlightMode::position:
      target.mode = world::FlightTarget::Mode::position;
      target.position = odometry.pointToWorld({command.x, command.y, command.z});
      break;
    case FlightMode::velocity:
      target.mode = world::FlightTarget::Mode::velocity;
      target.velocity = odometry.vectorToWorld({command.vx, command.vy, command.vz});
      break;
  }
  target.yaw = odometry.yawToWorld(command.yaw);
  // A controller's NaN or infinity must steer the robot nowhere; the rotors
  // stop instead, and the fall shows the fault.
  if (!target.position.allFinite() || !target.velocity.allFinite() || !std::isfinite(target.yaw))
    return {};
  return target;
}

void registerFlight(ActuatorRegistry& registry) {
  registry.add<Flight, world::FlightSpec>(
      std::string(device_types::kFlight),
      "main rotor and four steering fans under an on-board flight controller: "
      "Commands::flight (odometry frame), capped at max_speed and max_climb",
      flightSchema());
}

}  // namespace swarmsim::robots
