// The shipped E1 scenarios: short smoke runs and reproducibility.
#include <gtest/gtest.h>

#include "simulation/outputs.h"
#include "simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

using testing::e1;
using testing::prepareFile;
using testing::runToEnd;

// 3,000 steps = 10 simulated minutes: enough for hand-overs and deliveries.
constexpr long kSmokeSteps = 3000;

class E1Smoke : public ::testing::TestWithParam<const char*> {};

TEST_P(E1Smoke, PartitionedRobotsHandOverAndDeliverPrey) {
  const auto run = runToEnd(prepareFile(e1(GetParam()), {{"robots", "10"}}, 1, kSmokeSteps));
  ASSERT_TRUE(run);
  const Metrics& m = run->metrics();
  EXPECT_GT(m.preyDelivered(), 0);
  EXPECT_GT(m.preyPassed(), 0);
  EXPECT_GT(m.interferenceSteps(), 0);
  EXPECT_GT(m.partitionSteps(), 0);
}

TEST_P(E1Smoke, NonPartitionedRobotsDeliverWithoutHandOvers) {
  const auto run = runToEnd(prepareFile(
      e1(GetParam()), {{"robots", "10"}, {"strategy", "non_partitioned"}}, 1, kSmokeSteps));
  ASSERT_TRUE(run);
  const Metrics& m = run->metrics();
  EXPECT_GT(m.preyDelivered(), 0);
  EXPECT_EQ(m.preyPassed(), 0);
  EXPECT_EQ(m.partitionSteps(), 0);
}

INSTANTIATE_TEST_SUITE_P(BothArenas, E1Smoke, ::testing::Values("narrow_nest", "wide_nest"));

TEST(SigmoidSwitching, WaitingRobotsMoveToTheOtherSubtaskAndPreyStillFlows) {
  // All start as harvesters; with t_s = 100 steps, a = 10, c = 3 a waiting
  // robot switches after about 130 steps (26 s), so storers appear.
  auto prepared = prepareFile(e1("narrow_nest"), {{"robots", "10"}}, 4, kSmokeSteps);
  ASSERT_TRUE(prepared);
  auto definition = prepared->definition;
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"switching", "sigmoid"}, {"a", "10"}, {"c", "3"}, {"onset", "fixed"}, {"onset_steps", "100"}}) {
    definition.groups[0].controller.params.push_back({key, value});
    definition.groups[0].controller.params_where.emplace_back();
  }
  auto sigmoid = prepare(std::move(definition));
  ASSERT_TRUE(sigmoid.ok()) << formatAll(sigmoid.errors());
  const auto run = runToEnd(*sigmoid);
  ASSERT_TRUE(run);
  const Metrics& m = run->metrics();
  const auto& names = m.subtasks();
  const auto store = std::find(names.begin(), names.end(), "store") - names.begin();
  ASSERT_LT(store, static_cast<long>(names.size())) << "nobody ever stored";
  long most_storers = 0;
  for (const auto& row : m.timeseries())
    if (store < static_cast<long>(row.robots_per_subtask.size()))
      most_storers = std::max(most_storers, row.robots_per_subtask[store]);
  EXPECT_GT(most_storers, 0);
  EXPECT_LT(most_storers, 10);
  EXPECT_GT(m.preyPassed(), 0);
  EXPECT_GT(m.preyDelivered(), 0);
}

TEST(LevelsOfDetail, KinematicAndDynamicRobotsForageAlike) {
  auto delivered = [](const char* lod) {
    const auto run = runToEnd(prepareFile(
        e1("wide_nest"), {{"robots", "8"}, {"level_of_detail", lod}}, 4, 2500));
    return run->metrics().preyDelivered();
  };
  const long kinematic = delivered("kinematic"), dynamic = delivered("dynamic");
  EXPECT_GT(kinematic, 15);
  EXPECT_NEAR(static_cast<double>(dynamic), static_cast<double>(kinematic), 0.25 * kinematic);
}

TEST(Determinism, SameSeedGivesIdenticalResultsAndAnotherSeedDoesNot) {
  auto once = [](std::uint64_t seed) {
    const auto run = runToEnd(prepareFile(e1("narrow_nest"), {{"robots", "20"}}, seed, 1500));
    return metricsJson(*run) + timeseriesCsv(*run);
  };
  const std::string first = once(3);
  EXPECT_EQ(first, once(3));
  EXPECT_NE(first, once(4));
}

TEST(Determinism, DynamicLevelOfDetailIsReproducibleToo) {
  auto once = [] {
    const auto run = runToEnd(prepareFile(
        e1("wide_nest"), {{"robots", "5"}, {"level_of_detail", "dynamic"}}, 2, 100));
    std::string poses;
    for (const auto& r : run->robots()) {
      const auto p = run->world().pose(r.body);
      poses += std::to_string(p.x) + "," + std::to_string(p.y) + ";";
    }
    return metricsJson(*run) + poses;
  };
  EXPECT_EQ(once(), once());
}

}  // namespace
}  // namespace swarmsim::simulation
