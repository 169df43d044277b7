#include "model/flow_model.h"

#include <optional>

#include "control/params.h"

namespace swarmsim::model {

namespace {

std::optional<world::Box2> zoneOf(const scenario::ScenarioDefinition& s, world::ZoneRole role) {
  for (const auto& zone : s.world.zones)
    if (zone.role == role) return zone.area.bounds();
  return std::nullopt;
}

}  // namespace

Result<FlowPrediction> predictFlow(const scenario::ScenarioDefinition& s) {
  const auto source = zoneOf(s, world::ZoneRole::source);
  const auto exchange = zoneOf(s, world::ZoneRole::exchange);
  const auto nest = zoneOf(s, world::ZoneRole::nest);
  if (!source || !exchange || !nest)
    return fileError(s.file, "the flow model needs a source, an exchange and a nest zone");
  if (s.groups.empty() || s.groups[0].controller.name != "harvester_storer")
    return fileError(s.file, "the flow model describes harvester_storer robots");
  FlowPrediction p;
  p.speed = 0.1;  // harvester_storer's default
  for (const auto& entry : s.groups[0].controller.params)
    if (entry.key == "speed")
      if (const auto v = parseNumber(entry.text)) p.speed = *v;
  for (const auto& g : s.groups) p.robots += g.count;
  // Prey is picked up on entering the source and dropped on entering the
  // nest; hand-overs happen inside the exchange zone, on average mid-way.
  const double middle = (exchange->min.x() + exchange->max.x()) / 2;
  p.harvest_leg = middle - source->max.x();
  p.store_leg = nest->min.x() - middle;
  if (p.harvest_leg <= 0 || p.store_leg <= 0)
    return fileError(s.file, "the flow model needs source, exchange zone and nest in that order along x");
  p.harvest_cycle = 2 * p.harvest_leg / p.speed;
  p.store_cycle = 2 * p.store_leg / p.speed;
  // Balance: harvesters / harvest_cycle = storers / store_cycle = rate.
  p.ratio = p.store_cycle / p.harvest_cycle;
  p.harvesters = static_cast<double>(p.robots) / (1 + p.ratio);
  p.storers = static_cast<double>(p.robots) - p.harvesters;
  p.delivery_rate = static_cast<double>(p.robots) / (p.harvest_cycle + p.store_cycle);
  p.prey_per_run = p.delivery_rate * static_cast<double>(s.control_steps) * s.world.physics.control_step;
  return p;
}

}  // namespace swarmsim::model
