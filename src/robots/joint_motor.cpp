// Motors on any joints of an articulated body: each named joint driven to a
// position, at a velocity or with an effort (Commands::joints, in the order
// the declaration names them), within the URDF's effort and velocity limits.
#include "robots/articulated_derivation.h"
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct JointMotorParams {
  std::string joints;
};

world::JointDrive driveOf(JointMode mode) {
  switch (mode) {
    case JointMode::position: return world::JointDrive::position;
    case JointMode::velocity: return world::JointDrive::velocity;
    case JointMode::effort: return world::JointDrive::effort;
    case JointMode::off: break;
  }
  return world::JointDrive::off;  // and values a controller made up
}

class JointMotor : public Actuator {
 public:
  explicit JointMotor(const JointMotorParams& p) : joints_(jointNames(p.joints)) {}

  void apply(const Commands& commands, ActuationContext& context) const override {
    auto* control = context.world.part<world::JointControl>(context.body);
    if (!control) return;
    for (std::size_t k = 0; k < joints_.size() && k < kMaxMotorJoints; ++k) {
      const std::size_t joint = control->joint(joints_[k]);
      if (joint < control->jointCount())
        control->drive(joint, driveOf(commands.joints[k].mode), commands.joints[k].target);
    }
  }

 private:
  std::vector<std::string> joints_;
};

}  // namespace

void registerJointMotor(ActuatorRegistry& registry) {
  registry.add<JointMotor, JointMotorParams>(
      std::string(device_types::kJointMotor),
      "motors on named joints: Commands::joints[k] drives the k-th to a position, at a velocity or with "
      "an effort, within the URDF's <limit effort velocity>",
      ParamSchema<JointMotorParams>().text("joints", &JointMotorParams::joints,
                                           "the URDF joints it drives, space-separated"));
}

}  // namespace swarmsim::robots
