#include "behaviours/harvester_storer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

#include "behaviours/steering.h"

namespace swarmsim::behaviours {

namespace {

constexpr double kPi = std::numbers::pi;
// Largest random turn of a storer wandering in the exchange zone (rad/step).
constexpr double kWanderTurn = 0.5;
// Proximity echoes this close to the bearing of the robot a storer approaches
// come from that robot, which it must touch (rad). At hand-over distance a
// robot of the same size echoes within about 0.44 rad of its bearing.
constexpr double kPartnerHalfWidth = 0.5;
// A robot backing off a stall drives its inner wheel at this share of the outer.
constexpr double kEscapeInner = 0.3;

}  // namespace

std::unique_ptr<SwitchingRule> makeSwitchingRule(const HarvesterStorerParams& p,
                                                 RandomStream& random,
                                                 const SwitchingRule* previous) {
  if (p.strategy == "non_partitioned") return std::make_unique<DeterministicThreshold>(0);
  if (p.switching == "sigmoid") {
    const Onset onset = p.onset == "fixed"   ? Onset::fixed
                        : p.onset == "ratio" ? Onset::ratio
                                             : Onset::own_average;
    auto rule = std::make_unique<SigmoidThreshold>(
        SigmoidParams{p.a, p.c, onset, p.onset_steps, p.window, p.ratio_exponent}, random);
    if (const auto* earlier = dynamic_cast<const SigmoidThreshold*>(previous))
      rule->keepExperienceOf(*earlier);
    return rule;
  }
  if (p.switching == "reinforced") {
    const Learning learning = p.learning == "success" ? Learning::success : Learning::time;
    auto rule = std::make_unique<ReinforcedThreshold>(
        ReinforcedParams{p.xi, p.phi, learning, p.xi_success, p.phi_success, p.theta_initial,
                         p.theta_spread, p.theta_min, p.theta_max_reinforced, p.response_steps,
                         p.onset_steps, p.window},
        random);
    if (const auto* earlier = dynamic_cast<const ReinforcedThreshold*>(previous))
      rule->keepExperienceOf(*earlier);
    return rule;
  }
  return std::make_unique<DeterministicThreshold>(
      DeterministicThreshold::drawn(p.theta_max, random));
}

bool switchingRuleChanges(const HarvesterStorerParams& before, const HarvesterStorerParams& after) {
  const auto rule = [](const HarvesterStorerParams& p) {
    return std::tuple(p.strategy, p.switching, p.theta_max, p.a, p.c, p.onset, p.onset_steps,
                      p.window, p.ratio_exponent, p.learning, p.xi, p.phi, p.xi_success,
                      p.phi_success, p.theta_initial, p.theta_spread, p.theta_min,
                      p.theta_max_reinforced, p.response_steps);
  };
  return rule(before) != rule(after);
}

ParamSchema<HarvesterStorerParams> HarvesterStorerParams::schema() {
  using P = HarvesterStorerParams;
  return ParamSchema<P>()
      .number("speed", &P::speed, "travel speed between zones (m/s)", 0.01, 1)
      .number("seek_speed", &P::seek_speed, "speed of a storer in the exchange zone (m/s)", 0.01, 1)
      .number("offer_speed", &P::offer_speed,
              "speed of an offering harvester crossing the exchange zone; 0 waits at its edge (m/s)",
              0, 1)
      .number("avoidance_threshold", &P::avoidance_threshold,
              "proximity value above which an obstacle is perceived (1)", 0, 1)
      .integer("theta_max", &P::theta_max,
               "switching threshold theta is drawn from U[0, theta_max] (control steps)", 0,
               1'000'000)
      .choice("strategy", &P::strategy, {"partitioned", "non_partitioned"},
              "partitioned: hand prey over in the exchange zone; non_partitioned: theta = 0")
      .choice("switching", &P::switching, {"deterministic", "sigmoid", "reinforced"},
              "deterministic: switch after theta steps of waiting; sigmoid: with p(t_w) each step; "
              "reinforced: response thresholds that learn and forget")
      .number("a", &P::a, "sigmoid steepness (control steps)", 1e-3, 1e6)
      .number("c", &P::c, "sigmoid offset: p = 1/2 at t_w = t_s + a c (1)", -1e3, 1e3)
      .choice("onset", &P::onset, {"fixed", "own_average", "ratio"},
              "sigmoid onset t_s: onset_steps, the robot's average wait, or the ratio rule")
      .number("onset_steps", &P::onset_steps,
              "fixed sigmoid onset, and where every average wait starts (control steps)", 1, 1e6)
      .number("window", &P::window, "waits in the running averages (1 / weight of the last)", 1,
              1e6)
      .number("ratio_exponent", &P::ratio_exponent,
              "k in t_s = avg(t_w) (avg(t_w') / avg(t_w))^k, the ratio rule (1)", 0, 10)
      .choice("learning", &P::learning, {"time", "success"},
              "reinforced: thresholds learn and forget per second, or per unit of work done")
      .number("xi", &P::xi,
              "learning: time, theta of the task performed falls xi dt each step (1/s)", 0, 100)
      .number("phi", &P::phi,
              "learning: time, theta of the task not performed rises phi dt each step (1/s)", 0,
              100)
      .number("xi_success", &P::xi_success,
              "learning: success, fall of a task's theta per unit of it completed (1)", 0, 1000)
      .number("phi_success", &P::phi_success,
              "learning: success, rise of a task's theta per unit of the other completed (1)", 0,
              1000)
      .number("theta_initial", &P::theta_initial,
              "reinforced: where both thresholds start, clamped (1)", 0, 1000)
      .number("theta_spread", &P::theta_spread,
              "reinforced: thresholds start drawn from theta_initial +- theta_spread (1)", 0, 1000)
      // The two ranges meet at 1, so that theta_min <= theta_max_reinforced always.
      .number("theta_min", &P::theta_min, "reinforced: lower clamp of the thresholds (1)", 0, 1)
      .number("theta_max_reinforced", &P::theta_max_reinforced,
              "reinforced: upper clamp of the thresholds (1)", 1, 1000)
      .number("response_steps", &P::response_steps,
              "reinforced: switch chance 1 - exp(-T(s) / response_steps) per waiting step "
              "(control steps)",
              1, 1e6)
      .number("floor_level", &P::floor_level, "ground grey level of plain floor (1)", 0, 1)
      .number("exchange_level", &P::exchange_level, "ground grey level of the exchange zone (1)",
              0, 1)
      .number("nest_level", &P::nest_level, "ground grey level of the nest (1)", 0, 1)
      .number("source_level", &P::source_level, "ground grey level of the source (1)", 0, 1)
      .choice("assemble_for", &P::assemble_for, {"none", "harvest", "store"},
              "the subtask whose robots travel as gripped pairs (self-assembly, E3)")
      .number("pair_speed", &P::pair_speed, "a pair's leader's travel speed (m/s)", 0.01, 1)
      .include(SelfAssemblyParams::schema(), &P::assembly)
      .number("stall_torque", &P::stall_torque,
              "a wheel torque at or above this while driving is a stall; 0: never (N m)", 0,
              100)
      .integer("stall_steps", &P::stall_steps,
               "steps of stall after which the robot backs off (control steps)", 1, 1'000'000)
      .integer("escape_steps", &P::escape_steps,
               "steps it backs off, turning, before it tries again (control steps)", 1,
               1'000'000);
}

HarvesterStorer::HarvesterStorer(const HarvesterStorerParams& params,
                                 const ControllerContext& context)
    : params_(params),
      random_(context.random),
      control_step_(context.control_step),
      zones_({params.floor_level, params.exchange_level, params.nest_level, params.source_level}),
      avoidance_(params.avoidance_threshold, *context.random),
      switching_(makeSwitchingRule(params, *context.random)) {
  if (params.assemble_for != "none") assembly_.emplace(params.assembly, *context.random);
}

// Only what the new parameters change is rebuilt, so that a robot keeps its
// drawn threshold, the zone it is on and an avoidance turn under way.
void HarvesterStorer::reconfigure(const HarvesterStorerParams& params) {
  const auto levels = [](const HarvesterStorerParams& p) {
    return std::tuple(p.floor_level, p.exchange_level, p.nest_level, p.source_level);
  };
  const HarvesterStorerParams before = std::exchange(params_, params);
  if (levels(params) != levels(before))
    zones_ = ZoneRecogniser({params.floor_level, params.exchange_level, params.nest_level,
                             params.source_level});
  if (params.avoidance_threshold != before.avoidance_threshold)
    avoidance_ = Avoidance(params.avoidance_threshold, *random_);
  if (switchingRuleChanges(before, params))
    switching_ = makeSwitchingRule(params, *random_, switching_.get());
  // A new assembly block reads its role from the gripper sensors again.
  if (params.assemble_for != before.assemble_for || !(params.assembly == before.assembly)) {
    assembly_.reset();
    if (params.assemble_for != "none") assembly_.emplace(params.assembly, *random_);
  }
}

void HarvesterStorer::step(const Readings& in, Commands& out) {
  const Perception seen = sense(in);
  if (assembly_) {
    assembly_->sense(in);
    pair_waits_ = assembly_->role() == SelfAssembly::Role::follower &&
                  SelfAssembly::leaderColour(in) == signal::offering;
  }
  const State before = state_;
  state_ = harvesting() ? harvesterNext(seen) : storerNext(seen);
  applySwitchingRule(before);
  Action action = harvesting() ? harvesterAction(seen) : storerAction(seen);
  if (assembly_ && actInPair(in, seen, action, out)) return;
  out.leds = action.leds;
  out.prey = action.prey;
  if (escapeStall(in, action.drive, out)) return;
  setWheels(action.drive, in.proximity, out);
}

// A motor that strains at stall_torque for stall_steps while the robot
// drives means ground it cannot climb (a weak robot at a bump; stalled, it
// often turns, so one motor is enough): it backs off,
// turning to a random side, and tries again on another line. Only the
// robot's own torque sensors tell it.
bool HarvesterStorer::escapeStall(const Readings& in, const Drive& drive, Commands& out) {
  if (params_.stall_torque <= 0 || !in.forces) return false;
  if (escaping_ == 0) {
    const double torque = std::max(std::abs(in.forces->left_wheel_torque), std::abs(in.forces->right_wheel_torque));
    const bool straining = drive.speed > 0 && torque >= params_.stall_torque;
    straining_ = straining ? straining_ + 1 : 0;
    if (straining_ < params_.stall_steps) return false;
    straining_ = 0;
    escaping_ = params_.escape_steps;
    escape_left_ = random_->uniform(0, 1) < 0.5;
  }
  --escaping_;
  const double outer = -params_.speed, inner = -params_.speed * kEscapeInner;
  out.left_wheel_speed = escape_left_ ? inner : outer;
  out.right_wheel_speed = escape_left_ ? outer : inner;
  return true;
}

ControllerStatus HarvesterStorer::status() const {
  return {harvesting() ? kHarvest : kStore, perceives_obstacle_, waiting(), switching_over_, finished_};
}

// --- Self-assembly: pairs travel where one robot alone would stick.

bool HarvesterStorer::needsPair() const {
  return params_.assemble_for == (harvesting() ? kHarvest : kStore);
}

// Followers head where their leader goes: away from the light while it
// fetches, to it while it brings prey back; while it waits they follow
// only its pull.

std::optional<double> HarvesterStorer::pairGoal(const Readings& in) const {
  const auto light = lightBearing(in.light);
  if (!light) return std::nullopt;
  bool fetching = state_ == State::fetching, bringing = state_ == State::bringing;
  if (assembly_->role() == SelfAssembly::Role::follower) {
    const auto leader = SelfAssembly::leaderColour(in);
    fetching = leader == signal::harvesting;
    bringing = leader == signal::leading_back;
  }
  if (fetching) return awayFromLight(light);
  if (bringing) return towardLight(light);
  return std::nullopt;
}

bool HarvesterStorer::actInPair(const Readings& in, const Perception& seen, Action& action,
                                Commands& out) {
  const SelfAssembly::Role role = assembly_->role();
  if (!needsPair()) {
    // Switched out of the paired subtask: let go, or wait to be let go.
    if (role == SelfAssembly::Role::follower) {
      assembly_->letGo(out);
      return true;
    }
    if (role == SelfAssembly::Role::leader) {
      SelfAssembly::disband(out);
      out.prey = PreyIntent::hold;
      return true;
    }
    switching_over_ = false;
    out.gripper_closed = false;
    return false;
  }
  if (role == SelfAssembly::Role::leader) {
    switching_over_ = false;
    if (state_ == State::bringing) action.leds = signal::leading_back;
    out.leds = action.leds;
    out.prey = action.prey;
    // It avoids nothing: turning away from an obstacle is what stalls a pair.
    assembly_->lead(in, action.drive.bearing, std::min(action.drive.speed, params_.pair_speed), out);
    return true;
  }
  if (role == SelfAssembly::Role::follower) {
    switching_over_ = false;
    assembly_->act(in, 0, pairGoal(in), out);
    out.prey = PreyIntent::hold;
    return true;
  }
  // Alone: prey can be offered without a partner, but not carried across.
  // Partners are looked for in the exchange zone, away from the rough ground.
  if (state_ == State::offering) return false;
  const bool zone_known = light_at_zone_edge_ || seen.zone == Zone::exchange;
  const double search = zone_known ? wanderInZone(seen) : awayFromLight(seen.light);
  assembly_->act(in, search, pairGoal(in), out);
  out.prey = PreyIntent::hold;
  return true;
}

HarvesterStorer::Perception HarvesterStorer::sense(const Readings& in) {
  perceives_obstacle_ = perceivesObstacle(in.proximity, params_.avoidance_threshold);
  return {zones_.update(in.ground), in.carrying_prey, lightBearing(in.light),
          nearestShowing(in.camera, signal::offering)};
}

bool HarvesterStorer::harvesting() const {
  return state_ == State::fetching || state_ == State::bringing || state_ == State::offering;
}

// t_w counts the waiting steps; leaving the waiting state (a pass) or
// switching starts it again from zero. Steps a seeking storer spends over the
// zone's edge count too, so that a storer that lost the zone still switches.
void HarvesterStorer::applySwitchingRule(State before) {
  // Units done, for rules that learn from success. The prey of a harvester
  // that switched reaches the nest as its own harvest too.
  finished_ = {};
  if (before == State::offering && state_ == State::fetching) {
    switching_->unitDone(0);
    finished_ = kHarvest;
  }
  if (before == State::delivering && state_ == State::returning) {
    finished_ = kStore;
    switching_->unitDone(1);
    if (std::exchange(own_prey_, false)) switching_->unitDone(0);
  }
  const int subtask = harvesting() ? 0 : 1;
  switching_->tick(subtask, control_step_);
  if (!waiting()) {
    // A wait that ends this way ended by a hand-over, which keeps the
    // subtask (a switch resets t_w itself).
    if (waited_ > 0) switching_->waitEnded(waited_, subtask);
    waited_ = 0;
    return;
  }
  ++waited_;
  if (!switching_->shouldSwitch(waited_, subtask)) return;
  switching_->waitEnded(waited_, subtask);
  own_prey_ = state_ == State::offering;
  if (own_prey_) finished_ = kHarvest;  // its prey brought: now it stores it
  state_ = !harvesting()                ? State::fetching
           : state_ == State::offering ? State::delivering
                                       : State::returning;  // a follower whose leader waits
  waited_ = 0;
  // Joining or leaving the paired subtask takes finding a partner, or
  // letting go, before the robot can work again.
  switching_over_ = assembly_.has_value();
}

// --- Harvester: source -> exchange zone, offer, back.

HarvesterStorer::State HarvesterStorer::harvesterNext(const Perception& seen) const {
  if (!seen.carrying) return State::fetching;  // also: the prey was passed
  if (state_ == State::fetching) return State::bringing;
  return seen.zone == Zone::exchange ? State::offering : state_;
}

HarvesterStorer::Action HarvesterStorer::harvesterAction(const Perception& seen) const {
  if (state_ == State::fetching)
    return {travel(awayFromLight(seen.light)), signal::harvesting,
            seen.zone == Zone::source ? PreyIntent::grab : PreyIntent::hold};
  if (state_ == State::bringing)
    return {travel(towardLight(seen.light)), signal::harvesting, PreyIntent::hold};
  // Offering: creeping on through the zone meets the storers coming the
  // other way mid-zone; once past its far edge (or at offer_speed 0) the
  // harvester stands still so that a storer can reach it.
  if (seen.zone == Zone::exchange && params_.offer_speed > 0)
    return {{towardLight(seen.light), params_.offer_speed, std::nullopt}, signal::offering,
            PreyIntent::release};
  return {Drive{}, signal::offering, PreyIntent::release};
}

// --- Storer: exchange zone, receive, nest, back.

HarvesterStorer::State HarvesterStorer::storerNext(const Perception& seen) const {
  if (seen.carrying) return State::delivering;  // also: the prey was received
  if (state_ == State::delivering) return State::returning;
  return seen.zone == Zone::exchange ? State::seeking : state_;
}

HarvesterStorer::Action HarvesterStorer::storerAction(const Perception& seen) {
  if (state_ == State::delivering)
    return {travel(towardLight(seen.light)), signal::storing_loaded,
            seen.zone == Zone::nest ? PreyIntent::release : PreyIntent::hold};
  if (state_ == State::returning)
    return {travel(awayFromLight(seen.light)), signal::storing_empty, PreyIntent::hold};
  return {seek(seen), signal::storing_empty, PreyIntent::grab};
}

// Approaches the nearest offering harvester; without one, wanders slowly in
// the exchange zone, turning back into it when it strays over an edge.
HarvesterStorer::Drive HarvesterStorer::seek(const Perception& seen) {
  const double bearing = wanderInZone(seen);
  if (seen.offerer) return {seen.offerer->angle, params_.seek_speed, seen.offerer->angle};
  return {bearing, params_.seek_speed, std::nullopt};
}

double HarvesterStorer::wanderInZone(const Perception& seen) {
  const bool in_zone = seen.zone == Zone::exchange;
  if (in_zone) light_at_zone_edge_ = seen.light;
  return in_zone ? random_->uniform(-kWanderTurn, kWanderTurn) : backIntoZone(seen);
}

// The reverse of the heading the storer left the zone with, the light serving
// as a compass: which side of the zone it is on cannot be told from the light
// alone, since the light is close and its bearing swings as the robot moves.
double HarvesterStorer::backIntoZone(const Perception& seen) const {
  if (!seen.light || !light_at_zone_edge_) return 0;
  return wrapBearing(*seen.light - *light_at_zone_edge_ + kPi);
}

// A robot standing still avoids nothing: the moving ones avoid it.
void HarvesterStorer::setWheels(const Drive& drive, std::span<const ProximityReading> proximity,
                                Commands& out) {
  double bearing = drive.bearing;
  if (drive.speed > 0) {
    std::optional<Sector> partner;
    if (drive.partner) partner = Sector{*drive.partner, kPartnerHalfWidth};
    bearing = avoidance_.bearing(drive.bearing, proximity, partner);
  }
  const WheelSpeeds wheels = wheelsToward(bearing, drive.speed);
  out.left_wheel_speed = wheels.left;
  out.right_wheel_speed = wheels.right;
}

}  // namespace swarmsim::behaviours
