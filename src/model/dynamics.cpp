#include "model/dynamics.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <string>
#include <vector>

#include "behaviours/switching_rule.h"
#include "common/overloaded.h"

namespace swarmsim::model {

namespace {

// Waits longer than this (control steps: about 13 minutes) keep this age.
// The sigmoid has switched all but a negligible share long before.
constexpr std::size_t kLongestWait = 4095;
// A waiting cohort this small (robots) switches as a whole: this ends the age
// histogram where survival is negligible, and keeps denormals out.
constexpr double kNegligible = 1e-12;
// Slack (m) on "the two have closed the zone's depth", against rounding.
constexpr double kReachSlack = 1e-9;

enum Subtask { harvest = 0, store = 1 };  // as SwitchingRule numbers them

// Robots on their way somewhere, by the control step they arrive in.
class Journey {
 public:
  explicit Journey(std::size_t longest)
      : arriving_(std::bit_ceil(longest + 2), 0.0), mask_(arriving_.size() - 1) {}

  // `robots` set off in this step and arrive `steps` (>= 1) later. The
  // fraction splits them over two neighbouring steps, so that the mean
  // travel time stays exact.
  void depart(double robots, double steps) {
    steps = std::max(steps, 1.0);
    const auto whole = static_cast<std::size_t>(steps);
    assert(whole + 1 < arriving_.size());
    const double late = steps - static_cast<double>(whole);
    arriving_[(now_ + whole) & mask_] += robots * (1 - late);
    arriving_[(now_ + whole + 1) & mask_] += robots * late;
    travelling_ += robots;
  }
  // Moves on to the next step; the robots that arrive in it.
  double arrive() {
    now_ = (now_ + 1) & mask_;
    const double robots = arriving_[now_];
    arriving_[now_] = 0;
    travelling_ -= robots;
    return robots;
  }
  double travelling() const { return travelling_; }
  // A share of every cohort leaves (robots removed at random).
  void scale(double factor) {
    for (double& robots : arriving_) robots *= factor;
    travelling_ *= factor;
  }

 private:
  std::vector<double> arriving_;  // ring buffer by arrival step, a power of two long
  std::size_t mask_, now_ = 0;
  double travelling_ = 0;
};

// Robots waiting in the exchange zone, by waiting time: during a step, entry
// i holds those that have waited i + 1 steps, this one included.
class Waiting {
 public:
  Waiting() : by_wait_(kSlots, 0.0) {}

  // Ends a step: `robots` that reached the zone in it wait from the next
  // step on, and everyone already waiting has waited one step more.
  void join(double robots) {
    newest_ = (newest_ - 1) & kMask;
    by_wait_[newest_] = robots;
    total_ += robots;
    if (++ages_ > kLongestWait) {
      --ages_;
      robots_at(ages_ - 1) += robots_at(ages_);
      robots_at(ages_) = 0;
    }
  }
  std::size_t ages() const { return ages_; }
  double robots(std::size_t i) const { return by_wait_[(newest_ + i) & kMask]; }
  void take(std::size_t i, double robots) {
    robots_at(i) -= robots;
    total_ -= robots;
  }
  // Forgets the emptied oldest entries.
  void trim() {
    while (ages_ > 0 && robots(ages_ - 1) == 0) --ages_;
  }
  double total() const { return total_; }
  void scale(double factor) {
    for (double& robots : by_wait_) robots *= factor;
    total_ *= factor;
  }

 private:
  static constexpr std::size_t kSlots = kLongestWait + 1, kMask = kSlots - 1;
  static_assert((kSlots & kMask) == 0, "the ring's size must be a power of two");
  double& robots_at(std::size_t i) { return by_wait_[(newest_ + i) & kMask]; }
  std::vector<double> by_wait_;  // ring buffer from the newest
  std::size_t newest_ = 0, ages_ = 0;
  double total_ = 0;
};

// SigmoidThreshold's p(t_w), which depends on t_w - t_s only: tabulated at
// whole steps of t_w - t_s, and interpolated between them for a fractional
// onset. Calling it (an exp) for every waiting age of every step would take
// a third of the model's time.
class SwitchChance {
 public:
  SwitchChance(double a, double c) : a_(a), c_(c) {
    for (std::size_t i = 0; i <= 2 * kLongestWait; ++i)
      by_lead_.push_back(
          behaviours::SigmoidThreshold::probability(static_cast<double>(i), kLongestWait, a, c));
  }
  // p for waits of 1 to `waits` steps at `onset`: by_wait[i] for i + 1 steps.
  void fill(double onset, std::size_t waits, std::vector<double>& by_wait) const {
    by_wait.resize(waits);
    // The lead of the first wait, 1 - onset, as an index into by_lead_.
    const double lead = 1 - onset + kLongestWait;
    const double whole = std::floor(lead), late = lead - whole;
    double index = whole;
    for (std::size_t i = 0; i < waits; ++i, ++index) {
      if (index >= 0 && index < 2 * kLongestWait) {
        const auto j = static_cast<std::size_t>(index);
        by_wait[i] = by_lead_[j] + late * (by_lead_[j + 1] - by_lead_[j]);
      } else {
        by_wait[i] =
            behaviours::SigmoidThreshold::probability(static_cast<double>(i + 1), onset, a_, c_);
      }
    }
  }

 private:
  double a_, c_;
  std::vector<double> by_lead_;  // p at t_w - t_s = i - kLongestWait
};

// The sigmoid's onset t_s in mean field: the population means of the running
// averages each SigmoidThreshold keeps. A wait of w steps that `robots`
// robots end moves the mean by robots (w - mean) / (N window), as it moves
// each of those robots' own averages by (w - average) / window.
class MeanOnset {
 public:
  MeanOnset(const behaviours::HarvesterStorerParams& p, double robots)
      : rule_(p.onset),
        exponent_(p.ratio_exponent),
        window_(p.window),
        weight_(1 / (robots * p.window)),
        fixed_(p.onset_steps),
        average_{p.onset_steps, p.onset_steps},
        overall_(p.onset_steps) {}

  // t_s of a robot waiting in `subtask` (as SigmoidThreshold::onset).
  double of(Subtask subtask) const {
    if (rule_ == "fixed") return fixed_;
    if (rule_ == "own_average") return overall_;
    const double current = average_[subtask], other = average_[1 - subtask];
    return current * std::pow(other / current, exponent_);
  }
  // `robots` ended waits this step, of `steps` steps together.
  void waitsEnded(double robots, double steps, Subtask subtask) {
    ended_[subtask].robots += robots;
    ended_[subtask].steps += steps;
  }
  // The population changed: each wait now weighs on fewer or more robots.
  void setRobots(double robots) { weight_ = 1 / (robots * window_); }
  // Applies this step's ended waits.
  void update() {
    double robots = 0, steps = 0;
    for (int k : {harvest, store}) {
      average_[k] += weight_ * (ended_[k].steps - ended_[k].robots * average_[k]);
      robots += ended_[k].robots, steps += ended_[k].steps;
      ended_[k] = {};
    }
    overall_ += weight_ * (steps - robots * overall_);
  }

 private:
  struct Ended {
    double robots = 0, steps = 0;  // robots, and robots x their waits
  };
  std::string rule_;
  double exponent_, window_, weight_, fixed_;
  double average_[2];  // per subtask
  double overall_;
  Ended ended_[2];
};

// The fluid swarm. Each step: waiting robots switch with p(t_w), then
// waiting harvesters and storers that have met hand over, then the robots
// whose journeys end join the waiting and the nest counts its prey.
class MeanField {
 public:
  MeanField(const scenario::ScenarioDefinition& s, const FlowPrediction& flow,
            const behaviours::HarvesterStorerParams& p)
      : f_(flow),
        step_length_(flow.speed * s.world.physics.control_step),
        offer_step_(flow.offer_speed * s.world.physics.control_step),
        seek_step_(flow.seek_speed * s.world.physics.control_step),
        depth_(flow.exchange_far - flow.exchange_near),
        to_zone_(longestJourney(s)),
        to_nest_(longestJourney(s)),
        back_to_zone_(longestJourney(s)),
        chance_(p.a, p.c),
        onset_(p, static_cast<double>(flow.robots)) {
    for (std::size_t waited = 0; waited <= waitsToCross(offer_step_); ++waited)
      offerer_to_nest_.push_back(toNest(offererAt(waited)));
    for (std::size_t waited = 0; waited <= waitsToCross(seek_step_); ++waited)
      seeker_to_zone_.push_back(toZone(seekerAt(waited)));
    for (const auto& g : s.groups) place(static_cast<double>(g.count), g.placement);
    robots_ = static_cast<double>(flow.robots);
  }

  // Robots join as empty harvesters, spread evenly over `region`: slices
  // one step's travel wide.
  void place(double robots, const world::Polygon& region) {
    const auto area = region.bounds();
    const double width = area.max.x() - area.min.x();
    const long slices = std::max(1L, static_cast<long>(std::ceil(width / step_length_)));
    for (long i = 0; i < slices; ++i) {
      const double x =
          area.min.x() + width * (static_cast<double>(i) + 0.5) / static_cast<double>(slices);
      to_zone_.depart(robots / static_cast<double>(slices), toZone(x));
    }
  }

  // An event that removes, disables or adds robots; false for others. A
  // random draw removes the same share of every state in expectation.
  bool change(const scenario::EventDefinition& event) {
    const auto leave = [&](const scenario::StruckRobots& struck) {
      const double leaving =
          static_cast<double>(struck.robots.empty() ? struck.count : static_cast<long>(struck.robots.size()));
      const double factor = robots_ > 0 ? std::max(0.0, robots_ - leaving) / robots_ : 0.0;
      for (Journey* journey : {&to_zone_, &to_nest_, &back_to_zone_}) journey->scale(factor);
      offering_.scale(factor);
      seeking_.scale(factor);
      robots_ *= factor;
    };
    const bool changed = std::visit(
        Overloaded{
            [&](const scenario::AddAction& add) {
              place(static_cast<double>(add.count), add.placement);
              robots_ += static_cast<double>(add.count);
              return true;
            },
            [&](const scenario::RemoveAction& remove) {
              leave(remove);
              return true;
            },
            [&](const scenario::DisableAction& disable) {
              leave(disable);
              return true;
            },
            // Parameter changes are not modelled; robots pushed or broken still work.
            [](const scenario::SetAction&) { return false; },
            [](const scenario::BodyAction auto&) { return false; },
        },
        event.action);
    if (changed && robots_ > 0) onset_.setRobots(robots_);
    return changed;
  }

  void step() {
    const double reach_zone = to_zone_.arrive(), reach_far_edge = back_to_zone_.arrive();
    const double reach_nest = to_nest_.arrive();
    switchSome(offering_, harvest);
    switchSome(seeking_, store);
    handOver();
    onset_.update();
    delivered_ += reach_nest;
    back_to_zone_.depart(reach_nest, (f_.nest_edge - f_.exchange_far) / step_length_);
    offering_.join(reach_zone);
    seeking_.join(reach_far_edge);
  }

  double harvesters() const { return to_zone_.travelling() + offering_.total(); }
  double storers() const {
    return to_nest_.travelling() + back_to_zone_.travelling() + seeking_.total();
  }
  double delivered() const { return delivered_; }

 private:
  // Control steps of the longest journey any robot makes.
  std::size_t longestJourney(const scenario::ScenarioDefinition& s) const {
    double from = f_.source_edge, to = f_.nest_edge;
    for (const auto& g : s.groups) {
      const auto area = g.placement.bounds();
      from = std::min(from, area.min.x()), to = std::max(to, area.max.x());
    }
    return static_cast<std::size_t>(std::ceil(2 * (to - from) / step_length_)) + 1;
  }
  // Where a robot that has waited `waited` steps stands (m along x): an
  // offering harvester creeps in from the near edge, a seeking storer comes
  // from the far edge; each stops at the other edge.
  double offererAt(std::size_t waited) const {
    return f_.exchange_near + std::min(static_cast<double>(waited) * offer_step_, depth_);
  }
  double seekerAt(std::size_t waited) const {
    return f_.exchange_far - std::min(static_cast<double>(waited) * seek_step_, depth_);
  }
  // Waits after which a robot moving `step` m a step stands at the zone's
  // other edge; 0 if it does not move.
  std::size_t waitsToCross(double step) const {
    if (step == 0) return 0;
    return std::min(static_cast<std::size_t>(std::ceil(depth_ / step)), kLongestWait);
  }
  // Control steps from x: empty to the source and back to the exchange zone;
  // loaded to the nest.
  double toZone(double x) const {
    return (std::abs(x - f_.source_edge) + f_.exchange_near - f_.source_edge) / step_length_;
  }
  double toNest(double x) const { return (f_.nest_edge - x) / step_length_; }

  // A switching harvester carries its prey to the nest itself; a switching
  // storer heads for the source.
  void switchSome(Waiting& waiting, Subtask subtask) {
    chance_.fill(onset_.of(subtask), waiting.ages(), chances_);
    Journey& journey = subtask == harvest ? to_nest_ : to_zone_;
    const std::vector<double>& steps_away = subtask == harvest ? offerer_to_nest_ : seeker_to_zone_;
    double switched = 0, steps = 0, waited = 0;
    for (std::size_t i = 0; i < waiting.ages(); ++i) {
      ++waited;  // i + 1
      const double robots = waiting.robots(i);
      if (robots == 0) continue;
      double switching = robots * chances_[i];
      if (robots - switching < kNegligible) switching = robots;
      waiting.take(i, switching);
      switched += switching, steps += switching * waited;
      journey.depart(switching, steps_away[std::min(i + 1, steps_away.size() - 1)]);
    }
    onset_.waitsEnded(switched, steps, subtask);
    waiting.trim();
  }

  // Harvesters and storers meet once together they have crossed the zone's
  // depth. The longest waiting of each side are the furthest in, so they
  // meet first.
  void handOver() {
    // Waits of the oldest entries not yet matched (entry = wait - 1).
    std::size_t offered_for = offering_.ages(), sought_for = seeking_.ages();
    while (offered_for > 0 && sought_for > 0) {
      const double offered = offering_.robots(offered_for - 1),
                   sought = seeking_.robots(sought_for - 1);
      if (offered == 0) {
        --offered_for;
        continue;
      }
      if (sought == 0) {
        --sought_for;
        continue;
      }
      const double x_h = offererAt(offered_for), x_s = seekerAt(sought_for);
      if ((x_h - f_.exchange_near) + (f_.exchange_far - x_s) < depth_ - kReachSlack) break;
      const double pairs = std::min(offered, sought);
      offering_.take(offered_for - 1, pairs);
      seeking_.take(sought_for - 1, pairs);
      onset_.waitsEnded(pairs, pairs * static_cast<double>(offered_for), harvest);
      onset_.waitsEnded(pairs, pairs * static_cast<double>(sought_for), store);
      to_zone_.depart(pairs, toZone(x_h));
      to_nest_.depart(pairs, toNest(x_s));
    }
    offering_.trim();
    seeking_.trim();
  }

  FlowPrediction f_;
  double step_length_;             // m a robot travels in a control step
  double offer_step_, seek_step_;  // m an offering harvester, a seeking storer moves in one
  double depth_;                   // m, of the exchange zone
  Journey to_zone_;                // empty harvesters, via the source, to the zone's near edge
  Journey to_nest_;                // loaded storers
  Journey back_to_zone_;           // empty storers, to the zone's far edge
  Waiting offering_, seeking_;
  SwitchChance chance_;
  std::vector<double> chances_;  // this step's switching probabilities, by wait
  MeanOnset onset_;
  // Control steps from where a robot that has waited i steps stands (the
  // last entry: the zone's other edge): loaded to the nest, empty to the zone.
  std::vector<double> offerer_to_nest_, seeker_to_zone_;
  double delivered_ = 0;
  double robots_ = 0;  // working robots
};

}  // namespace

Result<AllocationDynamics> predictAllocation(const scenario::ScenarioDefinition& s,
                                             const FlowPrediction& flow) {
  const auto params = harvesterStorerParams(s);
  if (!params) return params.errors();
  if (flow.robots == 0)
    return fileError(s.file, "the allocation dynamics need robots at the start");
  if (params->strategy != "partitioned" || params->switching != "sigmoid")
    return Diagnostic{s.groups[0].controller.where,
                      "the allocation dynamics cover the sigmoid switching rule only "
                      "(switching: sigmoid, strategy: partitioned)"};
  MeanField swarm(s, flow, *params);
  const double dt = s.world.physics.control_step;
  AllocationDynamics d;
  std::size_t next_event = 0;
  std::vector<double> changes;  // s, population changes
  for (long step = 1; step <= s.control_steps; ++step) {
    // Events fire before control step `event.step`, i.e. after that many.
    for (; next_event < s.events.size() && s.events[next_event].step <= step - 1; ++next_event) {
      if (swarm.change(s.events[next_event]))
        changes.push_back(static_cast<double>(step - 1) * dt);
      else
        ++d.events_ignored;
    }
    swarm.step();
    if (step % s.outputs.timeseries_every == 0 || step == s.control_steps)
      d.samples.push_back({step, static_cast<double>(step) * dt, swarm.harvesters(),
                           swarm.storers(), swarm.delivered()});
  }
  d.prey = swarm.delivered();
  // As the simulated tiers measure it (simulation/outputs.cpp).
  std::vector<double> times, storers, harvesters;
  for (const auto& sample : d.samples) {
    times.push_back(sample.time);
    storers.push_back(sample.storers);
    harvesters.push_back(sample.harvesters);
  }
  d.convergence_rule = s.outputs.convergence;
  const simulation::SettledAllocation settled =
      simulation::settleAllocation(times, storers, harvesters, changes,
                                   static_cast<double>(s.control_steps) * dt, d.convergence_rule);
  d.settled_share = settled.share.value_or(NAN);
  d.settled_ratio = settled.ratio.value_or(INFINITY);
  d.segments = settled.segments;
  d.convergence_time = d.segments.front().convergence_time;
  return d;
}

}  // namespace swarmsim::model
