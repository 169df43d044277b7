// The physics watchdog: which positions mean the simulation broke.
#include "simulation/watchdog.h"

#include <gtest/gtest.h>

#include <limits>

#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

const world::Box2 kArena{{0, 0}, {5, 2}};

TEST(Watchdog, BodiesInAndNearTheArenaAreFine) {
  EXPECT_FALSE(outOfWorld({2.5, 1, 0.05}, kArena));
  // A robot pressed against a wall, or tipped over its edge, is still physics.
  EXPECT_FALSE(outOfWorld({5.2, -0.3, 0.4}, kArena));
}

TEST(Watchdog, ANotANumberOrARunawayIsReported) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto not_a_number = outOfWorld({1, nan, 0}, kArena);
  ASSERT_TRUE(not_a_number);
  EXPECT_NE(not_a_number->find("not a number"), std::string::npos) << *not_a_number;
  EXPECT_TRUE(outOfWorld({inf, 1, 0}, kArena));
  const auto far = outOfWorld({7.5, 1, 0}, kArena);
  ASSERT_TRUE(far);
  EXPECT_NE(far->find("(7.5, 1, 0) m"), std::string::npos) << *far;
  EXPECT_TRUE(outOfWorld({2, 1, -1.5}, kArena));  // through the floor
  EXPECT_TRUE(outOfWorld({2, 1, 3}, kArena));     // launched
}

TEST(Watchdog, AHealthyDynamicRunNeverTripsIt) {
  const auto run = testing::runToEnd(testing::prepareFile(
      testing::e1("narrow_nest"), {{"robots", "10"}, {"level_of_detail", "dynamic"}}, 1, 300));
  ASSERT_TRUE(run);
  EXPECT_FALSE(run->failure());
  EXPECT_EQ(run->stepsDone(), 300);
}

}  // namespace
}  // namespace swarmsim::simulation
