#include "behaviours/steering.h"

#include <gtest/gtest.h>

#include "behaviours/senses.h"

namespace swarmsim::behaviours {
namespace {

using testing::kPi;
using testing::Senses;

TEST(WheelsToward, StraightAheadDrivesBothWheelsAtSpeed) {
  const WheelSpeeds w = wheelsToward(0, 0.1);
  EXPECT_DOUBLE_EQ(w.left, 0.1);
  EXPECT_DOUBLE_EQ(w.right, 0.1);
}

TEST(WheelsToward, TurnsTowardsTheBearing) {
  const WheelSpeeds left = wheelsToward(0.3, 0.1);
  EXPECT_GT(left.right, left.left);
  EXPECT_GT(left.left, 0);
  const WheelSpeeds right = wheelsToward(-0.3, 0.1);
  EXPECT_GT(right.left, right.right);
}

TEST(WheelsToward, TurnsOnTheSpotForABearingBehind) {
  const WheelSpeeds w = wheelsToward(2.5, 0.1);
  EXPECT_DOUBLE_EQ(w.left, -0.1);
  EXPECT_DOUBLE_EQ(w.right, 0.1);
  const WheelSpeeds wrapped = wheelsToward(2.5 - 2 * kPi, 0.1);
  EXPECT_DOUBLE_EQ(wrapped.left, -0.1);
}

TEST(LightBearing, PointsAtTheLight) {
  EXPECT_NEAR(*lightBearing(Senses().lightAt(1.0).light), 1.0, 1e-9);
  EXPECT_NEAR(*lightBearing(Senses().lightAt(-2.0).light), -2.0, 1e-9);
  EXPECT_FALSE(lightBearing(Senses().light));
}

TEST(PerceivesObstacle, OnlyAboveTheThreshold) {
  EXPECT_FALSE(perceivesObstacle(Senses().obstacleAt(kPi / 4, 0.05).proximity, 0.1));
  EXPECT_TRUE(perceivesObstacle(Senses().obstacleAt(-3 * kPi / 4, 0.2).proximity, 0.1));
}

}  // namespace
}  // namespace swarmsim::behaviours
