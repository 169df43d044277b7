#include "simulation/abstract_simulation.h"

#include <algorithm>
#include <cmath>

#include "simulation/streams.h"

namespace swarmsim::simulation {

namespace {

constexpr int kPlacementAttempts = 100000;

std::optional<world::Box2> zoneOf(const scenario::ScenarioDefinition& s, world::ZoneRole role) {
  for (const auto& zone : s.world.zones)
    if (zone.role == role) return zone.area.bounds();
  return std::nullopt;
}

}  // namespace

Result<std::unique_ptr<AbstractSimulation>> AbstractSimulation::create(
    std::shared_ptr<const PreparedScenario> scenario) {
  const auto& d = scenario->definition;
  for (const auto& group : d.groups)
    if (group.controller.name != "harvester_storer")
      return Diagnostic{d.tier_where, "the abstract tier models harvester_storer robots; group '" +
                                          group.name + "' runs '" + group.controller.name + "'"};
  const auto source = zoneOf(d, world::ZoneRole::source);
  const auto exchange = zoneOf(d, world::ZoneRole::exchange);
  const auto nest = zoneOf(d, world::ZoneRole::nest);
  if (!source || !exchange || !nest)
    return Diagnostic{d.tier_where, "the abstract tier needs a source, an exchange and a nest zone"};
  const Lane lane{source->max.x(), exchange->min.x(), exchange->max.x(), nest->min.x()};
  if (!(lane.source_edge <= lane.exchange_near && lane.exchange_far <= lane.nest_edge))
    return Diagnostic{d.tier_where,
                      "the abstract tier needs source, exchange zone and nest in that order along x"};
  std::unique_ptr<AbstractSimulation> run(new AbstractSimulation(std::move(scenario), lane));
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
}

// Robots start as harvesters on their way to the source, as the controller does.
void AbstractSimulation::addAgent(std::size_t group, const world::Polygon& region,
                                  RandomStream& placement) {
  const world::Box2 box = region.bounds();
  world::Vec2 at = (box.min + box.max) / 2;
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    const world::Vec2 p{placement.uniform(box.min.x(), box.max.x()),
                        placement.uniform(box.min.y(), box.max.y())};
    if (region.contains(p)) {
      at = p;
      break;
    }
  }
  const auto index = static_cast<std::uint64_t>(agents_.size());
  Agent& agent = agents_.emplace_back(
      Agent{group, RandomStream(streamSeed(scenario_->definition.seed, Stream::controller, index)),
            nullptr});
  agent.rule = behaviours::makeSwitchingRule(params_[group], agent.random);
  agent.x = at.x();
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

// Sets off towards `to` at the group's speed; arrives a whole number of
// control steps later, as a stepped robot would notice.
void AbstractSimulation::travel(long id, State state, double to) {
  Agent& agent = agents_[static_cast<std::size_t>(id)];
  count(agent, -1);
  agent.state = state;
  count(agent, +1);
  const double speed = params_[agent.group].speed;
  const double steps = std::ceil(std::abs(to - agent.x) / (speed * dt_) - 1e-9);
  agent.x = to;
  arrivals_.push({steps_ + std::max(1L, static_cast<long>(steps)), id});
}

void AbstractSimulation::arrive(long id) {
  Agent& agent = agents_[static_cast<std::size_t>(id)];
  if (!agent.working) return;
  switch (agent.state) {
    case State::fetching:  // picks prey up on the source's edge
      return travel(id, State::bringing, lane_.exchange_near);
    case State::bringing:
      return startWaiting(id, State::offering);
    case State::delivering:  // drops it on the nest's edge
      metrics_.countPreyEvents(1, 0);
      return travel(id, State::returning, lane_.exchange_far);
    case State::returning:
      return startWaiting(id, State::seeking);
    case State::offering:
    case State::seeking:
      return;
  }
}

void AbstractSimulation::startWaiting(long id, State state) {
  Agent& agent = agents_[static_cast<std::size_t>(id)];
  count(agent, -1);
  agent.state = state;
  count(agent, +1);
  agent.waited = 0;
  agent.partner = -1;
  waiting_.push_back(id);
}

// Ends a wait; the agent leaves waiting_ when it is next compacted.
void AbstractSimulation::stopWaiting(long id) {
  Agent& agent = agents_[static_cast<std::size_t>(id)];
  if (agent.partner >= 0) agents_[static_cast<std::size_t>(agent.partner)].partner = -1;
  agent.partner = -1;
  agent.waited = 0;
}

void AbstractSimulation::switchSubtask(long id) {
  Agent& agent = agents_[static_cast<std::size_t>(id)];
  const bool offering = agent.state == State::offering;
  agent.rule->waitEnded(agent.waited, offering ? 0 : 1);
  stopWaiting(id);
  if (offering)
    travel(id, State::delivering, lane_.nest_edge);  // a storer now, with its own prey
  else
    travel(id, State::fetching, lane_.source_edge);
}

void AbstractSimulation::handOver(long harvester, long storer) {
  for (long id : {harvester, storer}) {
    Agent& agent = agents_[static_cast<std::size_t>(id)];
    agent.rule->waitEnded(agent.waited, id == harvester ? 0 : 1);
    stopWaiting(id);
  }
  metrics_.countPreyEvents(0, 1);
  travel(harvester, State::fetching, lane_.source_edge);
  travel(storer, State::delivering, lane_.nest_edge);
}

// Offering harvesters creep on through the zone; each storer closes in on
// the harvester it is paired with, first come first paired.
void AbstractSimulation::meet() {
  std::vector<long> offering, seeking;
  for (long id : waiting_) {
    const Agent& agent = agents_[static_cast<std::size_t>(id)];
    if (agent.partner >= 0) continue;
    (agent.state == State::offering ? offering : seeking).push_back(id);
  }
  for (std::size_t k = 0; k < std::min(offering.size(), seeking.size()); ++k) {
    agents_[static_cast<std::size_t>(offering[k])].partner = seeking[k];
    agents_[static_cast<std::size_t>(seeking[k])].partner = offering[k];
  }
  for (long id : waiting_) {
    Agent& agent = agents_[static_cast<std::size_t>(id)];
    if (agent.state == State::offering)
      agent.x = std::min(agent.x + params_[agent.group].offer_speed * dt_, lane_.exchange_far);
  }
  for (std::size_t k = 0; k < waiting_.size(); ++k) {
    const long id = waiting_[k];
    Agent& storer = agents_[static_cast<std::size_t>(id)];
    if (storer.state != State::seeking || storer.partner < 0) continue;
    const long partner = storer.partner;
    const Agent& harvester = agents_[static_cast<std::size_t>(partner)];
    storer.x = std::max(storer.x - params_[storer.group].seek_speed * dt_, harvester.x);
    if (storer.x - harvester.x <= contact_[storer.group]) handOver(partner, id);
  }
}

void AbstractSimulation::fire(const scenario::EventDefinition& event) {
  using Action = scenario::EventDefinition::Action;
  if (event.action == Action::set) {
    auto& p = params_[event.group] = {};
    behaviours::HarvesterStorerParams::schema().apply(event.params, p);
    for (Agent& agent : agents_)
      if (agent.group == event.group)
        agent.rule = behaviours::makeSwitchingRule(p, agent.random, agent.rule.get());
    return;
  }
  metrics_.populationChanged(time());
  if (event.action == Action::add) {
    for (long k = 0; k < event.count; ++k) addAgent(event.group, event.placement, event_random_);
    return;
  }
  std::vector<long> chosen = event.robots;
  if (chosen.empty()) {
    for (std::size_t id = 0; id < agents_.size(); ++id)
      if (agents_[id].group == event.group && agents_[id].working)
        chosen.push_back(static_cast<long>(id));
    chosen = drawWithoutReplacement(std::move(chosen), static_cast<std::size_t>(event.count),
                                    event_random_);
  }
  // Without a body, a robot that broke down is as gone as one that left.
  for (long id : chosen) {
    Agent& agent = agents_[static_cast<std::size_t>(id)];
    if (!agent.working) continue;
    stopWaiting(id);
    count(agent, -1);
    agent.working = false;
    --working_;
  }
}

void AbstractSimulation::step() {
  const auto& events = scenario_->definition.events;
  while (next_event_ < events.size() && events[next_event_].step <= steps_)
    fire(events[next_event_++]);
  while (!arrivals_.empty() && arrivals_.top().step <= steps_) {
    const long id = arrivals_.top().agent;
    arrivals_.pop();
    arrive(id);
  }
  // The switching rule, asked once per waiting step as in the controller.
  for (std::size_t k = 0; k < waiting_.size(); ++k) {
    Agent& agent = agents_[static_cast<std::size_t>(waiting_[k])];
    if (!agent.working || (agent.state != State::offering && agent.state != State::seeking))
      continue;
    ++agent.waited;
    if (agent.rule->shouldSwitch(agent.waited, agent.state == State::offering ? 0 : 1))
      switchSubtask(waiting_[k]);
  }
  const auto stillWaiting = [&](long id) {
    const Agent& agent = agents_[static_cast<std::size_t>(id)];
    return agent.working && (agent.state == State::offering || agent.state == State::seeking);
  };
  waiting_.erase(std::remove_if(waiting_.begin(), waiting_.end(),
                                [&](long id) { return !stillWaiting(id); }),
                 waiting_.end());
  meet();
  long offering = 0, seeking = 0;
  for (long id : waiting_) {
    if (!stillWaiting(id)) continue;
    (agents_[static_cast<std::size_t>(id)].state == State::offering ? offering : seeking) += 1;
  }
  ++steps_;
  metrics_.countRobots(behaviours::kHarvest, harvesters_, offering, carrying_);
  metrics_.countRobots(behaviours::kStore, storers_, seeking, 0);
  metrics_.endStep(steps_, finished());
}

}  // namespace swarmsim::simulation
