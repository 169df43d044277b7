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
