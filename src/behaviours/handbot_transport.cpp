#include "behaviours/handbot_transport.h"

#include <algorithm>
#include <cmath>

#include "behaviours/steering.h"

namespace swarmsim::behaviours {

namespace {
// Turning on the spot under the ring, at this share of its speed.
constexpr double kTurnShare = 0.5;
// N of sideways pull that weighs as much as the light's direction.
constexpr double kYield = 40;
}  // namespace

void turnToLightUnderRing(const Readings& in, double speed, Commands& out) {
  out.turret = TurretDrive::free;
  const double light = lightBearing(in.light).value_or(0);
  const double turn = std::clamp(light, -1.0, 1.0) * kTurnShare * speed;
  out.left_wheel_speed = -turn;
  out.right_wheel_speed = turn;
}

void carryTowardLight(const Readings& in, double speed, Commands& out) {
  out.turret = TurretDrive::free;
  const double light = towardLight(lightBearing(in.light));
  double x = std::cos(light), y = std::sin(light);
  if (in.forces) {
    x += in.forces->traction_x / kYield;
    y += in.forces->traction_y / kYield;
  }
  const WheelSpeeds wheels = wheelsToward(std::atan2(y, x), speed);
  out.left_wheel_speed = wheels.left;
  out.right_wheel_speed = wheels.right;
}

ParamSchema<HandbotCarrierParams> HandbotCarrierParams::schema() {
  using P = HandbotCarrierParams;
  ParamSchema<P> schema;
  schema.number("grip_time", &P::grip_time, "for every carrier to close its gripper (s)", 0, 600)
      .number("align_time", &P::align_time, "to turn towards the light under the ring (s)", 0, 600)
      .number("carry_time", &P::carry_time, "of driving towards the light (s)", 0, 1e5)
      .number("speed", &P::speed, "carrying speed (m/s)", 0.001, 1);
  return schema;
}

HandbotCarrier::HandbotCarrier(const HandbotCarrierParams& params, const ControllerContext& context)
    : params_(params), control_step_(context.control_step) {}

HandbotCarrier::Phase HandbotCarrier::phase(double t, bool gripping) const {
  if (t < params_.grip_time) return Phase::grip;
  // Alone it would only tip the hand-bot: a carrier that holds nothing stays out.
  if (!gripping) return Phase::done;
  if (t < params_.grip_time + params_.align_time) return Phase::align;
  if (t < params_.grip_time + params_.align_time + params_.carry_time) return Phase::carry;
  return Phase::done;
}

void HandbotCarrier::step(const Readings& in, Commands& out) {
  const double t = static_cast<double>(steps_++) * control_step_;
  phase_ = phase(t, in.gripper && in.gripper->gripping);
  out.left_wheel_speed = out.right_wheel_speed = 0;
  switch (phase_) {
    case Phase::grip:
      out.gripper_closed = true;
      return;
    case Phase::align:
      return turnToLightUnderRing(in, params_.speed, out);
    case Phase::carry:
      return carryTowardLight(in, params_.speed, out);
    case Phase::done:
      out.gripper_closed = false;  // there, or holding nothing: it lets go
      return;
  }
}

ControllerStatus HandbotCarrier::status() const {
  return {kSubtasks[static_cast<std::size_t>(phase_)]};
}

}  // namespace swarmsim::behaviours
