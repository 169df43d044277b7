// Tier 1: the flow balance on the E2 arenas, against cycles worked out by
// hand from the zones of scenarios/abstract (../shared/spec/experiments.md).
#include "model/flow_model.h"

#include <gtest/gtest.h>

#include "model/e2_scenarios.h"

namespace swarmsim::model {
namespace {

using testing::e2;
using testing::setControllerParam;

TEST(FlowModel, SymmetricArenaBalancesAtEqualNumbers) {
  const auto p = predictFlow(e2("symmetric"));
  ASSERT_TRUE(p.ok()) << formatAll(p.errors());
  // Source edge 0.5 m, zone 2 to 3 m, nest edge 4.5 m; offering and seeking
  // at 0.05 m/s both cover half the zone: they meet at 2.5 m after 10 s.
  EXPECT_DOUBLE_EQ(p->meeting_point, 2.5);
  EXPECT_DOUBLE_EQ(p->harvest_leg, 2.0);
  EXPECT_DOUBLE_EQ(p->store_leg, 2.0);
  EXPECT_DOUBLE_EQ(p->offer_time, 10);
  EXPECT_DOUBLE_EQ(p->seek_time, 10);
  // T_h = 2.0 / 0.1 + 1.5 / 0.1 + 10 = 45 s, T_s the same mirrored.
  EXPECT_NEAR(p->harvest_cycle, 45, 1e-12);
  EXPECT_NEAR(p->store_cycle, 45, 1e-12);
  EXPECT_NEAR(p->ratio, 1.0, 1e-12);
  EXPECT_NEAR(p->storers, 5.0, 1e-12);
  // 10 robots, 90 s per prey and robot pair: 1/9 prey a second, 400 an hour.
  EXPECT_NEAR(p->delivery_rate, 1.0 / 9, 1e-12);
  EXPECT_NEAR(p->prey_per_run, 400, 1e-9);
}

TEST(FlowModel, AsymmetricArenaNeedsFewerStorers) {
  const auto p = predictFlow(e2("asymmetric", {{"robots", "20"}}));
  ASSERT_TRUE(p.ok()) << formatAll(p.errors());
  // Zone 2.83 to 3.83 m: they meet at 3.33 m.
  // T_h = 2.83 / 0.1 + 2.33 / 0.1 + 10 = 61.6 s; T_s = 1.17 / 0.1 + 0.67 / 0.1 + 10 = 28.4 s.
  EXPECT_NEAR(p->meeting_point, 3.33, 1e-12);
  EXPECT_NEAR(p->harvest_cycle, 61.6, 1e-12);
  EXPECT_NEAR(p->store_cycle, 28.4, 1e-12);
  EXPECT_NEAR(p->ratio, 28.4 / 61.6, 1e-12);  // 0.461
  EXPECT_NEAR(p->storers, 20 * 28.4 / 90, 1e-12);
  EXPECT_NEAR(p->storers + p->harvesters, 20, 1e-12);
  EXPECT_NEAR(p->delivery_rate, 20.0 / 90, 1e-12);
}

TEST(FlowModel, HarvestersThatDoNotCreepMeetStorersAtTheZonesEdge) {
  // offer_speed 0, as in E1: storers come all the way, 1 m in 20 s.
  auto s = e2("symmetric");
  setControllerParam(s, "offer_speed", "0");
  const auto p = predictFlow(s);
  ASSERT_TRUE(p.ok()) << formatAll(p.errors());
  EXPECT_DOUBLE_EQ(p->meeting_point, 2.0);
  EXPECT_DOUBLE_EQ(p->offer_time, 0);
  EXPECT_NEAR(p->seek_time, 20, 1e-12);
  EXPECT_NEAR(p->harvest_cycle, 30, 1e-12);  // 1.5 m there and back
  EXPECT_NEAR(p->store_cycle, 60, 1e-12);    // 2.5 m + 1.5 m at 0.1 m/s, 20 s seeking
  EXPECT_NEAR(p->ratio, 2, 1e-12);
}

TEST(FlowModel, ReadsSpeedsThroughTheControllersSchema) {
  auto s = e2("symmetric");
  setControllerParam(s, "speed", "0.05");
  const auto p = predictFlow(s);
  ASSERT_TRUE(p.ok()) << formatAll(p.errors());
  EXPECT_NEAR(p->harvest_cycle, 80, 1e-12);  // 3.5 m at 0.05 m/s, 10 s in the zone
  setControllerParam(s, "speed", "fast");
  EXPECT_FALSE(predictFlow(s).ok());
}

TEST(FlowModel, NeedsTheThreeZones) {
  auto s = e2("symmetric");
  s.world.zones.pop_back();  // the nest
  const auto p = predictFlow(s);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(formatAll(p.errors()).find("needs a source, an exchange zone and a nest"),
            std::string::npos);
}

TEST(FlowModel, NeedsHarvesterStorerRobots) {
  auto s = e2("symmetric");
  s.groups[0].controller.name = "wanderer";
  const auto p = predictFlow(s);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(formatAll(p.errors()).find("describes harvester_storer robots, not wanderer"),
            std::string::npos);
}

}  // namespace
}  // namespace swarmsim::model
