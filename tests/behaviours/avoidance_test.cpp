#include "behaviours/avoidance.h"

#include <gtest/gtest.h>

#include "behaviours/senses.h"

namespace swarmsim::behaviours {
namespace {

using testing::kPi;
using testing::Senses;

constexpr double kThreshold = 0.1;
constexpr double kGoal = 0.4;

class AvoidanceTest : public ::testing::Test {
 protected:
  double steer(const Senses& s, std::optional<Sector> ignored = std::nullopt) {
    return avoidance_.bearing(kGoal, s.proximity, ignored);
  }
  RandomStream random_{5};
  Avoidance avoidance_{kThreshold, random_};
};

TEST_F(AvoidanceTest, ClearWayKeepsTheGoal) {
  EXPECT_DOUBLE_EQ(steer(Senses()), kGoal);
  EXPECT_DOUBLE_EQ(steer(Senses().obstacleAt(kPi / 4, 0.05)), kGoal) << "below the threshold";
}

TEST_F(AvoidanceTest, ObstaclesBesideOrBehindDoNotSteer) {
  EXPECT_DOUBLE_EQ(steer(Senses().obstacleAt(kPi, 0.9).obstacleAt(kPi / 2, 0.9)), kGoal);
  EXPECT_DOUBLE_EQ(steer(Senses().obstacleAt(-kPi / 4, 0.9)), kGoal);
}

TEST_F(AvoidanceTest, TurnsRightAwayFromAnObstacleOnTheLeft) {
  EXPECT_DOUBLE_EQ(steer(Senses().obstacleAt(kPi / 8, 0.8)), -kPi / 2);
}

TEST_F(AvoidanceTest, TurnsLeftAwayFromAnObstacleOnTheRight) {
  EXPECT_DOUBLE_EQ(steer(Senses().obstacleAt(-kPi / 8, 0.8)), kPi / 2);
}

TEST_F(AvoidanceTest, KeepsTurningTheSameWayInACorner) {
  const double first = steer(Senses().obstacleAt(kPi / 8, 0.8));
  EXPECT_DOUBLE_EQ(steer(Senses().obstacleAt(-kPi / 8, 0.9).obstacleAt(kPi / 8, 0.3)), first);
}

TEST_F(AvoidanceTest, DrivesStraightForAWhileOnceClear) {
  steer(Senses().obstacleAt(0, 0.8));
  long straight = 0;
  while (steer(Senses()) == 0) ++straight;
  EXPECT_GE(straight, 2);
  EXPECT_LE(straight, 6);
  EXPECT_DOUBLE_EQ(steer(Senses()), kGoal);
}

TEST_F(AvoidanceTest, DeadAheadTurnsEitherWay) {
  bool left = false, right = false;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RandomStream random(seed);
    Avoidance avoidance(kThreshold, random);
    const double b = avoidance.bearing(kGoal, Senses().obstacleAt(0, 0.8).proximity, std::nullopt);
    left |= b == kPi / 2;
    right |= b == -kPi / 2;
  }
  EXPECT_TRUE(left && right);
}

TEST_F(AvoidanceTest, IgnoredSectorIsNoObstacle) {
  const Senses partner_ahead = Senses().obstacleAt(0, 0.9).obstacleAt(kPi / 8, 0.5);
  EXPECT_DOUBLE_EQ(steer(partner_ahead, Sector{0, kPi / 4}), kGoal);
  const Senses partner_and_wall = Senses().obstacleAt(0.5, 0.9).obstacleAt(-kPi / 8, 0.5);
  EXPECT_DOUBLE_EQ(steer(partner_and_wall, Sector{0.5, kPi / 4}), kPi / 2);
}

}  // namespace
}  // namespace swarmsim::behaviours
