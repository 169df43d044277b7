#pragma once
// Foot-bots that carry a hand-bot (scenarios/robots/handbot_transport.yaml):
// each, placed with its jaw on the hand-bot's ring, grips it, frees its
// turret, turns on the spot under the ring to face the light and carries it
// there with the others; gripped together they hold the hand-bot off its
// base. Local sensing only: its gripper, its light and traction sensors,
// its clock.
// `idle` is the hand-bot's part: it rides and commands nothing.
#include <array>
#include <string_view>

#include "control/controller.h"
#include "control/device_types.h"
#include "control/params.h"

namespace swarmsim::behaviours {

// A carrier holding a hand-bot's ring: turret free, it turns on the spot
// under the ring to face the light.
void turnToLightUnderRing(const Readings& in, double speed, Commands& out);
// A carrier in a team whose headings may differ: turret free, it heads for
// the light and gives way to the pull its grip feels (the traction sensor),
// so the team moves as one instead of wrenching itself to a stop.
void carryTowardLight(const Readings& in, double speed, Commands& out);

struct HandbotCarrierParams {
  double grip_time = 2;    // s for every carrier to close its gripper
  double align_time = 12;  // s to turn towards the light under the ring
  double carry_time = 25;  // s of driving, then it stops and lets go
  double speed = 0.1;      // m/s

  static ParamSchema<HandbotCarrierParams> schema();
};

class HandbotCarrier final : public Controller {
 public:
  static constexpr std::array<std::string_view, 4> kDevices{
      device_types::kGripper, device_types::kDifferentialDrive, device_types::kLightRing,
      device_types::kTraction};
  // Its phases, in order.
  static constexpr std::array<std::string_view, 4> kSubtasks{"grip", "align", "carry", "done"};
  HandbotCarrier(const HandbotCarrierParams& params, const ControllerContext& context);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  enum class Phase { grip, align, carry, done };
  // What it does at `t` s into the run, holding the ring or not.
  Phase phase(double t, bool gripping) const;

  HandbotCarrierParams params_;
  double control_step_;
  long steps_ = 0;
  Phase phase_ = Phase::grip;
};

// A robot that commands nothing: a passenger, or an obstacle that stands.
class Idle final : public Controller {
 public:
  struct Params {};
  static constexpr std::array<std::string_view, 1> kSubtasks{"idle"};
  Idle(const Params&, const ControllerContext&) {}
  void step(const Readings&, Commands&) override {}
  ControllerStatus status() const override { return {kSubtasks[0]}; }
};

}  // namespace swarmsim::behaviours
