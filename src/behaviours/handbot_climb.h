#pragma once
// The hand-bot's climb (scenarios/robots/handbot_climb.yaml): it launches
// its rope to the ceiling above the foot of a shelf and winds itself up
// until its nose camera sees the object on a board level with its hands
// (or to `lift`); it reaches with its left hand until it
// touches the object and grips it, pushes off the post so that the object
// clears the board, and keeps that contact while it pays the rope out down
// to the floor, where it puts the object down (or keeps it).
#include <array>
#include <string_view>

#include "control/controller.h"
#include "control/device_types.h"
#include "control/params.h"
#include "control/surroundings.h"

namespace swarmsim::behaviours {

struct HandbotClimbParams {
  double lift = 0.76;      // m: the highest it winds itself, its bottom above the floor
  // The object's image height (ViewBlob::y) in the nose camera at which it
  // stops: a little below the axis, its hands level with it.
  double sight_level = -0.05;
  double settle = 3;       // s hanging still before it reaches
  double raise = 0.03;     // m it winds up with the object, off the board
  double push_reach = 0.35;  // m, the right hand against the post
  bool keep = false;       // keep holding the object on the floor

  static ParamSchema<HandbotClimbParams> schema();
};

class HandbotClimb final : public Controller {
 public:
  static constexpr std::array<std::string_view, 4> kDevices{
      device_types::kRopeLauncher, device_types::kRope, device_types::kArms,
      device_types::kArmEncoders};
  enum class Phase { launch, climb, settle, reach, raise, push_off, descend, put_down, done, failed };
  // Its phases, in Phase's order: the subtask it reports.
  static constexpr std::array<std::string_view, 10> kSubtasks{
      "launch", "climb", "settle", "reach", "raise", "push_off", "descend", "put_down", "done", "failed"};
  HandbotClimb(const HandbotClimbParams& params, const ControllerContext& context);
  // Its climb needs a ceiling high enough for the rope to lift it that far.
  static std::vector<MisfitParam> misfits(const HandbotClimbParams& params,
                                          const Surroundings& around);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  void enter(Phase phase);
  double seconds() const { return static_cast<double>(steps_in_phase_) * control_step_; }

  HandbotClimbParams params_;
  double control_step_;
  Phase phase_ = Phase::launch;
  long steps_in_phase_ = 0;
  double launch_length_ = 0;  // m of rope from the floor to the ceiling, averaged
  long length_readings_ = 0;
  double length_ = 0;         // m, the winch's target
  double hanging_tension_ = 0;  // N: its weight, as the rope felt it
  double reach_ = 0;  // m, the left hand's target while it reaches
  bool holding_ = false;
};

}  // namespace swarmsim::behaviours
