// Metrics on tiny hand-built scenarios whose outcome is known.
#include <gtest/gtest.h>

#include "simulation/outputs.h"
#include "simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

using testing::kCorridor;
using testing::prepareText;
using testing::runToEnd;

TEST(Metrics, TwoCouriersDeliverTwoPrey) {
  const auto run = runToEnd(prepareText(kCorridor));
  ASSERT_TRUE(run);
  const Metrics& m = run->metrics();
  EXPECT_EQ(m.preyDelivered(), 2);
  EXPECT_EQ(m.partitionSteps(), 0);
  ASSERT_EQ(m.subtasks(), std::vector<std::string>{"homing"});
  ASSERT_EQ(m.timeseries().size(), 300u);
  EXPECT_EQ(m.timeseries().front().robots_per_subtask[0], 2);
  EXPECT_EQ(m.timeseries().front().carrying, 2);  // both picked up in the source
  EXPECT_EQ(m.timeseries().back().carrying, 0);
  EXPECT_EQ(m.timeseries().back().delivered, 2);
}

TEST(Metrics, NothingIsDeliveredBeforeTheCouriersCanReachTheNest) {
  // 1.4 m at 0.1 m/s needs at least 14 s = 70 steps.
  const auto run = runToEnd(prepareText(kCorridor, {{"steps", "60"}}));
  ASSERT_TRUE(run);
  EXPECT_EQ(run->metrics().preyDelivered(), 0);
}

TEST(Metrics, JsonHasEveryRequiredKey) {
  const auto run = runToEnd(prepareText(kCorridor, {{"steps", "20"}}));
  ASSERT_TRUE(run);
  const std::string json = metricsJson(*run);
  for (const char* key : {"\"prey_delivered\"", "\"individual_efficiency\"",
                          "\"interference_steps\"", "\"partition_steps\"", "\"strategy_cost\"",
                          "\"robots\": 2", "\"seed\": 5", "\"scenario_hash\"",
                          "\"swarmsim_version\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(timeseriesCsv(*run).rfind("step,time,homing,carrying,delivered,finished_homing\n1,0.2", 0), 0u);
}

TEST(Prepare, DynamicRobotsRefuseLongPhysicsSubsteps) {
  std::string coarse = kCorridor;
  coarse.replace(coarse.find("arena:"), 6, "physics: {control_step: 0.2, substeps: 1}\narena:");
  coarse.replace(coarse.find("controller:"), 11, "level_of_detail: dynamic\n    controller:");
  scenario::LoadOptions options;
  options.catalogue = &testing::testCatalogue();
  auto definition = scenario::loadScenarioText(coarse, "coarse.yaml", options);
  ASSERT_TRUE(definition.ok()) << formatAll(definition.errors());
  const auto prepared = prepare(std::move(*definition), testing::testCatalogue());
  ASSERT_FALSE(prepared.ok());
  EXPECT_NE(prepared.errors()[0].message.find("sub-steps of 0.2 s are too long"), std::string::npos)
      << formatAll(prepared.errors());
}

TEST(Placement, ARegionTooSmallForTheRobotsIsAnError) {
  std::string crowded = kCorridor;
  crowded.replace(crowded.find("count: 2"), 8, "count: 40");
  auto simulation = Simulation::create(prepareText(crowded));
  ASSERT_FALSE(simulation.ok());
  EXPECT_NE(simulation.errors()[0].message.find("cannot place robot"), std::string::npos);
}

}  // namespace
}  // namespace swarmsim::simulation
