#include "simulation/prey_handling.h"

#include <gtest/gtest.h>

namespace swarmsim::simulation {
namespace {

using world::Polygon;

struct Floor {
  world::World world;
  std::vector<robots::Signals> signals;
  explicit Floor(const world::WorldDefinition& d = definition()) : world(d) {}
  static world::WorldDefinition definition() {
    world::WorldDefinition d;
    d.arena.outline = Polygon::rectangle({0, 0}, {3, 1});
    d.zones.push_back({"source", world::ZoneRole::source, 0, Polygon::rectangle({0, 0}, {0.5, 1}), {}, ""});
    d.zones.push_back({"nest", world::ZoneRole::nest, 0.25, Polygon::rectangle({2.5, 0}, {3, 1}), {}, ""});
    return d;
  }
  world::BodyId add(double x, double y, bool carrying, PreyIntent intent) {
    world::BodySpec spec;
    spec.radius = 0.058;
    signals.push_back({});
    signals.back().carrying_prey = carrying;
    signals.back().prey_intent = intent;
    return world.addRobot(spec, {x, y, 0});
  }
  PreyEvents handle() { return handlePrey(world, signals, 0.02); }
};

TEST(PreyHandling, GrabbingOverTheSourcePicksUpAndReleasingOverTheNestDelivers) {
  Floor f;
  const auto picker = f.add(0.2, 0.5, false, PreyIntent::grab);
  const auto deliverer = f.add(2.8, 0.5, true, PreyIntent::release);
  const auto holder = f.add(2.8, 0.2, true, PreyIntent::hold);
  const PreyEvents e = f.handle();
  EXPECT_EQ(e.picked, 1);
  EXPECT_EQ(e.delivered, 1);
  EXPECT_TRUE(f.signals[picker].carrying_prey);
  EXPECT_FALSE(f.signals[deliverer].carrying_prey);
  EXPECT_TRUE(f.signals[holder].carrying_prey);
}

// A source's `prey` names the type its prey is; the type goes with the
// prey from robot to robot and is gone once delivered.
TEST(PreyHandling, PreyKeepsItsSourcesTypeUntilDelivered) {
  world::WorldDefinition d = Floor::definition();
  d.zones[0].prey = "blue";
  Floor f(d);
  const auto picker = f.add(0.2, 0.5, false, PreyIntent::grab);
  const auto giver = f.add(1.5, 0.5, true, PreyIntent::release);
  f.signals[giver].prey_type = "red";
  const auto taker = f.add(1.5 + 0.116 + 0.01, 0.5, false, PreyIntent::grab);
  const auto deliverer = f.add(2.8, 0.5, true, PreyIntent::release);
  f.signals[deliverer].prey_type = "blue";
  const PreyEvents e = f.handle();
  EXPECT_EQ(e.picked + e.passed + e.delivered, 3);
  EXPECT_EQ(f.signals[picker].prey_type, "blue");
  EXPECT_EQ(f.signals[taker].prey_type, "red");
  EXPECT_TRUE(f.signals[giver].prey_type.empty());
  EXPECT_TRUE(f.signals[deliverer].prey_type.empty());
}

TEST(PreyHandling, TouchingRobotsThatAgreeHandOver) {
  Floor f;
  const auto giver = f.add(1.5, 0.5, true, PreyIntent::release);
  const auto taker = f.add(1.5 + 0.116 + 0.01, 0.5, false, PreyIntent::grab);
  EXPECT_EQ(f.handle().passed, 1);
  EXPECT_FALSE(f.signals[giver].carrying_prey);
  EXPECT_TRUE(f.signals[taker].carrying_prey);
}

TEST(PreyHandling, NoHandOverWithoutContactOrAgreement) {
  Floor f;
  f.add(1.5, 0.5, true, PreyIntent::release);
  f.add(1.5 + 0.116 + 0.05, 0.5, false, PreyIntent::grab);   // 5 cm gap: too far
  f.add(1.5, 0.5 + 0.116, false, PreyIntent::hold);          // touching, not grabbing
  EXPECT_EQ(f.handle().passed, 0);
}

TEST(PreyHandling, TheNearestOfTwoTakersGetsThePrey) {
  Floor f;
  f.add(1.5, 0.5, true, PreyIntent::release);
  const auto far = f.add(1.5 - 0.116 - 0.015, 0.5, false, PreyIntent::grab);
  const auto near = f.add(1.5 + 0.116 + 0.005, 0.5, false, PreyIntent::grab);
  EXPECT_EQ(f.handle().passed, 1);
  EXPECT_TRUE(f.signals[near].carrying_prey);
  EXPECT_FALSE(f.signals[far].carrying_prey);
}

TEST(PreyHandling, TheClosestGiverWinsWhateverTheOrder) {
  for (const bool closest_first : {true, false}) {
    Floor f;
    const double taker_x = 1.5;
    const double near_x = taker_x + 0.116 + 0.005, far_x = taker_x - 0.116 - 0.015;
    const auto first = f.add(closest_first ? near_x : far_x, 0.5, true, PreyIntent::release);
    const auto taker = f.add(taker_x, 0.5, false, PreyIntent::grab);
    const auto second = f.add(closest_first ? far_x : near_x, 0.5, true, PreyIntent::release);
    EXPECT_EQ(f.handle().passed, 1);
    EXPECT_TRUE(f.signals[taker].carrying_prey);
    EXPECT_EQ(f.signals[closest_first ? first : second].carrying_prey, false);
    EXPECT_EQ(f.signals[closest_first ? second : first].carrying_prey, true);
  }
}

}  // namespace
}  // namespace swarmsim::simulation
