#include "behaviours/ratio_forager.h"

#include <algorithm>
#include <cmath>

#include "behaviours/steering.h"

namespace swarmsim::behaviours {

namespace {

// What the LEDs show: the type of prey carried; empty-handed, neither.
constexpr Colour kCarryingBlue = colours::blue, kCarryingRed = colours::red;
constexpr Colour kEmpty = colours::green;
// Range-and-bearing: [0] kEstimateTag, [1] the blue share estimate x 255.
constexpr std::uint8_t kEstimateTag = 0xE5;

bool onSide(RatioZone zone, bool blue) {
  return blue ? zone == RatioZone::blue_side || zone == RatioZone::blue_source
              : zone == RatioZone::red_side || zone == RatioZone::red_source;
}

}  // namespace

ParamSchema<RatioForagerParams> RatioForagerParams::schema() {
  using P = RatioForagerParams;
  ParamSchema<P> schema;
  schema.number("blue_share", &P::blue_share, "the target share of blue in what is delivered", 0, 1)
      .choice("start", &P::start, {"blue", "red", "random"}, "the type it fetches first")
      .number("threshold", &P::threshold, "theta: the deficit at which it switches with probability 1/2", 1e-6, 1)
      .number("steepness", &P::steepness, "n: the threshold rule's steepness", 0.1, 20)
      .number("learning_rate", &P::learning_rate, "how far each load seen moves its estimate", 0, 1)
      .number("consensus_rate", &P::consensus_rate,
              "how far its estimate moves each step towards its neighbours' (0: no messages)", 0, 1)
      .number("speed", &P::speed, "driving speed (m/s)", 0.001, 1)
      .number("avoidance_threshold", &P::avoidance_threshold, "proximity reading that is an obstacle", 0, 1)
      .number("blue_source_level", &P::blue_source_level, "grey level of the blue source", 0, 1)
      .number("red_source_level", &P::red_source_level, "grey level of the red source", 0, 1)
      .number("nest_level", &P::nest_level, "grey level of the nest", 0, 1)
      .number("blue_side_level", &P::blue_side_level, "grey level of the floor on the blue side", 0, 1)
      .number("red_side_level", &P::red_side_level, "grey level of the floor on the red side", 0, 1);
  return schema;
}

std::vector<MisfitParam> RatioForager::misfits(const RatioForagerParams& params,
                                               const Surroundings& around) {
  if (params.consensus_rate <= 0 ||
      std::count(around.devices.begin(), around.devices.end(), device_types::kRangeAndBearing) == 2)
    return {};
  return {{"consensus_rate", "messages need the model to declare a range_and_bearing sensor and "
                             "actuator; this one does not"}};
}

RatioForager::RatioForager(const RatioForagerParams& params, const ControllerContext& context)
    : params_(params),
      random_(context.random),
      avoidance_(params.avoidance_threshold, *context.random),
      zones_({params.blue_source_level, params.red_source_level, params.nest_level,
              params.blue_side_level, params.red_side_level},
             RatioZone::nest) {
  const bool blue = params.start == "blue" || (params.start == "random" && random_->uniform() < 0.5);
  type_ = blue ? kBlue : kRed;
}

// Every load another robot is seen carrying in the nest, where both types
// meet (on its own side a robot would see mostly its own), and what
// neighbours estimate.
void RatioForager::observe(const Readings& in, RatioZone zone) {
  if (zone == RatioZone::nest)
    for (const CameraBlob& blob : in.camera) {
      if (blob.colour == kCarryingBlue) blue_estimate_ += params_.learning_rate * (1 - blue_estimate_);
      if (blob.colour == kCarryingRed) blue_estimate_ -= params_.learning_rate * blue_estimate_;
    }
  if (params_.consensus_rate <= 0) return;
  double sum = 0;
  int heard = 0;
  for (const RangeAndBearingPacket& packet : in.range_and_bearing)
    if (packet.data[0] == kEstimateTag) {
      sum += packet.data[1] / 255.0;
      ++heard;
    }
  if (heard > 0) blue_estimate_ += params_.consensus_rate * (sum / heard - blue_estimate_);
}

// Its own delivery counts as a load seen; then the threshold rule.
void RatioForager::delivered() {
  finished_ = carried_;
  blue_estimate_ += params_.learning_rate * ((carried_ == kBlue ? 1.0 : 0.0) - blue_estimate_);
  const double deficit = blue() ? (1 - params_.blue_share) - (1 - blue_estimate_)
                                : params_.blue_share - blue_estimate_;
  if (deficit <= 0) return;
  const double s = std::pow(deficit, params_.steepness);
  if (random_->uniform() < s / (s + std::pow(params_.threshold, params_.steepness)))
    type_ = blue() ? kRed : kBlue;
}

// Out to its source, away from the light, on its own side of the nest; a
// robot on the other side goes back to the light and on through the nest.
double RatioForager::bearing(const Readings& in, RatioZone zone) {
  const auto light = lightBearing(in.light);
  switch (state_) {
    case State::inbound:
      return towardLight(light);
    case State::outbound:
      if (zone != RatioZone::nest && !onSide(zone, blue())) state_ = State::crossing;
      return state_ == State::outbound ? awayFromLight(light) : towardLight(light);
    case State::crossing:
      if (zone == RatioZone::nest) state_ = State::passing;
      return towardLight(light);
    case State::passing:
      if (onSide(zone, blue())) state_ = State::outbound;
      else if (zone != RatioZone::nest) state_ = State::crossing;  // it turned back
      return 0;  // straight on, under the light and out the other side
  }
  return 0;
}

void RatioForager::step(const Readings& in, Commands& out) {
  finished_ = {};
  const RatioZone zone = zones_.update(in.ground);
  observe(in, zone);
  if (carrying_ && !in.carrying_prey) {
    delivered();
    state_ = State::outbound;
  }
  if (!carrying_ && in.carrying_prey) {
    state_ = State::inbound;
    carried_ = in.prey_type == kBlue ? kBlue : kRed;
  }
  carrying_ = in.carrying_prey;
  const RatioZone own_source = blue() ? RatioZone::blue_source : RatioZone::red_source;
  out.prey = carrying_ ? (zone == RatioZone::nest ? PreyIntent::release : PreyIntent::hold)
                       : (zone == own_source ? PreyIntent::grab : PreyIntent::hold);
  out.leds = !carrying_ ? kEmpty : carried_ == kBlue ? kCarryingBlue : kCarryingRed;
  if (params_.consensus_rate > 0) {
    out.send_message = true;
    out.message = {};
    out.message[0] = kEstimateTag;
    out.message[1] = static_cast<std::uint8_t>(std::lround(std::clamp(blue_estimate_, 0.0, 1.0) * 255));
  }
  const double goal = bearing(in, zone);
  perceives_obstacle_ = perceivesObstacle(in.proximity, params_.avoidance_threshold);
  const WheelSpeeds wheels = wheelsToward(avoidance_.bearing(goal, in.proximity, std::nullopt), params_.speed);
  out.left_wheel_speed = wheels.left;
  out.right_wheel_speed = wheels.right;
}

ControllerStatus RatioForager::status() const {
  return {type_, perceives_obstacle_, false, false, finished_};
}

}  // namespace swarmsim::behaviours
