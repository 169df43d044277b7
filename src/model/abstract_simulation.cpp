#include "model/abstract_simulation.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "common/overloaded.h"
#include "simulation/streams.h"

namespace swarmsim::model {

using simulation::additionPlacement;
using simulation::drawPoint;
using simulation::drawWithoutReplacement;
using simulation::RobotFate;
using simulation::Stream;
using simulation::streamSeed;

Result<std::unique_ptr<AbstractSimulation>> AbstractSimulation::create(
    std::shared_ptr<const PreparedScenario> scenario) {
  const auto& d = scenario->definition;
  for (const auto& group : d.groups)
    if (group.controller.name != "harvester_storer")
      return Diagnostic{d.tier_where, "the abstract tier models harvester_storer robots; group '" +
                                          group.name + "' runs '" + group.controller.name + "'"};
  const auto lane = laneOf(d);
  if (!lane) return Diagnostic{d.tier_where, std::string("the abstract tier ") + kLaneNeeded};
  std::unique_ptr<AbstractSimulation> run(new AbstractSimulation(std::move(scenario), *lane));
  RandomStream placement(streamSeed(d.seed, Stream::placement, 0));
  for (std::size_t g = 0; g < d.groups.size(); ++g)
    for (long k = 0; k < d.groups[g].count; ++k) run->addAgent(g, d.groups[g].placement, placement);
  return run;
}

AbstractSimulation::AbstractSimulation(std::shared_ptr<const PreparedScenario> scenario, Lane lane)
    : scenario_(std::move(scenario)),
      lane_(lane),
      dt_(scenario_->definition.world.physics.control_step),
      event_random_(streamSeed(scenario_->definition.seed, Stream::events, 0)),
      metrics_(scenario_->definition.world.arena.outline.bounds(), 1, false,
               scenario_->definition.outputs.timeseries_every) {
  const auto& d = scenario_->definition;
  for (const auto& group : scenario_->groups) {
    behaviours::HarvesterStorerParams p;
    behaviours::HarvesterStorerParams::schema().apply(group.definition->controller.params, p);
    params_.push_back(p);
    contact_.push_back(2 * group.body.radius + d.handover_distance);
  }
  // Each agent's rule keeps a pointer to its stream: agents_ never moves.
  agents_.reserve(static_cast<std::size_t>(d.robotCapacity()));
  arrivals_.resize(1024);
}

// Robots start as harvesters on their way to the source, as the controller does.
void AbstractSimulation::addAgent(std::size_t group, const world::Polygon& region,
                                  RandomStream& placement) {
  // Bodies need no room: anywhere in the region will do.
  const world::Box2 box = region.bounds();
  const world::Vec2 at =
      drawPoint(region, placement, [](const world::Vec2&) { return true; })
          .value_or((box.min + box.max) / 2);
  const auto index = static_cast<std::uint64_t>(agents_.size());
  Agent& agent = agents_.emplace_back(
      Agent{group, RandomStream(streamSeed(scenario_->definition.seed, Stream::controller, index)),
            nullptr});
  agent.rule = behaviours::makeSwitchingRule(params_[group], agent.random);
  agent.x = at.x();
  // Robot by robot, only subtask spans: no bodies, no controller status.
  metrics_.addRobot(group, false);
  metrics_.robotWorksOn(static_cast<long>(index), steps_, behaviours::kHarvest);
  ++working_;
  count(agent, +1);
  travel(static_cast<long>(index), State::fetching, lane_.source_edge);
}

void AbstractSimulation::count(const Agent& agent, int sign) {
  const bool harvesting = agent.state == State::fetching || agent.state == State::bringing ||
                          agent.state == State::offering;
  (harvesting ? harvesters_ : storers_) += sign;
  if (agent.state == State::bringing || agent.state == State::offering ||
      agent.state == State::delivering)
    carrying_ += sign;
}

void AbstractSimulation::setState(Agent& agent, State state) {
  count(agent, -1);
  agent.state = state;
  count(agent, +1);
}

// Sets off towards `to` at the group's speed; arrives a whole number of
// control steps later, as a stepped robot would notice.
void AbstractSimulation::travel(long id, State state, double to) {
  Agent& agent = agents_[static_cast<std::size_t>(id)];
  setState(agent, state);
  const double speed = params_[agent.group].speed;
  const double steps = std::ceil(std::abs(to - agent.x) / (speed * dt_) - 1e-9);
  agent.x = to;
  const long run_end = scenario_->definition.control_steps;
  if (steps > static_cast<double>(run_end - steps_)) return;  // arrives after the run
  schedule(steps_ + std::max(1L, static_cast<long>(steps)), id);
}

// arrivals_ is a ring over the next arrivals_.size() steps, grown (a power
// of two) when a journey reaches beyond it.
void AbstractSimulation::schedule(long at, long id) {
  const auto ahead = static_cast<std::size_t>(at - steps_);
  if (ahead >= arrivals_.size()) {
    std::vector<std::vector<long>> ring(std::bit_ceil(ahead + 1));
    for (std::size_t k = 0; k < arrivals_.size(); ++k) {
      const auto step = static_cast<std::size_t>(steps_) + k;
      ring[step & (ring.size() - 1)] = std::move(arrivals_[step & (arrivals_.size() - 1)]);
    }
    arrivals_ = std::move(ring);
  }
  arrivals_[static_cast<std::size_t>(at) & (arrivals_.size() - 1)].push_back(id);
}

void AbstractSimulation::arrive(long id) {
  Agent& agent = agents_[static_cast<std::size_t>(id)];
  if (!agent.working) return;
  switch (agent.state) {
    case State::fetching:  // picks prey up on the source's edge
      return travel(id, State::bringing, lane_.exchange_near);
    case State::bringing:
      setState(agent, State::offering);
      offering_.push_back({id, steps_, 0, agent.x});
      return;
    case State::delivering:  // drops it on the nest's edge
      metrics_.countPreyEvents(1, 0);
      metrics_.countFinished(behaviours::kStore);
      return travel(id, State::returning, lane_.exchange_far);
    case State::returning:
      setState(agent, State::seeking);
      seeking_.push_back({id, steps_, 0, agent.x});
      return;
    case State::offering:
    case State::seeking:
      return;
  }
}

// The rule is asked once per waiting step, as the controller asks it.
bool AbstractSimulation::waitAndMaybeSwitch(Waiter& waiter, int subtask) {
  Agent& agent = agents_[static_cast<std::size_t>(waiter.agent)];
  if (!agent.working) return true;  // removed: leaves the queue
  ++waiter.waited;
  if (!agent.rule->shouldSwitch(waiter.waited, subtask)) return false;
  switchSubtask(waiter, subtask);
  return true;
}

void AbstractSimulation::switchSubtask(const Waiter& waiter, int subtask) {
  Agent& agent = agents_[static_cast<std::size_t>(waiter.agent)];
  agent.rule->waitEnded(waiter.waited, subtask);
  agent.x = waiter.x;
  metrics_.robotWorksOn(waiter.agent, steps_, subtask == 0 ? behaviours::kStore : behaviours::kHarvest);
  if (subtask == 0) {
    metrics_.countFinished(behaviours::kHarvest);  // its prey brought: now it stores it
    travel(waiter.agent, State::delivering, lane_.nest_edge);  // a storer now, with its own prey
  } else {
    travel(waiter.agent, State::fetching, lane_.source_edge);
  }
}

void AbstractSimulation::handOver(const Pair& pair) {
  for (const Waiter* w : {&pair.harvester, &pair.storer}) {
    Agent& agent = agents_[static_cast<std::size_t>(w->agent)];
    agent.rule->waitEnded(w->waited, w == &pair.harvester ? 0 : 1);
    agent.x = w->x;
  }
  metrics_.countPreyEvents(0, 1);
  metrics_.countFinished(behaviours::kHarvest);
  travel(pair.harvester.agent, State::fetching, lane_.source_edge);
  travel(pair.storer.agent, State::delivering, lane_.nest_edge);
}

// A partner that switched or left: back in its queue, in arrival order.
void AbstractSimulation::requeue(const Waiter& waiter, std::vector<Waiter>& queue) {
  if (!agents_[static_cast<std::size_t>(waiter.agent)].working) return;
  const auto at = std::upper_bound(queue.begin(), queue.end(), waiter,
                                   [](const Waiter& a, const Waiter& b) { return a.since < b.since; });
  queue.insert(at, waiter);
}

// One step in the exchange zone: every waiter asks its switching rule; the
// first unpaired harvesters and storers pair up; offering harvesters creep
// on through the zone and each paired storer closes in on its harvester.
void AbstractSimulation::exchange() {
  const auto keepWaiting = [&](std::vector<Waiter>& queue, int subtask) {
    std::erase_if(queue, [&](Waiter& w) { return waitAndMaybeSwitch(w, subtask); });
  };
  keepWaiting(offering_, 0);
  keepWaiting(seeking_, 1);
  std::vector<Waiter> back_offering, back_seeking;
  std::erase_if(pairs_, [&](Pair& p) {
    const bool harvester_left = waitAndMaybeSwitch(p.harvester, 0);
    const bool storer_left = waitAndMaybeSwitch(p.storer, 1);
    if (harvester_left && !storer_left) back_seeking.push_back(p.storer);
    if (storer_left && !harvester_left) back_offering.push_back(p.harvester);
    return harvester_left || storer_left;
  });
  for (const Waiter& w : back_offering) requeue(w, offering_);
  for (const Waiter& w : back_seeking) requeue(w, seeking_);
  const std::size_t paired = std::min(offering_.size(), seeking_.size());
  for (std::size_t k = 0; k < paired; ++k) pairs_.push_back({offering_[k], seeking_[k]});
  offering_.erase(offering_.begin(), offering_.begin() + static_cast<long>(paired));
  seeking_.erase(seeking_.begin(), seeking_.begin() + static_cast<long>(paired));
  const auto creep = [&](Waiter& harvester) {
    const auto group = agents_[static_cast<std::size_t>(harvester.agent)].group;
    harvester.x = std::min(harvester.x + params_[group].offer_speed * dt_, lane_.exchange_far);
  };
  for (Waiter& w : offering_) creep(w);
  std::erase_if(pairs_, [&](Pair& p) {
    creep(p.harvester);
    const auto group = agents_[static_cast<std::size_t>(p.storer.agent)].group;
    p.storer.x = std::max(p.storer.x - params_[group].seek_speed * dt_, p.harvester.x);
    if (p.storer.x - p.harvester.x > contact_[group]) return false;
    handOver(p);
    return true;
  });
}

void AbstractSimulation::fire(const scenario::EventDefinition& event) {
  // Without a body, a robot that broke down is as gone as one that left;
  // it leaves the exchange zone's queues when they next ask it to wait.
  const auto stop = [&](const scenario::StruckRobots& struck, RobotFate fate) {
    metrics_.populationChanged(time());
    std::vector<long> chosen = struck.robots;
    if (chosen.empty()) {
      for (std::size_t id = 0; id < agents_.size(); ++id)
        if (agents_[id].group == event.group && agents_[id].working)
          chosen.push_back(static_cast<long>(id));
      chosen = drawWithoutReplacement(std::move(chosen), static_cast<std::size_t>(struck.count),
                                      event_random_);
    }
    for (long id : chosen) {
      Agent& agent = agents_[static_cast<std::size_t>(id)];
      if (!agent.working) continue;
      metrics_.robotStopped(id, steps_, fate);
      count(agent, -1);
      agent.working = false;
      --working_;
    }
  };
  std::visit(Overloaded{
                 [&](const scenario::SetAction& set) {
                   behaviours::HarvesterStorerParams p;
                   behaviours::HarvesterStorerParams::schema().apply(set.params, p);
                   const bool new_rule = behaviours::switchingRuleChanges(params_[event.group], p);
                   params_[event.group] = p;
                   for (Agent& agent : agents_)
                     if (agent.group == event.group && new_rule)
                       agent.rule = behaviours::makeSwitchingRule(p, agent.random, agent.rule.get());
                 },
                 [&](const scenario::AddAction& add) {
                   metrics_.populationChanged(time());
                   RandomStream placement = additionPlacement(scenario_->definition, event);
                   for (long k = 0; k < add.count; ++k) addAgent(event.group, add.placement, placement);
                 },
                 [&](const scenario::RemoveAction& remove) { stop(remove, RobotFate::removed); },
                 [&](const scenario::DisableAction& disable) { stop(disable, RobotFate::disabled); },
                 // The loader refuses these: no bodies to push or break.
                 [](const scenario::BodyAction auto&) {},
             },
             event.action);
}

void AbstractSimulation::step() {
  const auto& events = scenario_->definition.events;
  while (next_event_ < events.size() && events[next_event_].step <= steps_)
    fire(events[next_event_++]);
  // arrive() schedules later steps only, so this step's list stays put.
  auto& due = arrivals_[static_cast<std::size_t>(steps_) & (arrivals_.size() - 1)];
  std::vector<long> arriving;
  arriving.swap(due);
  for (long id : arriving) arrive(id);
  exchange();
  ++steps_;
  const auto waiting = static_cast<long>(pairs_.size());
  metrics_.countRobots(behaviours::kHarvest, harvesters_,
                       static_cast<long>(offering_.size()) + waiting, carrying_);
  metrics_.countRobots(behaviours::kStore, storers_, static_cast<long>(seeking_.size()) + waiting, 0);
  metrics_.endStep(steps_, finished());
}

}  // namespace swarmsim::model
