#include "behaviours/self_assembly.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "behaviours/steering.h"

namespace swarmsim::behaviours {

namespace {

// IR readings this close to the target's bearing come from the target (rad).
constexpr double kTargetHalfWidth = 0.5;
// Heading error within which the jaw, locked straight ahead, meets the ring (rad).
constexpr double kAligned = 0.3;
// A seed this close is in the gripper's last approach: IR, not camera (m).
constexpr double kNearSeed = 0.3;
// A partner in an assembly is within this distance, centre to centre (m).
constexpr double kPartnerReach = 0.25;
// How far behind a seed an approacher goes round to (m), and the cone about
// the seed's back from which it heads straight in (rad).
constexpr double kBehindSeed = 0.3;
constexpr double kBehindCone = 0.5;
constexpr double kPi = std::numbers::pi;
// Largest random turn of a robot searching for a partner (rad per step).
constexpr double kWanderTurn = 0.4;


}  // namespace

ParamSchema<SelfAssemblyParams> SelfAssemblyParams::schema() {
  using P = SelfAssemblyParams;
  return ParamSchema<P>()
      .number("search_speed", &P::search_speed, "speed looking for a partner (m/s)", 0.001, 1)
      .number("approach_speed", &P::approach_speed, "speed towards a seed (m/s)", 0.001, 1)
      .number("creep_speed", &P::creep_speed, "speed over the last centimetres to a ring (m/s)",
              0.001, 1)
      .number("grip_proximity", &P::grip_proximity,
              "front IR value from which the gripper closes on a seed (1)", 0, 1)
      .number("contact_proximity", &P::contact_proximity,
              "front IR value above which an approaching robot backs off (1)", 0, 1)
      .integer("seed_patience", &P::seed_patience,
               "a robot seeks a seed for U[1, this] steps before it becomes one (control steps)",
               1, 1'000'000)
      .integer("seed_wait", &P::seed_wait,
               "a seed not gripped within this many steps seeks again (control steps)", 1,
               1'000'000)
      .integer("grip_steps", &P::grip_steps,
               "steps the gripper takes to close: the cost of each grip (control steps)", 1,
               1'000'000)
      .number("follow_speed", &P::follow_speed, "a follower's speed when pulled hard (m/s)",
              0.001, 1)
      .number("follow_force", &P::follow_force,
              "pull at which a follower moves at follow_speed (N)", 0.01, 1000)
      .number("still_force", &P::still_force, "a follower pulled less than this stands (N)", 0,
              1000)
      .number("hole_threshold", &P::hole_threshold,
              "downward IR value below which a robot alone sees a hole and avoids it (1)", 0, 1);
}

SelfAssembly::SelfAssembly(const SelfAssemblyParams& params, RandomStream& random)
    : params_(params), random_(&random), avoidance_(0.1, random), countdown_(drawPatience()) {}

long SelfAssembly::drawPatience() { return random_->uniformInt(1, params_.seed_patience); }

void SelfAssembly::sense(const Readings& in) {
  const bool gripping = in.gripper && in.gripper->gripping;
  const bool held = in.gripped_by.value_or(0) > 0;
  if (gripping) {
    role_ = Role::follower;
  } else if (held) {
    role_ = Role::leader;
  } else if (role_ == Role::follower || role_ == Role::leader) {
    role_ = Role::seeking;  // the partner let go, or the grip broke
    countdown_ = drawPatience();
  }
}

void SelfAssembly::act(const Readings& in, double search_bearing, std::optional<double> goal,
                       Commands& out) {
  out.turret = TurretDrive::locked;
  out.turret_speed = 0;
  if (role_ == Role::follower) return follow(in, goal, out);
  out.gripper_closed = false;
  if (role_ == Role::closing) {
    drive(0, 0, out);
    out.leds = assembly_signal::seeking;
    // The gripper closes in the last step; a miss opens it and tries again.
    if (--countdown_ > 0) return;
    out.gripper_closed = true;
    role_ = Role::approaching;
    return;
  }
  const auto seed = nearestShowing(in.camera, assembly_signal::seed);
  if (role_ == Role::seed) {
    // Facing the goal, so that whoever grips it from behind makes a pair
    // that travels in line, one robot on firm ground while the other crosses.
    turnOnTheSpot(goal.value_or(0), out);
    out.leds = assembly_signal::seed;
    if (--countdown_ <= 0) {
      role_ = Role::seeking;
      countdown_ = drawPatience();
    }
    return;
  }
  if (seed) {
    role_ = Role::approaching;
    return approach(in, *seed, goal, out);
  }
  role_ = Role::seeking;
  search(in, search_bearing, out);
}

void SelfAssembly::search(const Readings& in, double bearing, Commands& out) {
  out.leds = assembly_signal::seeking;
  if (--countdown_ <= 0) {
    role_ = Role::seed;
    countdown_ = params_.seed_wait;
    return drive(0, 0, out);
  }
  const double wander = bearing + random_->uniform(-kWanderTurn, kWanderTurn);
  drive(avoidance_.bearing(wander, withHoles(in), std::nullopt), params_.search_speed, out);
}

// Camera bearing from afar, round to the seed's back first when a goal is
// given (the seed faces it); in the last centimetres the front IR says how
// close the ring is, and the gripper closes once the jaw can reach it.
void SelfAssembly::approach(const Readings& in, const CameraBlob& seed,
                            std::optional<double> goal, Commands& out) {
  out.leds = assembly_signal::seeking;
  if (goal && std::cos(seed.angle - *goal) < std::cos(kBehindCone)) {
    // Off the seed's back: round to the point behind it first, circling
    // the seed when near it, on the side that is nearer its back.
    const double x = seed.distance * std::cos(seed.angle) - kBehindSeed * std::cos(*goal);
    const double y = seed.distance * std::sin(seed.angle) - kBehindSeed * std::sin(*goal);
    double bearing = std::atan2(y, x);
    if (seed.distance < kBehindSeed)
      bearing = seed.angle + (std::sin(seed.angle - *goal) > 0 ? -kPi / 2 : kPi / 2);
    return drive(avoidance_.bearing(bearing, withHoles(in), std::nullopt), params_.approach_speed, out);
  }
  const bool near = seed.distance < kNearSeed;
  const double closeness = proximityToward(in.proximity, seed.angle, kTargetHalfWidth);
  if (near && closeness >= params_.contact_proximity) return drive(0, -params_.creep_speed, out);
  if (near && std::abs(seed.angle) >= kAligned) return turnOnTheSpot(seed.angle, out);
  if (near && closeness >= params_.grip_proximity) {
    role_ = Role::closing;
    countdown_ = params_.grip_steps;
    return drive(0, 0, out);
  }
  const double speed = near ? params_.creep_speed : params_.approach_speed;
  const Sector target{seed.angle, kTargetHalfWidth};
  drive(avoidance_.bearing(seed.angle, withHoles(in), target), speed, out);
}

// Heads for the pair's goal, bent and sped up by the pull it feels: behind
// a leader that pulls it keeps up, ahead of one that holds it back it slows,
// pulled sideways it turns. Without a goal it only follows the pull,
// standing when the pull is below still_force.
void SelfAssembly::follow(const Readings& in, std::optional<double> goal, Commands& out) {
  out.gripper_closed = true;
  out.turret = TurretDrive::free;
  out.leds = assembly_signal::follower;
  if (leaderColour(in) == assembly_signal::disband) return letGo(out);
  double x = in.forces ? in.forces->traction_x / params_.follow_force : 0;
  double y = in.forces ? in.forces->traction_y / params_.follow_force : 0;
  if (goal) {
    x += std::cos(*goal);
    y += std::sin(*goal);
  } else if (std::hypot(x, y) * params_.follow_force < params_.still_force) {
    return drive(0, 0, out);
  }
  const double speed = params_.follow_speed * std::min(1.0, std::hypot(x, y));
  if (overHole(in)) return drive(0, x >= 0 ? speed : -speed, out);
  drive(std::atan2(y, x), speed, out);
}

// The leader is the robot at the turret's bearing, within reach.
std::optional<Colour> SelfAssembly::leaderColour(const Readings& in) {
  const double towards = in.gripper ? in.gripper->turret_angle : 0;
  for (const CameraBlob& blob : in.camera)
    if (blob.distance <= kPartnerReach && std::abs(wrapBearing(blob.angle - towards)) < kTargetHalfWidth)
      return blob.colour;
  return std::nullopt;
}

void SelfAssembly::disband(Commands& out) {
  out.gripper_closed = false;
  out.turret = TurretDrive::free;
  out.turret_speed = 0;
  out.leds = assembly_signal::disband;
  out.left_wheel_speed = out.right_wheel_speed = 0;
}

void SelfAssembly::lead(const Readings& in, double bearing, double speed, Commands& out) const {
  out.gripper_closed = false;
  out.turret = TurretDrive::free;
  out.turret_speed = 0;
  const bool backwards = std::abs(bearing) > kPi / 2;
  if (overHole(in)) return drive(0, backwards ? -speed : speed, out);
  if (!backwards) return drive(bearing, speed, out);
  const WheelSpeeds wheels = wheelsToward(wrapBearing(bearing - kPi), speed);
  out.left_wheel_speed = -wheels.right;
  out.right_wheel_speed = -wheels.left;
}

bool SelfAssembly::overHole(const Readings& in) const {
  return std::any_of(in.ground_proximity.begin(), in.ground_proximity.end(),
                     [&](const ProximityReading& r) { return r.value < params_.hole_threshold; });
}

void SelfAssembly::letGo(Commands& out) {
  out.gripper_closed = false;
  out.turret = TurretDrive::locked;
  drive(0, 0, out);
  role_ = Role::seeking;
  countdown_ = drawPatience();
}

std::optional<double> SelfAssembly::followerBearing(const Readings& in) {
  const auto follower = nearestShowing(in.camera, assembly_signal::follower, kPartnerReach);
  return follower ? std::optional<double>(follower->angle) : std::nullopt;
}

std::span<const ProximityReading> SelfAssembly::withHoles(const Readings& in) {
  obstacles_.assign(in.proximity.begin(), in.proximity.end());
  for (const ProximityReading& r : in.ground_proximity)
    if (r.value < params_.hole_threshold) obstacles_.push_back({r.angle, 1.0});
  return obstacles_;
}

void SelfAssembly::turnOnTheSpot(double bearing, Commands& out) const {
  const double turn = std::abs(bearing) < kAligned / 3 ? 0 : std::copysign(params_.creep_speed, bearing);
  out.left_wheel_speed = -turn;
  out.right_wheel_speed = turn;
}

void SelfAssembly::drive(double bearing, double speed, Commands& out) const {
  const WheelSpeeds wheels =
      speed < 0 ? WheelSpeeds{speed, speed} : wheelsToward(bearing, speed);
  out.left_wheel_speed = wheels.left;
  out.right_wheel_speed = wheels.right;
}

}  // namespace swarmsim::behaviours
