// Differential drive: two wheel rim speeds; the world caps and applies them.
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct DifferentialDriveParams {
  std::string left_joint;
  std::string right_joint;
  double max_speed = 0.1;  // m/s at the rim
  std::string body = "links";
};

class DifferentialDrive : public Actuator {
 public:
  explicit DifferentialDrive(const DifferentialDriveParams&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    context.world.setWheelSpeeds(context.body, commands.left_wheel_speed,
                                 commands.right_wheel_speed);
  }
};

}  // namespace

void registerDifferentialDrive(ActuatorRegistry& registry) {
  using P = DifferentialDriveParams;
  registry.add<DifferentialDrive, P>(
      std::string(device_types::kDifferentialDrive),
      "two driven wheels: Commands left/right rim speeds, capped at max_speed",
      ParamSchema<P>()
          .text("left_joint", &P::left_joint,
                "URDF joints of the left wheels, space-separated (several: skid steering)")
          .text("right_joint", &P::right_joint, "URDF joints of the right wheels, space-separated")
          .number("max_speed", &P::max_speed, "maximum rim speed (m/s)", 0.001, 10)
          .text("body", &P::body,
                "links: the URDF's links and joints, these wheels driven; treels: the foot-bot's tuned "
                "body (the root link's cylinder over one treel a side)"));
}

}  // namespace swarmsim::robots
