// The hand-bot's arms: the actuator hands the controller's joint targets
// and claw commands to the world, the arm_encoders sensor reads the joints'
// encoders, force and torque sensors and the claws. The URDF joints the
// declaration names give the arms' geometry and motors (the model loader
// reads them), its claw_force the claws' hold.
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct ArmsParams {
  std::string nose_joint, left_arm_joint, right_arm_joint, left_hand_joint, right_hand_joint;
  double claw_force = world::ArmsSpec{}.claw_force;
};

ParamSchema<ArmsParams> armsSchema() {
  using P = ArmsParams;
  return ParamSchema<P>()
      .text("nose_joint", &P::nose_joint, "URDF joint of the nose (revolute about x)")
      .text("left_arm_joint", &P::left_arm_joint, "URDF joint of the left arm (prismatic along x)")
      .text("right_arm_joint", &P::right_arm_joint,
            "URDF joint of the right arm (prismatic along x)")
      .text("left_hand_joint", &P::left_hand_joint,
            "URDF joint of the left hand (revolute or continuous about x)")
      .text("right_hand_joint", &P::right_hand_joint,
            "URDF joint of the right hand (revolute or continuous about x)")
      .number("claw_force", &P::claw_force, "a claw's hold breaks above this pull (N)", 0.01, 1e4);
}

class Arms : public Actuator {
 public:
  explicit Arms(const ArmsParams&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    if (auto* arms = context.world.part<world::ArmsControl>(context.body)) arms->command(armsCommand(commands.arms));
  }
};

struct ArmEncodersParams {};

class ArmEncoders : public Sensor {
 public:
  explicit ArmEncoders(const ArmEncodersParams&) {}
  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto* control = context.world.part<world::ArmsControl>(context.body);
    const world::ArmsState arms = control ? control->state() : world::ArmsState{};
    ArmsReading& reading = out.arms.emplace();
    reading.nose = withNoise(arms.nose, context);
    reading.nose_torque = withNoise(arms.nose_torque, context);
    for (std::size_t k = 0; k < arms.arms.size(); ++k) {
      const world::ArmState& arm = arms.arms[k];
      reading.hands[k] = {withNoise(arm.reach, context),       withNoise(arm.hand, context),
                          withNoise(arm.force, context),       withNoise(arm.hand_torque, context),
                          arm.claw_closed, arm.gripping, arm.claw_broke, arm.touching};
    }
  }
  double bodyReach() const override { return 0; }
};

}  // namespace

world::ArmsSpec armsSpec(const std::vector<ParamEntry>& params) {
  ArmsParams p;
  armsSchema().apply(params, p);
  world::ArmsSpec spec;
  spec.present = true;
  spec.claw_force = p.claw_force;
  return spec;
}

world::ArmsCommand armsCommand(const ArmsCommand& command) {
  world::ArmsCommand out{.nose = command.nose, .arms = {}};
  for (std::size_t k = 0; k < out.arms.size(); ++k) {
    const HandCommand& hand = command.hands[k];
    out.arms[k] = {.reach = hand.reach, .hand = hand.angle, .claw_closed = hand.claw_closed};
  }
  return out;
}

void registerArms(SensorRegistry& sensors, ActuatorRegistry& actuators) {
  actuators.add<Arms, ArmsParams>(
      std::string(device_types::kArms),
      "nose, two arms, hands and claws: Commands::arms, joint targets reached at the joints' "
      "speed and force limits; a closing claw grips what its hand touches",
      armsSchema());
  sensors.add<ArmEncoders, ArmEncodersParams>(
      std::string(device_types::kArmEncoders),
      "the arms' joints (nose angle, reach and angle of each hand), their force and torque "
      "sensors, and the claws: closed, gripping, a hold broke",
      ParamSchema<ArmEncodersParams>());
}

}  // namespace swarmsim::robots
