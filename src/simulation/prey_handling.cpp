#include "simulation/prey_handling.h"

#include <limits>
#include <vector>

namespace swarmsim::simulation {

namespace {

world::ZoneRole roleAt(const world::World& world, world::BodyId body) {
  const world::Pose2 p = world.pose(body);
  const auto* zone = world.zoneAt({p.x, p.y});
  return zone ? zone->role : world::ZoneRole::plain;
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
    const auto role = roleAt(world, i);
    if (!was_carrying[i] && intent == PreyIntent::grab && role == world::ZoneRole::source) {
      signals[i].carrying_prey = true;
      busy[i] = true;
      ++events.picked;
    } else if (was_carrying[i] && intent == PreyIntent::release && role == world::ZoneRole::nest) {
      signals[i].carrying_prey = false;
      busy[i] = true;
      ++events.delivered;
    }
  }

  std::vector<world::BodyId> near;
  for (world::BodyId giver = 0; giver < n; ++giver) {
    if (busy[giver] || !was_carrying[giver] || signals[giver].prey_intent != PreyIntent::release)
      continue;
    const world::Pose2 p = world.pose(giver);
    near.clear();
    world.bodiesNear({p.x, p.y}, world.spec(giver).radius + handover_distance, giver, near);
    world::BodyId best = n;
    double best_gap = std::numeric_limits<double>::infinity();
    for (world::BodyId taker : near) {
      if (busy[taker] || was_carrying[taker] || signals[taker].prey_intent != PreyIntent::grab)
        continue;
      const double g = gap(world, giver, taker);
      if (g <= handover_distance && g < best_gap) {
        best = taker;
        best_gap = g;
      }
    }
    if (best == n) continue;
    signals[giver].carrying_prey = false;
    signals[best].carrying_prey = true;
    busy[giver] = busy[best] = true;
    ++events.passed;
  }
  return events;
}

}  // namespace swarmsim::simulation
