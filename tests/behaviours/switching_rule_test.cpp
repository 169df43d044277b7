#include "behaviours/switching_rule.h"

#include <gtest/gtest.h>

namespace swarmsim::behaviours {
namespace {

TEST(DeterministicThreshold, SwitchesOnlyOnceTheWaitExceedsTheta) {
  DeterministicThreshold rule(5);
  EXPECT_FALSE(rule.shouldSwitch(0));
  EXPECT_FALSE(rule.shouldSwitch(5));
  EXPECT_TRUE(rule.shouldSwitch(6));
}

TEST(DeterministicThreshold, ZeroThetaSwitchesOnTheFirstWaitingStep) {
  DeterministicThreshold rule(0);
  EXPECT_FALSE(rule.shouldSwitch(0));
  EXPECT_TRUE(rule.shouldSwitch(1));
}

TEST(DeterministicThreshold, DrawnThetaStaysWithinBoundsAndCoversThem) {
  RandomStream random(3);
  long lowest = 10, highest = 0;
  for (int i = 0; i < 2000; ++i) {
    const long theta = DeterministicThreshold::drawn(10, random).theta();
    lowest = std::min(lowest, theta);
    highest = std::max(highest, theta);
  }
  EXPECT_EQ(lowest, 0);
  EXPECT_EQ(highest, 10);
}

TEST(DeterministicThreshold, DrawIsReproducibleFromTheSeed) {
  RandomStream a(99), b(99);
  EXPECT_EQ(DeterministicThreshold::drawn(1000, a).theta(),
            DeterministicThreshold::drawn(1000, b).theta());
}

TEST(DeterministicThreshold, ZeroBoundAlwaysDrawsZero) {
  RandomStream random(1);
  EXPECT_EQ(DeterministicThreshold::drawn(0, random).theta(), 0);
}

}  // namespace
}  // namespace swarmsim::behaviours
