#include "behaviours/delivery_line.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "behaviours/ground_zones.h"
#include "behaviours/handbot_transport.h"
#include "behaviours/steering.h"

namespace swarmsim::behaviours {

namespace {

constexpr int kLeft = 0;
constexpr double kArmDrawnIn = 0.2;  // m, the hand-bot's shortest reach
// Facing the hand-bot within this (rad) it drives; else it turns on the spot.
constexpr double kFacing = 0.15;
// Front IR readings within this of straight ahead (rad) measure the gap to the ring.
constexpr double kFront = 0.3;
// Control steps the gripper takes to close.
constexpr long kGripSteps = 5;
constexpr double kCameraRange = 0.6;  // m: team-mates nearer than this are its team's
constexpr double kObstacle = 0.3;     // IR reading above which it steers round
constexpr double kThirdTurn = 2 * std::numbers::pi / 3;
constexpr double kSpreadGain = 0.3;   // m of move per rad too near a team-mate round the hand-bot
constexpr double kShyness = 0.3;      // m of move away per unit of IR reading
constexpr double kStuck = 45;         // s going for the ring before it tries from another place
constexpr double kSettled = 0.05;     // m of wanted move below which a marker stands
constexpr double kBlocking = 0.3;     // rad: a porter this near its way to the hand-bot blocks it
constexpr double kNear = 0.3;         // m beyond mark_distance from the hand-bot at which it starts to wait
constexpr double kBackOff = 3;        // s backing out from under the hand-bot it let go
// m: a hand-bot heard this near is the one it sees, within mark_distance +
// kNear; the next shelf's is farther.
constexpr double kHandbotHere = 1.2;

enum class Floor { storage, floor };

shelf_beacon::Type lineNamed(std::string_view line) {
  using shelf_beacon::Type;
  return line == "blue" ? Type::blue : line == "red" ? Type::red : Type::none;
}

}  // namespace

namespace line_beacon {

Message encode(shelf_beacon::Type line) {
  Message m{};
  m[0] = kTag;
  m[1] = static_cast<std::uint8_t>(line);
  return m;
}

shelf_beacon::Type nearestLine(std::span<const RangeAndBearingPacket> packets, double within) {
  // Horizontally: a hand-bot that climbs is up to a metre above.
  const auto across = [](const RangeAndBearingPacket& p) { return p.range * std::cos(p.elevation); };
  const RangeAndBearingPacket* nearest = nullptr;
  for (const auto& packet : packets)
    if (packet.data[0] == kTag && across(packet) <= within && (!nearest || across(packet) < across(*nearest)))
      nearest = &packet;
  if (!nearest) return shelf_beacon::Type::none;
  using shelf_beacon::Type;
  const auto line = static_cast<Type>(nearest->data[1]);
  return line == Type::blue || line == Type::red ? line : Type::none;
}

}  // namespace line_beacon

ParamSchema<HandbotCollectorParams> HandbotCollectorParams::schema() {
  using P = HandbotCollectorParams;
  ParamSchema<P> schema;
  schema.include(HandbotClimbParams::schema(), &P::climb)
      .integer("team", &P::team, "porters that must hold its ring before it rides", 1, 8)
      .choice("line", &P::line, {"none", "blue", "red"},
              "the line it works in, that of its shelf (none: a scenario of one line)");
  return schema;
}

namespace {
HandbotClimbParams keeping(HandbotClimbParams climb) {
  climb.keep = true;
  return climb;
}
}  // namespace

HandbotCollector::HandbotCollector(const HandbotCollectorParams& params,
                                   const ControllerContext& context)
    : params_(params),
      climb_(keeping(params.climb), context),
      line_(lineNamed(params.line)) {}

std::vector<MisfitParam> HandbotCollector::misfits(const HandbotCollectorParams& params,
                                                   const Surroundings& around) {
  return HandbotClimb::misfits(params.climb, around);
}

void HandbotCollector::step(const Readings& in, Commands& out) {
  finished_ = {};
  const long held_by = in.gripped_by.value_or(0);
  out.send_message = line_ != shelf_beacon::Type::none;
  out.message = line_beacon::encode(line_);
  // Down with its object, it lets its rope go: held to the ceiling, the
  // rope would tether it to the shelf.
  if (phase_ != Phase::collect) out.rope_launched = false;
  switch (phase_) {
    case Phase::collect: {
      climb_.step(in, out);
      out.leds = line_signal::collecting;
      const std::string_view climbing = climb_.status().subtask;
      if (climbing == "done") phase_ = Phase::wait_for_porters;
      if (climbing == "failed") phase_ = Phase::done;
      return;
    }
    case Phase::wait_for_porters:
      out.leds = line_signal::carry_me;
      if (held_by < params_.team) return;
      finished_ = collectSubtask();  // the object is the porters' now
      phase_ = Phase::ride;
      return;
    case Phase::ride:
      out.leds = colours::off;
      // Its arm drawn in, the object hangs over the storage with the robot.
      out.arms.hands[kLeft].reach = kArmDrawnIn;
      if (held_by > 0) return;
      // Put down where the porters let go: the storage.
      out.arms.hands[kLeft].claw_closed = false;
      phase_ = Phase::done;
      return;
    case Phase::done:
      return;
  }
}

std::string_view HandbotCollector::collectSubtask() const {
  if (line_ == shelf_beacon::Type::blue) return kSubtasks[4];
  if (line_ == shelf_beacon::Type::red) return kSubtasks[5];
  return kSubtasks[0];
}

ControllerStatus HandbotCollector::status() const {
  // On a line it reports the line's collect subtask until it is done.
  const bool on_a_line = line_ != shelf_beacon::Type::none;
  const std::string_view subtask =
      on_a_line && phase_ != Phase::done ? collectSubtask() : kSubtasks[static_cast<std::size_t>(phase_)];
  return {subtask, false, false, false, finished_};
}

ParamSchema<HandbotPorterParams> HandbotPorterParams::schema() {
  using P = HandbotPorterParams;
  ParamSchema<P> schema;
  schema.number("approach_speed", &P::approach_speed, "towards the hand-bot (m/s)", 0.001, 1)
      .number("creep_speed", &P::creep_speed, "the last centimetres to the ring (m/s)", 0.001, 1)
      .number("creep_distance", &P::creep_distance, "centre to centre, from which it creeps (m)", 0, 1)
      .number("grip_proximity", &P::grip_proximity, "front IR reading with its jaw at the ring", 0, 1)
      .number("contact_proximity", &P::contact_proximity, "front IR reading above which it backs off", 0, 1)
      .integer("team", &P::team, "porters, itself included, that lift the hand-bot together", 1, 8)
      .number("aligned_within", &P::aligned_within, "off the light's bearing that counts as facing it (rad)", 0, 3)
      .number("align_time", &P::align_time,
              "turning to the light at most, when team-mates do not show aligned (s)", 0, 600)
      .number("speed", &P::speed, "carrying speed (m/s)", 0.001, 1)
      .number("into_storage", &P::into_storage,
              "carrying on once it or a team-mate it sees is over the storage (s)", 0, 600)
      .number("storage_level", &P::storage_level, "grey level of the storage", 0, 1)
      .number("floor_level", &P::floor_level, "grey level of the floor around it", 0, 1)
      .boolean("find_line", &P::find_line,
               "it picks a line whose shelf an eye-bot marks and heads for that beacon (E6)")
      .number("blue_share", &P::blue_share, "chance it picks the blue line when it hears both", 0, 1)
      .number("go_speed", &P::go_speed, "to a shelf (m/s)", 0.001, 1)
      .number("mark_distance", &P::mark_distance, "from the hand-bot at which it waits (m)", 0.2, 2)
      .number("settle_time", &P::settle_time,
              "waiting before it counts the markers nearer the hand-bot than itself (s)", 0, 600)
      .number("give_up_after", &P::give_up_after,
              "going to a shelf without seeing its hand-bot, before it tries the other line (s)", 1, 1e5);
  return schema;
}

HandbotPorter::HandbotPorter(const HandbotPorterParams& params, const ControllerContext& context)
    : params_(params),
      control_step_(context.control_step),
      phase_(params.find_line ? Phase::find_line : Phase::wait),
      random_(context.random),
      avoidance_(kObstacle, *context.random) {}

std::vector<MisfitParam> HandbotPorter::misfits(const HandbotPorterParams& params,
                                                const Surroundings& around) {
  if (!params.find_line ||
      std::count(around.devices.begin(), around.devices.end(), device_types::kRangeAndBearing) == 2)
    return {};
  return {{"find_line", "the eye-bots' beacons need the model to declare a range_and_bearing sensor "
                        "and actuator; this one does not"}};
}

// A line whose shelf an eye-bot marks, the other than the one it left if
// it hears both.
void HandbotPorter::findLine(const Readings& in) {
  using shelf_beacon::nearestMarking;
  bool blue = nearestMarking(in.range_and_bearing, shelf_beacon::Type::blue).has_value();
  bool red = nearestMarking(in.range_and_bearing, shelf_beacon::Type::red).has_value();
  if (blue && red && leaving_ != shelf_beacon::Type::none)
    (leaving_ == shelf_beacon::Type::blue ? blue : red) = false;
  if (!blue && !red) return;
  const bool pick_blue = blue && (!red || random_->uniform() < params_.blue_share);
  line_ = pick_blue ? shelf_beacon::Type::blue : shelf_beacon::Type::red;
  phase_ = Phase::go_to_line;
}

// Towards its line's beacon, round what its IR feels, until it sees the
// line's hand-bot.
void HandbotPorter::goToLine(const Readings& in, Commands& out) {
  const double near = params_.mark_distance + kNear;
  if (nearestShowing(in.camera, line_signal::collecting, near) ||
      nearestShowing(in.camera, line_signal::carry_me, near)) {
    // It works the line of the hand-bot it came to, which may not be the one
    // it set out for.
    if (const auto line = line_beacon::nearestLine(in.range_and_bearing, kHandbotHere);
        line != shelf_beacon::Type::none)
      line_ = line;
    phase_ = Phase::wait;
    return;
  }
  if (inPhase() >= params_.give_up_after) {
    leaving_ = line_;
    phase_ = Phase::find_line;
    return;
  }
  const auto beacon = shelf_beacon::nearestMarking(in.range_and_bearing, line_);
  const WheelSpeeds wheels =
      wheelsToward(avoidance_.bearing(beacon ? beacon->bearing : 0, in.proximity, std::nullopt), params_.go_speed);
  out.left_wheel_speed = wheels.left;
  out.right_wheel_speed = wheels.right;
}

void HandbotPorter::mark(const Readings& in, Commands& out) {
  const auto loaded = nearestShowing(in.camera, line_signal::carry_me);
  const auto handbot = loaded ? loaded : nearestShowing(in.camera, line_signal::collecting);
  if (!handbot) {
    phase_ = Phase::go_to_line;  // pushed out of sight of it
    return;
  }
  // Body frame, x ahead, y left (m).
  const double hx = handbot->distance * std::cos(handbot->angle);
  const double hy = handbot->distance * std::sin(handbot->angle);
  const double radial = handbot->distance - params_.mark_distance;
  double mx = radial * std::cos(handbot->angle), my = radial * std::sin(handbot->angle);
  // Round the hand-bot, away from the team-mates within a third of a turn
  // of it: three settle a third of a turn apart.
  const double own = std::atan2(-hy, -hx);  // its place seen from the hand-bot
  long nearer = 0;
  for (const CameraBlob& other : in.camera) {
    if (other.colour != line_signal::marking && other.colour != line_signal::gripping) continue;
    const double ox = other.distance * std::cos(other.angle), oy = other.distance * std::sin(other.angle);
    if (std::hypot(ox - hx, oy - hy) < handbot->distance) ++nearer;
    const double apart = wrapBearing(own - std::atan2(oy - hy, ox - hx));
    if (std::abs(apart) >= kThirdTurn) continue;
    const double push = kSpreadGain * std::copysign(kThirdTurn - std::abs(apart), apart);
    mx -= push * std::sin(own);
    my += push * std::cos(own);
  }
  for (const ProximityReading& p : in.proximity) {  // the shelf, the hand-bot's arms
    mx -= kShyness * p.value * std::cos(p.angle);
    my -= kShyness * p.value * std::sin(p.angle);
  }
  const double waited = inPhase();
  if (waited >= params_.settle_time && nearer >= params_.team) {
    leaving_ = line_;  // one too many here
    phase_ = Phase::find_line;
    return;
  }
  const bool settled = std::hypot(mx, my) < kSettled;
  if (loaded && nearer < params_.team && (settled || waited >= params_.settle_time)) {
    phase_ = Phase::approach;  // one of the team nearest it, from its place round it
    return;
  }
  if (settled) return;
  const WheelSpeeds wheels = wheelsToward(std::atan2(my, mx), params_.creep_speed * 3);
  out.left_wheel_speed = wheels.left;
  out.right_wheel_speed = wheels.right;
}

long HandbotPorter::teamMates(const Readings& in, Colour showing) {
  return static_cast<long>(std::count_if(in.camera.begin(), in.camera.end(), [&](const CameraBlob& b) {
    return b.colour == showing && b.distance <= kCameraRange;
  }));
}

bool HandbotPorter::onStorage(const Readings& in) const {
  GroundRecogniser<Floor, 2> floor({params_.storage_level, params_.floor_level}, Floor::floor);
  return floor.update(in.ground) == Floor::storage;
}

// Faces the lit hand-bot, drives to it, creeps the last centimetres and
// stops with its jaw at the ring, as its front IR tells.
void HandbotPorter::approach(const Readings& in, Commands& out) {
  const auto handbot = nearestShowing(in.camera, line_signal::carry_me);
  if (!handbot) {
    phase_ = Phase::wait;
    return;
  }
  const double gap = proximityToward(in.proximity, 0, kFront);
  double speed = handbot->distance > params_.creep_distance ? params_.approach_speed
                                                            : params_.creep_speed;
  if (gap >= params_.contact_proximity) speed = -params_.creep_speed;
  if (std::abs(handbot->angle) > kFacing) {
    const WheelSpeeds turn = wheelsToward(handbot->angle, params_.creep_speed);
    out.left_wheel_speed = turn.left;
    out.right_wheel_speed = turn.right;
    return;
  }
  // What its IR feels that close is the hand-bot's base, not a team-mate
  // in between: its jaw would close on the team-mate's ring.
  const bool blocked = std::any_of(in.camera.begin(), in.camera.end(), [&](const CameraBlob& b) {
    return (b.colour == line_signal::marking || b.colour == line_signal::gripping) &&
           b.distance < handbot->distance && std::abs(wrapBearing(b.angle - handbot->angle)) < kBlocking;
  });
  if (blocked) {
    phase_ = Phase::wait;  // to a free place round it
    return;
  }
  if (gap >= params_.grip_proximity && gap < params_.contact_proximity &&
      handbot->distance <= params_.creep_distance) {
    phase_ = Phase::grip;
    return;
  }
  out.left_wheel_speed = out.right_wheel_speed = speed;
}

void HandbotPorter::step(const Readings& in, Commands& out) {
  const Phase before = phase_;
  finished_ = {};
  out.left_wheel_speed = out.right_wheel_speed = 0;
  out.turret = TurretDrive::locked;
  const bool gripping = in.gripper && in.gripper->gripping;
  const bool at_shelf = phase_ == Phase::wait || phase_ == Phase::approach || phase_ == Phase::grip;
  out.leds = gripping                        ? line_signal::gripping
             : params_.find_line && at_shelf ? line_signal::marking
                                             : colours::off;
  const double seconds = inPhase();
  switch (phase_) {
    case Phase::find_line:
      findLine(in);
      break;
    case Phase::go_to_line:
      goToLine(in, out);
      break;
    case Phase::wait:
      if (params_.find_line) {
        mark(in, out);
      } else if (nearestShowing(in.camera, line_signal::carry_me)) {
        phase_ = Phase::approach;
      }
      break;
    case Phase::approach:
      approach(in, out);
      if (params_.find_line && phase_ == Phase::approach && seconds >= kStuck) phase_ = Phase::wait;
      break;
    case Phase::grip:
      out.gripper_closed = true;
      if (steps_in_phase_ < kGripSteps) break;
      if (gripping) {
        phase_ = Phase::wait_for_team;
      } else {
        out.gripper_closed = false;  // missed: closer, and again
        phase_ = Phase::approach;
      }
      break;
    case Phase::wait_for_team:
      if (teamMates(in, line_signal::gripping) + teamMates(in, line_signal::aligned) + 1 >= params_.team)
        phase_ = Phase::align;
      break;
    case Phase::align: {
      // Each turns until it faces the light and shows it; they set off
      // together, when every one does: a team that pulls different ways
      // stalls.
      turnToLightUnderRing(in, params_.speed, out);
      const auto light = lightBearing(in.light);
      const bool facing = light && std::abs(*light) <= params_.aligned_within;
      if (facing) out.leds = line_signal::aligned;
      if ((facing && teamMates(in, line_signal::aligned) + 1 >= params_.team) ||
          seconds >= params_.align_time)
        phase_ = Phase::transport;
      break;
    }
    case Phase::transport:
      out.leds = line_signal::aligned;  // still: a late team-mate sets off on it
      if (!gripping) {
        phase_ = Phase::done;  // the grip broke: alone it cannot carry
        break;
      }
      if (onStorage(in) || nearestShowing(in.camera, line_signal::arrived, kCameraRange))
        phase_ = Phase::arrive;
      carryTowardLight(in, params_.speed, out);
      break;
    case Phase::arrive:
      out.leds = line_signal::arrived;
      if (seconds < params_.into_storage) {
        carryTowardLight(in, params_.speed, out);
        break;
      }
      out.gripper_closed = false;
      finished_ = transportSubtask();
      phase_ = Phase::done;
      break;
    case Phase::done:
      out.gripper_closed = false;
      // Back for the line's next object, or the other's.
      if (params_.find_line && seconds >= kBackOff) {
        leaving_ = shelf_beacon::Type::none;
        phase_ = Phase::find_line;
      } else if (params_.find_line) {
        out.left_wheel_speed = out.right_wheel_speed = -params_.creep_speed;
      }
      break;
  }
  steps_in_phase_ = phase_ == before ? steps_in_phase_ + 1 : 0;
}

std::string_view HandbotPorter::transportSubtask() const {
  if (line_ == shelf_beacon::Type::blue) return kSubtasks[9];
  if (line_ == shelf_beacon::Type::red) return kSubtasks[10];
  return kSubtasks[5];
}

ControllerStatus HandbotPorter::status() const {
  std::string_view subtask;
  if (phase_ == Phase::find_line) {
    subtask = kSubtasks[8];
  } else if (params_.find_line && phase_ != Phase::done) {
    subtask = transportSubtask();
  } else {
    subtask = kSubtasks[static_cast<std::size_t>(phase_)];
  }
  return {subtask, false, false, false, finished_};
}

}  // namespace swarmsim::behaviours
