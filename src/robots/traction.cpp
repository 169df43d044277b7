// Torque and traction sensors in the wheels, gripper and turret: the external
// forces on the robot, e.g. the pull of a partner in an assembly.
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct TractionParams {};

class Traction : public Sensor {
 public:
  explicit Traction(const TractionParams&) {}
  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto* drive = context.world.part<world::DriveSensors>(context.body);
    const world::DriveForces f = drive ? drive->forces() : world::DriveForces{};
    out.forces = ForceReading{withNoise(f.left_torque, context), withNoise(f.right_torque, context),
                              withNoise(f.traction.x(), context), withNoise(f.traction.y(), context),
                              withNoise(f.turret_torque, context)};
  }
  double bodyReach() const override { return 0; }
};

}  // namespace

void registerTraction(SensorRegistry& registry) {
  registry.add<Traction, TractionParams>(
      std::string(device_types::kTraction),
      "torque and traction sensors: wheel motor torques, the grips' pull on the body, turret "
      "torque (dynamic level of detail; zero otherwise)",
      ParamSchema<TractionParams>());
}

}  // namespace swarmsim::robots
