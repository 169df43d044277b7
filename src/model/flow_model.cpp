#include "model/flow_model.h"

#include <optional>

namespace swarmsim::model {

namespace {

std::optional<world::Box2> zoneOf(const scenario::ScenarioDefinition& s, world::ZoneRole role) {
  for (const auto& zone : s.world.zones)
    if (zone.role == role) return zone.area.bounds();
  return std::nullopt;
}

}  // namespace

Result<behaviours::HarvesterStorerParams> harvesterStorerParams(
    const scenario::ScenarioDefinition& s) {
  if (s.groups.empty())
    return fileError(s.file, "the model describes harvester_storer robots; there are none");
  for (const auto& g : s.groups)
    if (g.controller.name != "harvester_storer")
      return Diagnostic{g.controller.where,
                        "the model describes harvester_storer robots, not " + g.controller.name};
  const auto& controller = s.groups[0].controller;
  behaviours::HarvesterStorerParams params;
  const auto errors = behaviours::HarvesterStorerParams::schema().apply(controller.params, params);
  if (errors.empty()) return params;
  Diagnostics diagnostics;
  for (const auto& e : errors)
    diagnostics.push_back({e.entry < controller.params_where.size()
                               ? controller.params_where[e.entry]
                               : controller.where,
                           e.message});
  return diagnostics;
}

std::optional<Lane> laneOf(const scenario::ScenarioDefinition& s) {
  const auto source = zoneOf(s, world::ZoneRole::source);
  const auto exchange = zoneOf(s, world::ZoneRole::exchange);
  const auto nest = zoneOf(s, world::ZoneRole::nest);
  if (!source || !exchange || !nest) return std::nullopt;
  // Prey is picked up on reaching the source and dropped on reaching the nest.
  const Lane lane{source->max.x(), exchange->min.x(), exchange->max.x(), nest->min.x()};
  if (!(lane.source_edge < lane.exchange_near && lane.exchange_far < lane.nest_edge))
    return std::nullopt;
  return lane;
}

Result<FlowPrediction> predictFlow(const scenario::ScenarioDefinition& s) {
  const auto lane = laneOf(s);
  if (!lane) return fileError(s.file, kLaneNeeded);
  const auto params = harvesterStorerParams(s);
  if (!params) return params.errors();
  FlowPrediction p;
  p.source_edge = lane->source_edge;
  p.exchange_near = lane->exchange_near;
  p.exchange_far = lane->exchange_far;
  p.nest_edge = lane->nest_edge;
  p.speed = params->speed;
  p.offer_speed = params->offer_speed;
  p.seek_speed = params->seek_speed;
  p.robots = s.robotCount();
  // A harvester creeps in from the near edge while a storer seeks in from the
  // far edge; entering together, they close the zone's depth at the sum of
  // their speeds. With offer_speed 0 the storer comes all the way (E1).
  const double depth = p.exchange_far - p.exchange_near;
  p.meeting_point = p.exchange_near + depth * p.offer_speed / (p.offer_speed + p.seek_speed);
  p.harvest_leg = p.meeting_point - p.source_edge;
  p.store_leg = p.nest_edge - p.meeting_point;
  p.offer_time = p.offer_speed > 0 ? (p.meeting_point - p.exchange_near) / p.offer_speed : 0;
  p.seek_time = (p.exchange_far - p.meeting_point) / p.seek_speed;
  // Hand-over to hand-over: back to the source, on to the zone, into it.
  p.harvest_cycle = (p.harvest_leg + (p.exchange_near - p.source_edge)) / p.speed + p.offer_time;
  p.store_cycle = (p.store_leg + (p.nest_edge - p.exchange_far)) / p.speed + p.seek_time;
  // Balance: harvesters / harvest_cycle = storers / store_cycle = rate.
  p.ratio = p.store_cycle / p.harvest_cycle;
  p.harvesters = static_cast<double>(p.robots) / (1 + p.ratio);
  p.storers = static_cast<double>(p.robots) - p.harvesters;
  p.delivery_rate = static_cast<double>(p.robots) / (p.harvest_cycle + p.store_cycle);
  p.prey_per_run =
      p.delivery_rate * static_cast<double>(s.control_steps) * s.world.physics.control_step;
  return p;
}

}  // namespace swarmsim::model
