// Tier 1: the flow balance on the E2 arenas, against distances worked out by
// hand from ../shared/spec/experiments.md.
#include "model/flow_model.h"

#include <gtest/gtest.h>

#include "scenario/scenario_loader.h"

namespace swarmsim::model {
namespace {

scenario::ScenarioDefinition e2(const std::string& arena, const std::string& robots = "10") {
  scenario::LoadOptions options;
  options.parameters = {{"robots", robots}};
  auto s = scenario::loadScenario(SWARMSIM_SOURCE_DIR "/scenarios/abstract/" + arena + ".yaml", options);
  EXPECT_TRUE(s.ok()) << formatAll(s.errors());
  return s.value();
}

TEST(FlowModel, SymmetricArenaBalancesAtEqualNumbers) {
  const auto p = predictFlow(e2("symmetric"));
  ASSERT_TRUE(p.ok());
  // Source edge 0.5 m, exchange middle 2.5 m, nest edge 4.5 m.
  EXPECT_DOUBLE_EQ(p->harvest_leg, 2.0);
  EXPECT_DOUBLE_EQ(p->store_leg, 2.0);
  EXPECT_DOUBLE_EQ(p->ratio, 1.0);
  EXPECT_DOUBLE_EQ(p->storers, 5.0);
  // 10 robots, 40 s + 40 s round trips: 1/8 prey a second, 450 an hour.
  EXPECT_DOUBLE_EQ(p->delivery_rate, 0.125);
  EXPECT_NEAR(p->prey_per_run, 450, 1e-9);
}

TEST(FlowModel, AsymmetricArenaNeedsFewerStorers) {
  const auto p = predictFlow(e2("asymmetric", "20"));
  ASSERT_TRUE(p.ok());
  // Exchange middle 3.33 m: legs 2.83 m and 1.17 m.
  EXPECT_NEAR(p->ratio, 1.17 / 2.83, 1e-12);
  EXPECT_NEAR(p->storers + p->harvesters, 20, 1e-12);
  EXPECT_NEAR(p->storers / p->harvesters, p->ratio, 1e-12);
}

TEST(FlowModel, NeedsTheThreeZones) {
  auto s = e2("symmetric");
  s.world.zones.pop_back();  // the nest
  const auto p = predictFlow(s);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(formatAll(p.errors()).find("needs a source, an exchange and a nest"), std::string::npos);
}

}  // namespace
}  // namespace swarmsim::model
