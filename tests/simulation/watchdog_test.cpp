// The physics watchdog: which positions mean the simulation broke, and what
// it does about a robot the physics lost, as the scenario chooses.
#include "simulation/watchdog.h"

#include <gtest/gtest.h>

#include <limits>

#include "simulation/outputs.h"
#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

const world::Box2 kArena{{0, 0}, {5, 2}};
const world::CeilingDefinition kOpen;  // no ceiling
const world::CeilingDefinition kCeiling{.present = true, .height = 3, .ferromagnetic = {}};

TEST(Watchdog, BodiesInAndNearTheArenaAreFine) {
  EXPECT_FALSE(outOfWorld({2.5, 1, 0.05}, kArena, kOpen));
  // A robot pressed against a wall, or tipped over its edge, is still physics.
  EXPECT_FALSE(outOfWorld({5.2, -0.3, 0.4}, kArena, kOpen));
}

TEST(Watchdog, ANotANumberOrARunawayIsReported) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto not_a_number = outOfWorld({1, nan, 0}, kArena, kOpen);
  ASSERT_TRUE(not_a_number);
  EXPECT_NE(not_a_number->find("not a number"), std::string::npos) << *not_a_number;
  EXPECT_TRUE(outOfWorld({inf, 1, 0}, kArena, kOpen));
  const auto far = outOfWorld({7.5, 1, 0}, kArena, kOpen);
  ASSERT_TRUE(far);
  EXPECT_NE(far->find("(7.5, 1, 0) m"), std::string::npos) << *far;
  EXPECT_TRUE(outOfWorld({2, 1, -1.5}, kArena, kOpen));   // through the floor
  EXPECT_TRUE(outOfWorld({2, 1, -1.5}, kArena, kCeiling));
  EXPECT_TRUE(outOfWorld({2, 1, 25}, kArena, kOpen));     // launched
}

// Flying bodies go up to the ceiling, or into the open sky without one.
TEST(Watchdog, TheTopIsAMetreAboveTheCeilingOrTheOpenSky) {
  EXPECT_FALSE(outOfWorld({2, 1, 2}, kArena, kCeiling));
  EXPECT_FALSE(outOfWorld({2, 1, 3.9}, kArena, kCeiling));
  const auto above = outOfWorld({2, 1, 4.5}, kArena, kCeiling);
  ASSERT_TRUE(above);
  EXPECT_NE(above->find("(2, 1, 4.5) m"), std::string::npos) << *above;
  EXPECT_FALSE(outOfWorld({2, 1, 5}, kArena, kOpen));
  EXPECT_FALSE(outOfWorld({2, 1, kOpenSky - 0.1}, kArena, kOpen));
  EXPECT_TRUE(outOfWorld({2, 1, kOpenSky + 0.1}, kArena, kOpen));
}

TEST(Watchdog, AHealthyDynamicRunNeverTripsIt) {
  const auto run = testing::runToEnd(testing::prepareFile(
      testing::e1("narrow_nest"), {{"robots", "10"}, {"level_of_detail", "dynamic"}}, 1, 300));
  ASSERT_TRUE(run);
  EXPECT_FALSE(run->failure());
  EXPECT_EQ(run->stepsDone(), 300);
  EXPECT_TRUE(run->metrics().physicsFaults().empty());
}

// tests/data/simulation/unstable.yaml: robot 1 is pushed at 2 s (before
// control step 10) at hundreds of metres a second.
std::shared_ptr<const PreparedScenario> unstable(const std::string& on_fault) {
  return testing::prepareFile(SWARMSIM_TEST_DATA "/simulation/unstable.yaml",
                              {{"on_fault", on_fault}}, 1, 50);
}

TEST(Watchdog, ARobotGivenAnAbsurdImpulseStopsTheRunWithItsIdTimeAndCause) {
  const auto run = testing::runToEnd(unstable("stop"));
  ASSERT_TRUE(run);
  ASSERT_TRUE(run->failure());
  EXPECT_EQ(run->stepsDone(), 11);  // caught after the step it was pushed in
  const std::string message = run->failure()->format();
  EXPECT_NE(message.find("unstable.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("robot 1 of group 'footbots' at 2.2 s (control step 11): its body moves at"),
            std::string::npos)
      << message;
  ASSERT_EQ(run->metrics().physicsFaults().size(), 1u);
}

TEST(Watchdog, OrTakesThatRobotOutOfTheWorldAndRecordsIt) {
  const auto run = testing::runToEnd(unstable("remove"));
  ASSERT_TRUE(run);
  EXPECT_FALSE(run->failure());
  EXPECT_EQ(run->stepsDone(), 50);
  const auto& faults = run->metrics().physicsFaults();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].robot, 1);
  EXPECT_EQ(faults[0].step, 11);
  EXPECT_EQ(faults[0].group, "footbots");
  EXPECT_NE(faults[0].cause.find("m/s"), std::string::npos) << faults[0].cause;
  EXPECT_EQ(run->robots()[1].presence, Presence::removed);
  EXPECT_TRUE(run->world().removed(run->robots()[1].body));
  EXPECT_EQ(run->metrics().ledger().records()[1].fate, RobotFate::faulted);
  // The others go on working, where they were: nothing hit them.
  EXPECT_EQ(run->workingRobots(), 3);
  for (long id : {0, 2, 3}) {
    const world::Vec3 at = run->world().position(run->robots()[id].body);
    EXPECT_LT(at.x(), 5.0);
    EXPECT_GT(at.x(), 0.0);
  }
  const std::string metrics = metricsJson(*run);
  EXPECT_NE(metrics.find("\"physics_faults\": 1,"), std::string::npos) << metrics;
}

// A push below the watchdog's limits is physics like any other: the robot
// slides, and the run goes on.
TEST(Watchdog, AGentlePushIsNoFault) {
  auto text = std::string("name: pushed\nseed: 1\ncontrol_steps: 50\n") +
              "physics: {control_step: 0.2}\narena: {rectangle: [5, 2]}\n"
              "robots:\n  - {group: footbots, model: footbot_study, count: 1, heading: 0,\n"
              "     placement: {stripe: [2, 2.01]}, level_of_detail: dynamic,\n"
              "     controller: {name: homing, params: {speed: 0}}}\n"
              "events:\n  - {at: 1, push: [0], impulse: [0, 0.5, 0]}\n";
  const auto run = testing::runToEnd(testing::prepareText(text));
  ASSERT_TRUE(run);
  EXPECT_FALSE(run->failure());
  EXPECT_TRUE(run->metrics().physicsFaults().empty());
  EXPECT_GT(run->world().position(run->robots()[0].body).y() - run->world().startPose(0).y, 0.01);
}

}  // namespace
}  // namespace swarmsim::simulation
