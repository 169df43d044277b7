#include "behaviours/shelf_marker.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "behaviours/steering.h"

namespace swarmsim::behaviours {

namespace shelf_beacon {

Type typeOf(Colour paint) {
  if (paint.b > paint.r && paint.b > paint.g) return Type::blue;
  if (paint.r > paint.b && paint.r > paint.g) return Type::red;
  return Type::none;
}

Colour colourOf(Type type) {
  return type == Type::blue ? colours::blue : type == Type::red ? colours::red : colours::off;
}

std::optional<Heard> decode(const RangeAndBearingPacket& packet) {
  const auto type = static_cast<Type>(packet.data[1]);
  if (packet.data[0] != kTag || (type != Type::none && type != Type::blue && type != Type::red))
    return std::nullopt;
  return Heard{type, type != Type::none && packet.data[2] == 1, packet.data[3], packet.bearing,
               packet.range * std::cos(packet.elevation)};
}

Message encode(Type type, bool marking, std::uint8_t rank) {
  Message m{};
  m[0] = kTag;
  m[1] = static_cast<std::uint8_t>(type);
  m[2] = marking ? 1 : 0;
  m[3] = rank;
  return m;
}

std::optional<Heard> nearestMarking(std::span<const RangeAndBearingPacket> packets, Type type) {
  std::optional<Heard> nearest;
  for (const auto& packet : packets)
    if (const auto heard = decode(packet); heard && heard->marking &&
                                           (type == Type::none || heard->type == type) &&
                                           (!nearest || heard->horizontal_distance < nearest->horizontal_distance))
      nearest = heard;
  return nearest;
}

}  // namespace shelf_beacon

namespace {

using shelf_beacon::Type;

// The scanner's readings this close to the shelf's bearing (rad) measure the
// way to it: wide enough to take the shelf's front posts, which stand either
// side of the objects.
constexpr double kAheadSector = 0.6;
// m: nearer than this is a robot beside it (eye-bots take off side by side);
// it stops for the shelf far sooner, at stand_off.
constexpr double kBeside = 0.25;
constexpr double kScanMemory = 1.2;  // s: a little over the scanner's turn
constexpr double kCarrot = 0.3;  // m ahead of itself it sets its position target
constexpr double kForever = 1e9;  // s: it marks the shelf to the run's end
constexpr double kLanding = 0.2;  // m/s, when the ceiling does not take it

// The nearest object below whose type `wanted` takes, if any.
template <class Wanted>
const ImageBlob* nearestObject(std::span<const ImageBlob> seen, Wanted wanted) {
  const ImageBlob* nearest = nullptr;
  for (const ImageBlob& blob : seen)
    if (blob.kind == SeenKind::object && std::isfinite(blob.forward) && wanted(shelf_beacon::typeOf(blob.colour)) &&
        (!nearest || std::hypot(blob.forward, blob.left) < std::hypot(nearest->forward, nearest->left)))
      nearest = &blob;
  return nearest;
}

std::vector<std::unique_ptr<Manoeuvre>> takeOffTo(double altitude) {
  std::vector<std::unique_ptr<Manoeuvre>> plan;
  plan.push_back(takeOff(altitude));
  return plan;
}

std::vector<std::unique_ptr<Manoeuvre>> hangThere(double climb_speed) {
  std::vector<std::unique_ptr<Manoeuvre>> plan;
  plan.push_back(attachToCeiling(climb_speed));
  plan.push_back(hangFromCeiling(kForever));
  return plan;
}

}  // namespace

ParamSchema<EyebotShelfMarkerParams> EyebotShelfMarkerParams::schema() {
  using P = EyebotShelfMarkerParams;
  ParamSchema<P> schema;
  schema.number("altitude", &P::altitude, "flying height, below the shelves' tops (m)", 0.1, 50)
      .number("speed", &P::speed, "towards the shelf (m/s)", 0.01, 2)
      .number("stand_off", &P::stand_off, "from the shelf, where it climbs to the ceiling (m)", 0.3, 5)
      .number("climb_speed", &P::climb_speed, "up to the ceiling (m/s)", 0.01, 1)
      .number("choose_within", &P::choose_within, "it picks a shelf at a random time within this after take-off (s)", 0, 600);
  return schema;
}

EyebotShelfMarker::EyebotShelfMarker(const EyebotShelfMarkerParams& params,
                                     const ControllerContext& context)
    : params_(params),
      control_step_(context.control_step),
      choose_at_(context.random->uniform(0, params.choose_within)),
      rank_(static_cast<std::uint8_t>(context.random->uniformInt(0, 255))),
      plan_(takeOffTo(params.altitude), land(kLanding), context.control_step) {}

std::vector<MisfitParam> EyebotShelfMarker::misfits(const EyebotShelfMarkerParams& p,
                                                    const Surroundings& around) {
  if (p.altitude + around.robot_height < around.ceiling) return {};
  return {{"altitude", "flying at " + formatNumber(p.altitude) + " m its top would be at " +
                           formatNumber(p.altitude + around.robot_height) +
                           " m, not under the ceiling at " + formatNumber(around.ceiling) + " m"}};
}

void EyebotShelfMarker::enter(Phase phase) {
  phase_ = phase;
  steps_in_phase_ = 0;
}

// The nearest object of a type no other eye-bot claims; it keeps hovering
// while there is none.
void EyebotShelfMarker::choose(const Readings& in) {
  std::array<bool, 3> claimed{};
  for (const auto& packet : in.range_and_bearing)
    if (const auto heard = shelf_beacon::decode(packet)) claimed[static_cast<int>(heard->type)] = true;
  claimed[static_cast<int>(Type::none)] = true;  // an unpainted object marks no line
  const ImageBlob* nearest =
      nearestObject(in.downward_camera, [&](Type type) { return !claimed[static_cast<int>(type)]; });
  if (!nearest) return;
  type_ = shelf_beacon::typeOf(nearest->colour);
  bearing_ = in.optical_flow->yaw + std::atan2(nearest->left, nearest->forward);
  sweep_.clear();  // readings of an earlier way are not of this one
  enter(Phase::go_to_shelf);
}

// Towards the object, facing it, until the scanner finds the shelf
// `stand_off` ahead.
void EyebotShelfMarker::goToShelf(const Readings& in, Commands& out) {
  const OpticalFlowReading& at = *in.optical_flow;
  // Another claims that type too (they chose within a step of each other):
  // the lower rank chooses again, as does one that finds the type marked.
  for (const auto& packet : in.range_and_bearing)
    if (const auto heard = shelf_beacon::decode(packet);
        heard && heard->type == type_ && (heard->marking || heard->rank > rank_)) {
      type_ = Type::none;
      hover_ = {at.x, at.y, params_.altitude};
      return enter(Phase::choose_shelf);
    }
  if (const ImageBlob* shelf = nearestObject(in.downward_camera, [&](Type type) { return type == type_; }))
    bearing_ = at.yaw + std::atan2(shelf->left, shelf->forward);
  // The scanner sweeps a few of its angles a step: it keeps the last turn's
  // readings, in its odometry frame, as it turns to face the object.
  const double now = static_cast<double>(steps_in_phase_) * control_step_;
  std::erase_if(sweep_, [&](const Sweep& s) { return s.time < now - kScanMemory; });
  for (const ScanReading& reading : in.distance_scanner)
    sweep_.push_back({at.yaw + reading.angle, reading.distance, now});
  // A reading towards an eye-bot it hears is that eye-bot, not the shelf.
  const auto towardsEyebot = [&](double angle) {
    return std::any_of(in.range_and_bearing.begin(), in.range_and_bearing.end(), [&](const auto& p) {
      const auto heard = shelf_beacon::decode(p);
      return heard && std::abs(wrapBearing(angle - at.yaw - heard->bearing)) < kAheadSector;
    });
  };
  double shelf = INFINITY;
  for (const Sweep& s : sweep_)
    if (s.distance > kBeside && std::abs(wrapBearing(s.angle - bearing_)) <= kAheadSector &&
        !towardsEyebot(s.angle))
      shelf = std::min(shelf, s.distance);
  if (shelf <= params_.stand_off) {
    plan_ = FlightPlan(hangThere(params_.climb_speed), land(kLanding), control_step_);
    return enter(Phase::attach);
  }
  const double step = std::min(kCarrot, params_.speed * control_step_ * 5);
  out.flight = {FlightMode::position, at.x + step * std::cos(bearing_), at.y + step * std::sin(bearing_),
                params_.altitude, 0, 0, 0, bearing_};
}

void EyebotShelfMarker::step(const Readings& in, Commands& out) {
  if (!in.optical_flow) return;
  const Phase before = phase_;
  switch (phase_) {
    case Phase::take_off:
      plan_.step(in, out);
      if (plan_.failed()) {
        enter(Phase::failed);
        break;
      }
      if (!plan_.finished()) break;
      hover_ = {in.optical_flow->x, in.optical_flow->y, params_.altitude};
      enter(Phase::choose_shelf);
      [[fallthrough]];
    case Phase::choose_shelf:
      out.flight = {FlightMode::position, hover_.x, hover_.y, hover_.z, 0, 0, 0, in.optical_flow->yaw};
      if (static_cast<double>(steps_in_phase_) * control_step_ >= choose_at_) choose(in);
      break;
    case Phase::go_to_shelf:
      goToShelf(in, out);
      break;
    case Phase::attach:
    case Phase::mark:
      plan_.step(in, out);
      if (plan_.failed()) enter(Phase::failed);
      else if (plan_.subtask() == "hang_from_ceiling") phase_ = Phase::mark;
      break;
    case Phase::failed:
      plan_.step(in, out);
      break;
  }
  // It broadcasts from the start, so that the others know it for an
  // eye-bot (type none until it claims one).
  out.send_message = phase_ != Phase::failed;
  out.message = shelf_beacon::encode(type_, phase_ == Phase::mark, rank_);
  out.leds = phase_ == Phase::mark ? shelf_beacon::colourOf(type_) : colours::off;
  if (phase_ == before) ++steps_in_phase_;
}

ControllerStatus EyebotShelfMarker::status() const {
  return {kSubtasks[static_cast<std::size_t>(phase_)]};
}

}  // namespace swarmsim::behaviours
