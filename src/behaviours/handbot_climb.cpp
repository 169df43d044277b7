#include "behaviours/handbot_climb.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace swarmsim::behaviours {

namespace {

using Phase = HandbotClimb::Phase;

constexpr int kLeft = 0, kRight = 1;
// Steps of rope length read after the launch, averaged against the sensor's noise.
constexpr long kLengthReadings = 10;
// The winch has reached its target within this (m).
constexpr double kWound = 0.002;
// A hand moving at its 0.1 m/s covers 2 cm a step; under this (m per
// step) it has met something.
constexpr double kStalled = 0.003;
// Paid out beyond the launch length (m), the rope goes slack on the floor.
constexpr double kSlackLength = 0.02;
// On the floor the rope carries less than this share of the weight.
constexpr double kSlack = 0.2;
// The winch cannot wind its rope shorter than this (m; the world's winch,
// src/world/climbing_robot.cpp).
constexpr double kShortestRope = 0.02;
// How far a reaching hand goes each step (m).
constexpr double kReachStep = 0.005;
constexpr double kShortestReach = 0.2;  // m, the hand-bot's arms drawn in
constexpr double kLongestReach = 0.35;

// The nose camera shows an object at or below `level` in its image.
bool objectAtOrBelow(std::span<const ViewBlob> seen, double level) {
  return std::any_of(seen.begin(), seen.end(), [&](const ViewBlob& blob) {
    return blob.kind == SeenKind::object && blob.y <= level;
  });
}

}  // namespace

ParamSchema<HandbotClimbParams> HandbotClimbParams::schema() {
  using P = HandbotClimbParams;
  ParamSchema<P> schema;
  schema.number("lift", &P::lift, "the highest it winds itself, its bottom above the floor (m)",
                0.05, 50)
      .number("sight_level", &P::sight_level,
              "where the object shows in the nose camera's image when it stops climbing ([-1, 1], "
              "+ up)",
              -1, 1)
      .number("settle", &P::settle, "hanging still before it reaches (s)", 0, 60)
      .number("raise", &P::raise, "wound up with the object, off the board (m)", 0, 0.5)
      .number("push_reach", &P::push_reach, "the right hand's reach against the post (m)", 0.2, 1)
      .boolean("keep", &P::keep, "keep holding the object on the floor");
  return schema;
}

std::vector<MisfitParam> HandbotClimb::misfits(const HandbotClimbParams& p,
                                               const Surroundings& around) {
  if (!std::isfinite(around.ceiling))
    return {{"lift", "the rope needs a ceiling to climb to: the scenario has none"}};
  const double top = p.lift + p.raise + around.robot_height + kShortestRope;
  if (top <= around.ceiling) return {};
  return {{"lift", "lifted " + formatNumber(p.lift + p.raise) + " m with its " +
                       formatNumber(around.robot_height) + " m and the winch's shortest rope (" +
                       formatNumber(kShortestRope) + " m) it needs " + formatNumber(top) +
                       " m under the ceiling, which is at " + formatNumber(around.ceiling) + " m"}};
}

HandbotClimb::HandbotClimb(const HandbotClimbParams& params, const ControllerContext& context)
    : params_(params), control_step_(context.control_step) {}

void HandbotClimb::enter(Phase phase) {
  phase_ = phase;
  steps_in_phase_ = 0;
}

void HandbotClimb::step(const Readings& in, Commands& out) {
  ++steps_in_phase_;
  if (!in.rope || !in.arms) return;
  const RopeReading& rope = *in.rope;
  const HandReading& left = in.arms->hands[kLeft];
  const HandReading& right = in.arms->hands[kRight];
  out.rope_launched = phase_ != Phase::done && phase_ != Phase::failed;
  switch (phase_) {
    case Phase::launch:
      if (!rope.attached) {
        out.rope_length = INFINITY;  // pays out only while taut: it stays on the floor
        if (rope.missed) enter(Phase::failed);
        return;
      }
      launch_length_ += rope.length / kLengthReadings;
      if (++length_readings_ < kLengthReadings) return;
      length_ = launch_length_ - params_.lift;
      out.rope_length = length_;
      return enter(Phase::climb);
    case Phase::climb:
      if (objectAtOrBelow(in.nose_camera, params_.sight_level)) {
        length_ = rope.length;
        out.rope_length = NAN;
        return enter(Phase::settle);
      }
      if (std::abs(rope.length - length_) > kWound * launch_length_) return;
      return enter(Phase::settle);
    case Phase::settle:
      hanging_tension_ = std::max(hanging_tension_, rope.tension);
      if (seconds() < params_.settle) return;
      reach_ = kShortestReach;
      return enter(Phase::reach);
    case Phase::reach: {
      // Slowly, claw closed: it shuts on what the hand meets, before the
      // robot, hanging, swings away from what it pushes.
      out.arms.hands[kLeft].claw_closed = true;
      if (!left.gripping && reach_ < kLongestReach) {
        reach_ = std::min(kLongestReach, reach_ + kReachStep);
        out.arms.hands[kLeft].reach = reach_;
        return;
      }
      if (!left.gripping) {
        // Nothing there within reach.
        out.arms.hands[kLeft] = {kShortestReach, 0, false};
        out.rope_length = launch_length_ + kSlackLength;
        return enter(Phase::descend);
      }
      holding_ = true;
      length_ -= params_.raise;
      out.rope_length = length_;
      return enter(Phase::raise);
    }
    case Phase::raise:
      if (std::abs(rope.length - length_) > kWound * launch_length_) return;
      out.arms.hands[kRight].reach = params_.push_reach;
      return enter(Phase::push_off);
    case Phase::push_off:
      if (right.reach < params_.push_reach - kStalled && seconds() < 5) return;
      out.rope_length = launch_length_ + kSlackLength;
      return enter(Phase::descend);
    case Phase::descend:
      // On the floor: the rope paid out to where it was launched, and slack.
      if (rope.length < launch_length_ - kWound * launch_length_) return;
      if (rope.tension > kSlack * hanging_tension_) return;
      return enter(holding_ ? Phase::put_down : Phase::failed);
    case Phase::put_down:
      out.arms.hands[kLeft].claw_closed = params_.keep;
      out.arms.hands[kRight].reach = kShortestReach;
      if (seconds() < 1) return;
      return enter(Phase::done);
    case Phase::done:
    case Phase::failed:
      return;
  }
}

ControllerStatus HandbotClimb::status() const {
  return {kSubtasks[static_cast<std::size_t>(phase_)]};
}

}  // namespace swarmsim::behaviours
