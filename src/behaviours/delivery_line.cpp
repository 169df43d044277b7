#include "behaviours/delivery_line.h"

#include <algorithm>
#include <cmath>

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
constexpr double kCameraRange = 0.6;  // m, the study foot-bot's

enum class Floor { storage, floor };

}  // namespace

ParamSchema<HandbotCollectorParams> HandbotCollectorParams::schema() {
  using P = HandbotCollectorParams;
  ParamSchema<P> schema;
  schema.include(HandbotClimbParams::schema(), &P::climb)
      .integer("team", &P::team, "porters that must hold its ring before it rides", 1, 8);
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
    : params_(params), climb_(keeping(params.climb), context) {}

std::vector<MisfitParam> HandbotCollector::misfits(const HandbotCollectorParams& params,
                                                   const Surroundings& around) {
  return HandbotClimb::misfits(params.climb, around);
}

void HandbotCollector::step(const Readings& in, Commands& out) {
  finished_ = {};
  const long held_by = in.gripped_by.value_or(0);
  // Down with its object, it lets its rope go: held to the ceiling, the
  // rope would tether it to the shelf.
  if (phase_ != Phase::collect) out.rope_launched = false;
  switch (phase_) {
    case Phase::collect: {
      climb_.step(in, out);
      const std::string_view climbing = climb_.status().subtask;
      if (climbing == "done") phase_ = Phase::wait_for_porters;
      if (climbing == "failed") phase_ = Phase::done;
      return;
    }
    case Phase::wait_for_porters:
      out.leds = line_signal::carry_me;
      if (held_by < params_.team) return;
      finished_ = kSubtasks[0];  // the object is the porters' now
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

ControllerStatus HandbotCollector::status() const {
  return {kSubtasks[static_cast<std::size_t>(phase_)], false, false, false, finished_};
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
      .number("floor_level", &P::floor_level, "grey level of the floor around it", 0, 1);
  return schema;
}

HandbotPorter::HandbotPorter(const HandbotPorterParams& params, const ControllerContext& context)
    : params_(params), control_step_(context.control_step) {}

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
  if (gap >= params_.grip_proximity && gap < params_.contact_proximity) {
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
  out.leds = gripping ? line_signal::gripping : colours::off;
  const double seconds = static_cast<double>(steps_in_phase_) * control_step_;
  switch (phase_) {
    case Phase::wait:
      if (nearestShowing(in.camera, line_signal::carry_me)) phase_ = Phase::approach;
      break;
    case Phase::approach:
      approach(in, out);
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
      finished_ = kSubtasks[5];
      phase_ = Phase::done;
      break;
    case Phase::done:
      out.gripper_closed = false;
      break;
  }
  steps_in_phase_ = phase_ == before ? steps_in_phase_ + 1 : 0;
}

ControllerStatus HandbotPorter::status() const {
  return {kSubtasks[static_cast<std::size_t>(phase_)], false, false, false, finished_};
}

}  // namespace swarmsim::behaviours
