// Scenario events at the physics tier: robots leave, break down, join, or
// change their controllers' parameters before the control step
// round(at / control_step), and the world, the metrics and the result files
// show it.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "simulation/outputs.h"
#include "simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

using testing::prepareText;
using testing::runToEnd;

// The E2 symmetric arena (scenarios/abstract/symmetric.yaml) with ten
// harvester_storer footbots; append "events:\n" and items. 40 s by default.
const std::string kArena = R"(name: events
seed: ${seed}
parameters: {seed: 1, steps: 200}
control_steps: ${steps}
physics: {control_step: 0.2}
arena: {rectangle: [5, 2], wall_height: 0.2, floor_ground: 1.0}
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.5]}
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.0, 3.0]}
  - {name: nest, role: nest, ground: 0.25, stripe: [4.5, 5]}
lights:
  - {position: [5, 1, 0.3], intensity: 1.0}
robots:
  - group: footbots
    model: footbot_study
    count: 10
    placement: {stripe: [0, 2.0]}
    controller:
      name: harvester_storer
      params: {switching: sigmoid, offer_speed: 0.05, seek_speed: 0.05}
)";

// Two homing couriers pick prey up in the source at once and deliver it
// about 14 s later.
using testing::kCorridor;

std::string withEvents(const std::string& base, const std::string& items) {
  return base + "events:\n" + items;
}

std::unique_ptr<Simulation> create(std::shared_ptr<const PreparedScenario> scenario) {
  auto simulation = Simulation::create(std::move(scenario));
  EXPECT_TRUE(simulation.ok()) << formatAll(simulation.errors());
  return simulation ? std::move(*simulation) : nullptr;
}

void stepTo(Simulation& simulation, long steps) {
  while (simulation.stepsDone() < steps && !simulation.finished()) simulation.step();
}

long robotsIn(const TimeseriesRow& row) {
  return std::accumulate(row.robots_per_subtask.begin(), row.robots_per_subtask.end(), 0L);
}

std::vector<long> withPresence(const Simulation& simulation, Presence presence) {
  std::vector<long> ids;
  for (std::size_t id = 0; id < simulation.robots().size(); ++id)
    if (simulation.robots()[id].presence == presence) ids.push_back(static_cast<long>(id));
  return ids;
}

double distance(const world::Pose2& a, const world::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

TEST(Events, RemovingThreeOfTenDropsTheCountExactlyAfterTheEventStep) {
  // at 4 s = step 20: fires before the 21st step, so the row of step 20
  // still has ten robots and the row of step 21 has seven.
  const auto run = runToEnd(prepareText(withEvents(kArena, "  - {at: 4, remove: 3}\n")));
  ASSERT_TRUE(run);
  EXPECT_FALSE(run->failure());
  const auto& rows = run->metrics().timeseries();
  ASSERT_EQ(rows.size(), 200u);
  for (const auto& row : rows) EXPECT_EQ(robotsIn(row), row.step <= 20 ? 10 : 7) << row.step;
  EXPECT_EQ(run->workingRobots(), 7);
  EXPECT_EQ(run->robots().size(), 10u);  // ids stay taken
  EXPECT_EQ(withPresence(*run, Presence::removed).size(), 3u);
  EXPECT_EQ(withPresence(*run, Presence::working).size(), 7u);
}

TEST(Events, ARemovedRobotLeavesTheWorld) {
  const auto run = runToEnd(prepareText(withEvents(kArena, "  - {at: 4, remove: [2, 7]}\n")));
  ASSERT_TRUE(run);
  const world::World& world = run->world();
  for (long id : {2L, 7L}) {
    const Robot& robot = run->robots()[static_cast<std::size_t>(id)];
    EXPECT_EQ(robot.presence, Presence::removed);
    EXPECT_TRUE(world.removed(robot.body));
    EXPECT_FALSE(run->signals()[robot.body].carrying_prey);
  }
  // No working robot senses them, from anywhere in the arena; every other
  // working robot is still found.
  std::set<world::BodyId> working;
  for (const Robot& robot : run->robots())
    if (robot.presence == Presence::working) working.insert(robot.body);
  ASSERT_EQ(working.size(), 8u);
  for (world::BodyId body : working) {
    const world::Pose2 p = world.pose(body);
    std::vector<world::BodyId> near;
    world.bodiesNear({p.x, p.y}, 10.0, body, near);
    std::set<world::BodyId> found(near.begin(), near.end());
    std::set<world::BodyId> others = working;
    others.erase(body);
    EXPECT_EQ(found, others) << "robot " << body;
  }
  // Not even where it was last.
  const world::Pose2 last = world.pose(run->robots()[2].body);
  std::vector<world::BodyId> near;
  world.bodiesNear({last.x, last.y}, 0.01, run->robots()[7].body, near);
  EXPECT_EQ(std::count(near.begin(), near.end(), run->robots()[2].body), 0);
}

TEST(Events, DisabledRobotsStandStillAndStayObstaclesWhileOthersMove) {
  auto simulation = create(prepareText(withEvents(kArena, "  - {at: 4, disable: 3}\n")));
  ASSERT_TRUE(simulation);
  stepTo(*simulation, 20);  // the event fires in the next step
  std::vector<world::Pose2> before;
  for (const Robot& robot : simulation->robots())
    before.push_back(simulation->world().pose(robot.body));
  stepTo(*simulation, 200);
  const auto disabled = withPresence(*simulation, Presence::disabled);
  ASSERT_EQ(disabled.size(), 3u);
  EXPECT_EQ(simulation->workingRobots(), 7);
  for (long id : disabled) {
    const Robot& robot = simulation->robots()[static_cast<std::size_t>(id)];
    const world::Pose2 now = simulation->world().pose(robot.body);
    EXPECT_NEAR(now.x, before[static_cast<std::size_t>(id)].x, 1e-9) << id;
    EXPECT_NEAR(now.y, before[static_cast<std::size_t>(id)].y, 1e-9) << id;
    EXPECT_NEAR(now.yaw, before[static_cast<std::size_t>(id)].yaw, 1e-9) << id;
    EXPECT_FALSE(simulation->world().removed(robot.body));
    // Still a body: found where it stands, and the spot is not free.
    const world::BodyId other = simulation->robots()[id == 0 ? 1 : 0].body;
    std::vector<world::BodyId> near;
    simulation->world().bodiesNear({now.x, now.y}, 0.01, other, near);
    EXPECT_EQ(std::count(near.begin(), near.end(), robot.body), 1) << id;
    EXPECT_FALSE(simulation->world().isFree({now.x, now.y}, 0.01)) << id;
  }
  // 36 s of travel at up to 0.1 m/s: every working robot got somewhere.
  for (long id : withPresence(*simulation, Presence::working)) {
    const Robot& robot = simulation->robots()[static_cast<std::size_t>(id)];
    EXPECT_GT(distance(simulation->world().pose(robot.body), before[static_cast<std::size_t>(id)]),
              0.3)
        << id;
  }
  // Metrics count only the working robots.
  const auto& rows = simulation->metrics().timeseries();
  for (const auto& row : rows) EXPECT_EQ(robotsIn(row), row.step <= 20 ? 10 : 7) << row.step;
}

TEST(Events, AddingFourRobotsPlacesThemInTheRegion) {
  auto simulation = create(prepareText(
      withEvents(kArena, "  - {at: 4, add: 4, placement: {stripe: [2.5, 3.5]}}\n")));
  ASSERT_TRUE(simulation);
  stepTo(*simulation, 20);
  EXPECT_EQ(simulation->robots().size(), 10u);
  simulation->step();  // the event, then one step: at most 0.1 m/s * 0.2 s = 2 cm
  ASSERT_EQ(simulation->robots().size(), 14u);
  EXPECT_EQ(simulation->workingRobots(), 14);
  for (std::size_t id = 10; id < 14; ++id) {
    const world::Pose2 p = simulation->world().pose(simulation->robots()[id].body);
    EXPECT_GE(p.x, 2.5 - 0.021) << id;
    EXPECT_LE(p.x, 3.5 + 0.021) << id;
    EXPECT_GT(p.y, 0) << id;
    EXPECT_LT(p.y, 2) << id;
    EXPECT_EQ(simulation->robots()[id].body, id);
  }
  // Not overlapping: centres at least two radii (2 x 0.058 m) apart when
  // placed, less the 2 cm each may have moved since.
  for (std::size_t i = 10; i < 14; ++i)
    for (std::size_t j = i + 1; j < 14; ++j)
      EXPECT_GT(distance(simulation->world().pose(simulation->robots()[i].body),
                         simulation->world().pose(simulation->robots()[j].body)),
                0.116 - 0.04)
          << i << ", " << j;
  stepTo(*simulation, 200);
  const auto& rows = simulation->metrics().timeseries();
  for (const auto& row : rows) EXPECT_EQ(robotsIn(row), row.step <= 20 ? 10 : 14) << row.step;
}

TEST(Events, AddedRobotsStartInTheGroupsPlacementByDefault) {
  auto simulation = create(prepareText(withEvents(kArena, "  - {at: 1, add: 6}\n")));
  ASSERT_TRUE(simulation);
  stepTo(*simulation, 6);
  ASSERT_EQ(simulation->robots().size(), 16u);
  for (std::size_t id = 10; id < 16; ++id) {
    const world::Pose2 p = simulation->world().pose(simulation->robots()[id].body);
    EXPECT_LE(p.x, 2.0 + 0.021) << id;
  }
}

TEST(Events, RobotsThatDoNotFitFailTheRunAtTheEvent) {
  auto simulation = create(prepareText(
      withEvents(kArena, "  - {at: 2, add: 40, placement: {rectangle: {min: [2.4, 0.9], max: [2.6, 1.1]}}}\n")));
  ASSERT_TRUE(simulation);
  while (!simulation->finished()) simulation->step();
  ASSERT_TRUE(simulation->failure());
  EXPECT_EQ(simulation->stepsDone(), 10);  // fired before the 11th step, which never ran
  EXPECT_EQ(simulation->failure()->where.line, 22);
  EXPECT_NE(simulation->failure()->message.find("of 40 of group 'footbots'"), std::string::npos)
      << simulation->failure()->message;
}

// The farthest any working robot (of id from_id on) gets in 25 control
// steps (5 s), over `windows` such stretches. Per step, a robot pushed in a
// contact can go a little faster than its wheels; over 5 s it cannot.
double farthestIn5s(Simulation& simulation, int windows, std::size_t from_id = 0) {
  double farthest = 0;
  for (int w = 0; w < windows; ++w) {
    std::vector<world::Pose2> start;
    for (const Robot& robot : simulation.robots())
      start.push_back(simulation.world().pose(robot.body));
    for (int k = 0; k < 25; ++k) simulation.step();
    for (std::size_t id = from_id; id < start.size(); ++id) {
      const Robot& robot = simulation.robots()[id];
      if (robot.presence != Presence::working) continue;
      farthest = std::max(farthest, distance(simulation.world().pose(robot.body), start[id]));
    }
  }
  return farthest;
}

TEST(Events, SetSlowsTheGroupDownAndRobotsThatJoinLaterToo) {
  // speed 0.1 m/s (the default) until 10 s, then 0.05 m/s; every other
  // speed of the scenario is already 0.05 m/s. Measured: the farthest
  // robot covers 0.44-0.50 m in 5 s before and 0.248 m after.
  auto simulation = create(prepareText(withEvents(kArena,
                                                  "  - {at: 10, set: {speed: 0.05}}\n"
                                                  "  - {at: 20, add: 3}\n"),
                                       {{"steps", "300"}}));
  ASSERT_TRUE(simulation);
  const double before = farthestIn5s(*simulation, 2);  // steps 0-50
  EXPECT_GT(before, 0.4);
  EXPECT_LE(before, 0.5 + 1e-9);
  const double after = farthestIn5s(*simulation, 2);  // steps 50-100
  EXPECT_LE(after, 0.25 + 1e-9);
  EXPECT_GT(after, 0.2);
  simulation->step();  // step 100: the robots join
  ASSERT_EQ(simulation->robots().size(), 13u);
  // The newcomers were built with the group's parameters as they are now.
  const double newcomers = farthestIn5s(*simulation, 6, 10);
  EXPECT_LE(newcomers, 0.25 + 1e-9);
  EXPECT_GT(newcomers, 0.2);
  // A parameter change is no population change; the add (at 20 s) is.
  EXPECT_EQ(simulation->metrics().populationChanges(), std::vector<double>{20});
}

TEST(Events, ARemovedRobotsPreyIsLostADisabledOneKeepsIt) {
  // Alone, the couriers deliver both prey in 60 s (metrics_test).
  const auto alone = runToEnd(prepareText(kCorridor));
  ASSERT_TRUE(alone);
  ASSERT_EQ(alone->metrics().preyDelivered(), 2);
  for (const char* action : {"remove", "disable"}) {
    const auto run =
        runToEnd(prepareText(withEvents(kCorridor, std::string("  - {at: 2, ") + action + ": [0]}\n")));
    ASSERT_TRUE(run);
    EXPECT_EQ(run->metrics().preyDelivered(), 1) << action;
    EXPECT_EQ(run->workingRobots(), 1) << action;
    const Robot& robot = run->robots()[0];
    EXPECT_EQ(run->signals()[robot.body].carrying_prey, std::string(action) == "disable")
        << action;
    // Only the working courier is counted, and it no longer carries at the end.
    EXPECT_EQ(robotsIn(run->metrics().timeseries().back()), 1) << action;
    EXPECT_EQ(run->metrics().timeseries().back().carrying, 0) << action;
  }
}

TEST(Events, MetricsJsonHasTheRobotsAndAConvergenceSegmentPerPopulationChange) {
  const auto run = runToEnd(prepareText(withEvents(kArena,
                                                   "  - {at: 4, remove: 3}\n"
                                                   "  - {at: 30, disable: 2}\n")));
  ASSERT_TRUE(run);
  const std::string json = metricsJson(*run);
  EXPECT_NE(json.find("\"robots\": 10,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"robots_working_at_end\": 5,"), std::string::npos) << json;
  // 40 s is shorter than two convergence windows: no times.
  EXPECT_NE(json.find("\"convergence\": [{\"from\": 0, \"time\": null}, {\"from\": 4, \"time\": "
                      "null}, {\"from\": 30, \"time\": null}]"),
            std::string::npos)
      << json;
}

TEST(Events, EventsAtTheSameMomentStartOneSegment) {
  const auto run = runToEnd(prepareText(withEvents(kArena,
                                                   "  - {at: 4, remove: 3}\n"
                                                   "  - {at: 4, add: 1}\n")));
  ASSERT_TRUE(run);
  EXPECT_EQ(run->workingRobots(), 8);
  EXPECT_EQ(run->robots().size(), 11u);
  const std::string json = metricsJson(*run);
  EXPECT_NE(json.find("\"robots_working_at_end\": 8,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"convergence\": [{\"from\": 0, \"time\": null}, {\"from\": 4, \"time\": null}]"),
            std::string::npos)
      << json;
}

TEST(Events, ThreeEventsInTimeOrderAllFire) {
  const auto run = runToEnd(prepareText(withEvents(kArena,
                                                   "  - {at: 4, remove: 3}\n"
                                                   "  - {at: 4, add: 1}\n"
                                                   "  - {at: 30, disable: 2}\n")));
  ASSERT_TRUE(run);
  EXPECT_EQ(run->scenario().definition.events.size(), 3u);
  EXPECT_EQ(withPresence(*run, Presence::removed).size(), 3u);
  EXPECT_EQ(withPresence(*run, Presence::disabled).size(), 2u);
  EXPECT_EQ(run->workingRobots(), 6);
  EXPECT_NE(metricsJson(*run).find("\"robots_working_at_end\": 6,"), std::string::npos);
}

TEST(Events, TheSameSeedGivesTheSameRunBitForBit) {
  for (const std::string items : {"  - {at: 3, remove: 2}\n  - {at: 9, add: 3}\n",
                                  "  - {at: 6, disable: 2}\n  - {at: 12, set: {speed: 0.07}}\n"}) {
    const std::string text = withEvents(kArena, items);
    const auto a = runToEnd(prepareText(text, {{"seed", "3"}}));
    const auto b = runToEnd(prepareText(text, {{"seed", "3"}}));
    const auto c = runToEnd(prepareText(text, {{"seed", "4"}}));
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(timeseriesCsv(*a), timeseriesCsv(*b)) << items;
    EXPECT_EQ(metricsJson(*a), metricsJson(*b)) << items;
    EXPECT_EQ(withPresence(*a, Presence::working), withPresence(*b, Presence::working)) << items;
    EXPECT_EQ(withPresence(*a, Presence::working).size(), items.find("add") != std::string::npos ? 11u : 8u);
    ASSERT_EQ(a->robots().size(), b->robots().size());
    for (std::size_t id = 0; id < a->robots().size(); ++id) {
      const auto pa = a->world().pose(a->robots()[id].body);
      const auto pb = b->world().pose(b->robots()[id].body);
      EXPECT_EQ(pa.x, pb.x) << id;
      EXPECT_EQ(pa.y, pb.y) << id;
    }
    EXPECT_NE(timeseriesCsv(*a), timeseriesCsv(*c)) << items;
  }
}

TEST(Events, DifferentSeedsDrawDifferentRobotsToRemove) {
  std::set<std::vector<long>> draws;
  for (const char* seed : {"1", "2", "3", "4", "5"}) {
    auto simulation = create(prepareText(withEvents(kArena, "  - {at: 1, remove: 3}\n"),
                                         {{"seed", seed}, {"steps", "6"}}));
    ASSERT_TRUE(simulation);
    stepTo(*simulation, 6);
    const auto removed = withPresence(*simulation, Presence::removed);
    EXPECT_EQ(removed.size(), 3u) << seed;
    draws.insert(removed);
  }
  // C(10, 3) = 120 possible draws: five seeds agreeing on all would be a
  // draw that ignores the seed.
  EXPECT_GE(draws.size(), 4u);
}

TEST(Events, AnEventAtTimeZeroFiresBeforeTheFirstStep) {
  auto simulation = create(prepareText(withEvents(kArena, "  - {at: 0, remove: [0, 1, 2, 3]}\n")));
  ASSERT_TRUE(simulation);
  simulation->step();
  EXPECT_EQ(robotsIn(simulation->metrics().timeseries().front()), 6);
  // It changes the population from the start: no second segment.
  const std::string json = metricsJson(*simulation);
  EXPECT_NE(json.find("\"convergence\": [{\"from\": 0, \"time\": null}]"), std::string::npos)
      << json;
}

TEST(Events, AnEventTheLoaderAcceptsTakesEffect) {
  for (const char* at : {"39.9", "39.95", "40"}) {
    scenario::LoadOptions options;
    options.catalogue = &testing::testCatalogue();
    auto definition = scenario::loadScenarioText(
        withEvents(kArena, std::string("  - {at: ") + at + ", remove: 3}\n"),
        SWARMSIM_TEST_DATA "/simulation/inline.yaml", options);
    if (!definition) continue;  // refused: fine too
    auto prepared = prepare(std::move(*definition), testing::testCatalogue());
    ASSERT_TRUE(prepared.ok()) << formatAll(prepared.errors());
    const auto run = runToEnd(*prepared);
    ASSERT_TRUE(run);
    EXPECT_EQ(run->workingRobots(), 7) << "at " << at << " s";
  }
}

}  // namespace
}  // namespace swarmsim::simulation
