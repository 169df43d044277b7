#include "simulation/prey_handling.h"

#include <algorithm>
#include <tuple>
#include <utility>
#include <vector>

namespace swarmsim::simulation {

namespace {

const world::ZoneDefinition* zoneUnder(const world::World& world, world::BodyId body) {
  const world::Pose2 p = world.pose(body);
  return world.zoneAt({p.x, p.y});
}

double gap(const world::World& world, world::BodyId a, world::BodyId b) {
  const world::Pose2 pa = world.pose(a), pb = world.pose(b);
  return (world::Vec2(pa.x, pa.y) - world::Vec2(pb.x, pb.y)).norm() - world.spec(a).radius -
         world.spec(b).radius;
}

}  // namespace

PreyEvents handlePrey(const world::World& world, std::span<robots::Signals> signals,
                      double handover_distance) {
  PreyEvents events;
  const auto n = static_cast<world::BodyId>(signals.size());
  std::vector<bool> was_carrying(n), busy(n, false);
  for (world::BodyId i = 0; i < n; ++i) was_carrying[i] = signals[i].carrying_prey;

  for (world::BodyId i = 0; i < n; ++i) {
    const auto intent = signals[i].prey_intent;
    if (intent == PreyIntent::hold) continue;
    const world::ZoneDefinition* zone = zoneUnder(world, i);
    const auto role = zone ? zone->role : world::ZoneRole::plain;
    if (!was_carrying[i] && intent == PreyIntent::grab && role == world::ZoneRole::source) {
      signals[i].carrying_prey = true;
      signals[i].prey_type = zone->prey;
      busy[i] = true;
      ++events.picked;
    } else if (was_carrying[i] && intent == PreyIntent::release && role == world::ZoneRole::nest) {
      signals[i].carrying_prey = false;
      signals[i].prey_type = {};
      busy[i] = true;
      ++events.delivered;
    }
  }

  // Every possible hand-over, closest first: the closest pairs pass, each
  // robot in one pass at most, whatever the robots' order.
  struct Offer {
    double gap;
    world::BodyId giver, taker;
  };
  std::vector<Offer> offers;
  std::vector<world::BodyId> near;
  for (world::BodyId giver = 0; giver < n; ++giver) {
    if (busy[giver] || !was_carrying[giver] || signals[giver].prey_intent != PreyIntent::release)
      continue;
    const world::Pose2 p = world.pose(giver);
    near.clear();
    world.bodiesNear({p.x, p.y}, world.spec(giver).radius + handover_distance, giver, near);
    for (world::BodyId taker : near) {
      if (busy[taker] || was_carrying[taker] || signals[taker].prey_intent != PreyIntent::grab)
        continue;
      const double g = gap(world, giver, taker);
      if (g <= handover_distance) offers.push_back({g, giver, taker});
    }
  }
  std::sort(offers.begin(), offers.end(), [](const Offer& x, const Offer& y) {
    return std::tie(x.gap, x.giver, x.taker) < std::tie(y.gap, y.giver, y.taker);
  });
  for (const Offer& o : offers) {
    if (busy[o.giver] || busy[o.taker]) continue;
    signals[o.giver].carrying_prey = false;
    signals[o.taker].carrying_prey = true;
    signals[o.taker].prey_type = std::exchange(signals[o.giver].prey_type, {});
    busy[o.giver] = busy[o.taker] = true;
    ++events.passed;
  }
  return events;
}

}  // namespace swarmsim::simulation
