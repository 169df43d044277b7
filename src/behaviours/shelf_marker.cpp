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
  const bool marking = type != Type::none && packet.data[2] == static_cast<std::uint8_t>(Stage::marking);
  const bool attaching = type != Type::none && packet.data[2] == static_cast<std::uint8_t>(Stage::attaching);
  return Heard{type, marking, marking || attaching, packet.data[3], packet.bearing,
               packet.range * std::cos(packet.elevation)};
}

Message encode(Type type, Stage stage, std::uint8_t rank) {
  Message m{};
  m[0] = kTag;
  m[1] = static_cast<std::uint8_t>(type);
  m[2] = static_cast<std::uint8_t>(stage);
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
// m: an eye-bot heard this near, at a shelf, marks the shelf it came to
// (both stop `stand_off` before it; the next shelf's is farther).
constexpr double kSameShelf = 0.7;
// m: one of its own type heard this near, at a shelf, marks that shelf too
// (a neighbour of one type is at least two shelves away).
constexpr double kSameTypeShelf = 1.3;
// m: an eye-bot heard at a shelf, farther than kSameShelf, this near the
// line of sight to an object, ahead, marks that object's shelf (it hangs
// between the shelf and where it came from).
constexpr double kOnTheWay = 0.6;
// m round an object of a shelf it found marked: what it sees within is that
// shelf's.
constexpr double kMarkedRadius = 0.4;
constexpr double kObjectInside = 0.1;  // m, an object behind the shelf's front
constexpr double kEyebotRadius = 0.25;  // m, its scanner measures from its rim
constexpr double kDrop = 0.3;  // m it drops from the ceiling when it leaves a shelf
// s hovering with no shelf to choose before it looks elsewhere, and times
// it looks elsewhere before it rests.
constexpr double kLookFor = 10;
constexpr int kLooks = 3;
constexpr int kAttachTries = 3;
// It has moved less than kStuckDistance in kStuckTime: pressed against the
// shelf, its scanner passing between the posts. It backs off kBackOff and
// stops there.
constexpr double kStuckTime = 4;  // s
constexpr double kStuckDistance = 0.1;  // m
constexpr double kBackOff = 0.5;  // m
constexpr Arrival kBackedOff{0.15, 0.1};
// m between eye-bots flying at one height (their rotors span 0.5 m), and
// rad of elevation within which one is in its way (they are 0.57 m tall).
constexpr double kPersonalSpace = 0.8;
constexpr double kLevel = 0.9;
// s without its object in sight: it has passed it, or what it saw is gone.
constexpr double kLostAfter = 5;

using shelf_beacon::Type;

// An object below of a line's type, where the camera can place it.
bool lineObject(const ImageBlob& blob) {
  return blob.kind == SeenKind::object && std::isfinite(blob.forward) &&
         shelf_beacon::typeOf(blob.colour) != Type::none;
}

template <class... Manoeuvres>
std::vector<std::unique_ptr<Manoeuvre>> planOf(std::unique_ptr<Manoeuvres>... manoeuvres) {
  std::vector<std::unique_ptr<Manoeuvre>> plan;
  (plan.push_back(std::move(manoeuvres)), ...);
  return plan;
}

std::vector<std::unique_ptr<Manoeuvre>> hangThere(double climb_speed, std::optional<Point3> from = {},
                                                  double yaw = 0) {
  std::vector<std::unique_ptr<Manoeuvre>> plan;
  if (from) plan.push_back(goToPoint(*from, yaw, kBackedOff));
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
      plan_(planOf(takeOff(params.altitude)), land(kLanding), context.control_step) {}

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

std::optional<EyebotShelfMarker::Choice> EyebotShelfMarker::choice(const Readings& in) const {
  const OpticalFlowReading& at = *in.optical_flow;
  std::array<int, 3> claims{};
  std::vector<shelf_beacon::Heard> at_shelves;
  for (const auto& packet : in.range_and_bearing)
    if (const auto heard = shelf_beacon::decode(packet)) {
      ++claims[static_cast<int>(heard->type)];
      if (heard->at_shelf) at_shelves.push_back(*heard);
    }
  const auto marked = [&](double bearing) {  // body frame
    for (const auto& heard : at_shelves) {
      if (heard.horizontal_distance <= kSameShelf) continue;
      const double off = wrapBearing(heard.bearing - bearing);
      if (std::cos(off) > 0 && heard.horizontal_distance * std::abs(std::sin(off)) < kOnTheWay) return true;
    }
    for (const auto& [x, y] : marked_) {
      const double dx = x - at.x, dy = y - at.y;
      const double within = std::atan2(kMarkedRadius, std::hypot(dx, dy));
      if (std::abs(wrapBearing(bearing + at.yaw - std::atan2(dy, dx))) < within)
        return true;
    }
    return false;
  };
  std::optional<Choice> best;
  std::pair<int, double> best_key{};
  for (const ImageBlob& blob : in.downward_camera) {
    if (!lineObject(blob)) continue;
    const double bearing = std::atan2(blob.left, blob.forward);
    if (marked(bearing)) continue;
    const Type type = shelf_beacon::typeOf(blob.colour);
    const std::pair<int, double> key{claims[static_cast<int>(type)], std::hypot(blob.forward, blob.left)};
    if (!best || key < best_key) {
      best = Choice{type, at.yaw + bearing};
      best_key = key;
    }
  }
  return best;
}

void EyebotShelfMarker::goTo(const Choice& choice) {
  type_ = choice.type;
  bearing_ = choice.bearing;
  last_seen_ = 0;
  progress_ = {NAN, NAN, 0};
  yielded_ = false;
  sweep_.clear();  // readings of an earlier way are not of this one
  enter(Phase::go_to_shelf);
}

// Halfway to the farthest eye-bot it hears: shelves it cannot see from
// here lie that way, past the marked ones. It rests on the ceiling once it
// has looked `kLooks` times.
void EyebotShelfMarker::lookElsewhere(const Readings& in) {
  const OpticalFlowReading& at = *in.optical_flow;
  std::optional<shelf_beacon::Heard> farthest;
  for (const auto& packet : in.range_and_bearing)
    if (const auto heard = shelf_beacon::decode(packet);
        heard && (!farthest || heard->horizontal_distance > farthest->horizontal_distance))
      farthest = heard;
  if (!farthest || ++looks_ > kLooks) {
    plan_ = FlightPlan(hangThere(params_.climb_speed), land(kLanding), control_step_);
    return enter(Phase::rest);
  }
  const double towards = at.yaw + farthest->bearing, way = farthest->horizontal_distance / 2;
  hover_ = {at.x + way * std::cos(towards), at.y + way * std::sin(towards), params_.altitude};
  enter(Phase::choose_shelf);
}

// Two that reached one shelf together both hang there: the lower rank
// leaves it to the other.
bool EyebotShelfMarker::secondMarker(const Readings& in) const {
  return std::any_of(in.range_and_bearing.begin(), in.range_and_bearing.end(), [&](const auto& p) {
    const auto heard = shelf_beacon::decode(p);
    return heard && heard->marking && heard->type == type_ && heard->rank > rank_ &&
           heard->horizontal_distance <= kSameTypeShelf;
  });
}

void EyebotShelfMarker::leaveShelf(const OpticalFlowReading& at) {
  const double ahead = params_.stand_off + kEyebotRadius + kObjectInside;
  marked_.push_back({at.x + ahead * std::cos(bearing_), at.y + ahead * std::sin(bearing_)});
  plan_ = FlightPlan(planOf(detachFromCeiling(kDrop), takeOff(params_.altitude)), land(kLanding),
                     control_step_);
  type_ = Type::none;
  enter(Phase::take_off);
}

Point3 EyebotShelfMarker::backedOff(const OpticalFlowReading& at) const {
  return {at.x - kBackOff * std::cos(bearing_), at.y - kBackOff * std::sin(bearing_), params_.altitude};
}

void EyebotShelfMarker::chooseAgain(const Readings& in) {
  type_ = Type::none;
  hover_ = {in.optical_flow->x, in.optical_flow->y, params_.altitude};
  enter(Phase::choose_shelf);
}

// Towards the object, facing it, until the scanner finds the shelf
// `stand_off` ahead.
void EyebotShelfMarker::goToShelf(const Readings& in, Commands& out) {
  const OpticalFlowReading& at = *in.optical_flow;
  // Another set off for that type too, and the other type has fewer
  // claims: the lower rank goes for the other type, once (two that swap
  // back and forth would never leave).
  const auto& packets = in.range_and_bearing;
  const bool contested = std::any_of(packets.begin(), packets.end(), [&](const auto& p) {
    const auto heard = shelf_beacon::decode(p);
    return heard && heard->type == type_ && !heard->at_shelf && heard->rank > rank_;
  });
  if (contested && !yielded_)
    if (const auto other = choice(in); other && other->type != type_) {
      goTo(*other);
      yielded_ = true;
      return;
    }
  // It keeps to its object: the one of its type nearest the bearing it
  // set off on.
  double off = kAheadSector;
  for (const ImageBlob& blob : in.downward_camera)
    if (lineObject(blob) && shelf_beacon::typeOf(blob.colour) == type_) {
      const double bearing = at.yaw + std::atan2(blob.left, blob.forward);
      if (std::abs(wrapBearing(bearing - bearing_)) < off) {
        off = std::abs(wrapBearing(bearing - bearing_));
        bearing_ = bearing;
      }
    }
  const double now = static_cast<double>(steps_in_phase_) * control_step_;
  if (off < kAheadSector) last_seen_ = now;
  if (now - last_seen_ > kLostAfter) return chooseAgain(in);
  // The scanner sweeps a few of its angles a step: it keeps the last turn's
  // readings, in its odometry frame, as it turns to face the object.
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
  // Eye-bots in the air near its height, climbing to the ceiling ones too.
  std::vector<shelf_beacon::Heard> airborne;
  for (const auto& packet : in.range_and_bearing)
    if (const auto heard = shelf_beacon::decode(packet);
        heard && !heard->marking && std::abs(packet.elevation) < kLevel)
      airborne.push_back(*heard);
  // Held up by another eye-bot is not held up by the shelf.
  const bool crowded = std::any_of(airborne.begin(), airborne.end(),
                                   [](const auto& h) { return h.horizontal_distance < kPersonalSpace; });
  // (NaN: it has just set off.)
  if (std::isnan(progress_.x) || crowded ||
      std::hypot(at.x - progress_.x, at.y - progress_.y) >= kStuckDistance)
    progress_ = {at.x, at.y, now};
  const bool pressed = now - progress_.z >= kStuckTime;
  if (shelf <= params_.stand_off || pressed) {
    const auto back = pressed ? std::optional<Point3>(backedOff(at)) : std::nullopt;
    const auto& heard_all = in.range_and_bearing;
    const bool taken = std::any_of(heard_all.begin(), heard_all.end(), [&](const auto& p) {
      const auto heard = shelf_beacon::decode(p);
      return heard && heard->at_shelf &&
             (heard->horizontal_distance <= kSameShelf ||
              (heard->type == type_ && heard->horizontal_distance <= kSameTypeShelf));
    });
    if (taken) {
      const double ahead = std::isfinite(shelf) ? shelf + kObjectInside : kObjectInside;
      marked_.push_back({at.x + ahead * std::cos(bearing_), at.y + ahead * std::sin(bearing_)});
      if (!back) return chooseAgain(in);
      plan_ = FlightPlan(planOf(goToPoint(*back, at.yaw, kBackedOff)), land(kLanding), control_step_);
      type_ = Type::none;
      return enter(Phase::take_off);
    }
    plan_ = FlightPlan(hangThere(params_.climb_speed, back, at.yaw), land(kLanding), control_step_);
    return enter(Phase::attach);
  }
  // Round the eye-bots flying near it, at its own height.
  const double step = std::min(kCarrot, params_.speed * control_step_ * 5);
  double cx = step * std::cos(bearing_), cy = step * std::sin(bearing_);
  for (const auto& heard : airborne)
    if (heard.horizontal_distance < kPersonalSpace) {
      const double push = step * (kPersonalSpace - heard.horizontal_distance) / kPersonalSpace * 2;
      cx -= push * std::cos(at.yaw + heard.bearing);
      cy -= push * std::sin(at.yaw + heard.bearing);
    }
  out.flight = {FlightMode::position, at.x + cx, at.y + cy, params_.altitude, 0, 0, 0, bearing_};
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
      if (static_cast<double>(steps_in_phase_) * control_step_ < choose_at_) break;
      if (const auto chosen = choice(in)) {
        goTo(*chosen);
      } else if (static_cast<double>(steps_in_phase_) * control_step_ >= choose_at_ + kLookFor) {
        lookElsewhere(in);
      }
      break;
    case Phase::go_to_shelf:
      goToShelf(in, out);
      break;
    case Phase::attach:
      plan_.step(in, out);
      if (plan_.failed() && ++attach_failures_ < kAttachTries) {
        // Something above held it off the ceiling: it backs off and looks
        // again.
        const Point3 back = backedOff(*in.optical_flow);
        plan_ = FlightPlan(planOf(goToPoint(back, in.optical_flow->yaw, kBackedOff)), land(kLanding),
                           control_step_);
        type_ = Type::none;
        enter(Phase::take_off);
      } else if (plan_.failed()) {
        enter(Phase::failed);
      } else if (plan_.subtask() == "hang_from_ceiling") {
        phase_ = Phase::mark;
      }
      break;
    case Phase::mark:
      plan_.step(in, out);
      if (plan_.failed()) enter(Phase::failed);
      else if (secondMarker(in)) leaveShelf(*in.optical_flow);
      break;
    case Phase::rest:
      plan_.step(in, out);
      if (plan_.failed()) enter(Phase::failed);
      break;
    case Phase::failed:
      plan_.step(in, out);
      break;
  }
  // It broadcasts from the start, so that the others know it for an
  // eye-bot (type none until it claims one).
  out.send_message = phase_ != Phase::failed;
  const auto stage = phase_ == Phase::mark     ? shelf_beacon::Stage::marking
                     : phase_ == Phase::attach ? shelf_beacon::Stage::attaching
                                               : shelf_beacon::Stage::going;
  out.message = shelf_beacon::encode(type_, stage, rank_);
  out.leds = phase_ == Phase::mark ? shelf_beacon::colourOf(type_) : colours::off;
  if (phase_ == before) ++steps_in_phase_;
}

ControllerStatus EyebotShelfMarker::status() const {
  return {kSubtasks[static_cast<std::size_t>(phase_)]};
}

}  // namespace swarmsim::behaviours
