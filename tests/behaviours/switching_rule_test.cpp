#include "behaviours/switching_rule.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsim::behaviours {
namespace {

TEST(DeterministicThreshold, SwitchesOnlyOnceTheWaitExceedsTheta) {
  DeterministicThreshold rule(5);
  EXPECT_FALSE(rule.shouldSwitch(0, 0));
  EXPECT_FALSE(rule.shouldSwitch(5, 0));
  EXPECT_TRUE(rule.shouldSwitch(6, 1));
}

TEST(DeterministicThreshold, ZeroThetaSwitchesOnTheFirstWaitingStep) {
  DeterministicThreshold rule(0);
  EXPECT_FALSE(rule.shouldSwitch(0, 0));
  EXPECT_TRUE(rule.shouldSwitch(1, 0));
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

TEST(SigmoidThreshold, ProbabilityAtKnownPoints) {
  // t_s = 100, a = 20, c = 8 (docs/controllers.md): p(t_s) = 1 / (1 + e^8),
  // p(t_s + a c) = 1/2, rising towards 1.
  EXPECT_NEAR(SigmoidThreshold::probability(100, 100, 20, 8), 1 / (1 + std::exp(8.0)), 1e-15);
  EXPECT_DOUBLE_EQ(SigmoidThreshold::probability(260, 100, 20, 8), 0.5);
  EXPECT_LT(SigmoidThreshold::probability(50, 100, 20, 8), 1e-4);
  EXPECT_GT(SigmoidThreshold::probability(600, 100, 20, 8), 0.999);
  EXPECT_LT(SigmoidThreshold::probability(200, 100, 20, 8),
            SigmoidThreshold::probability(201, 100, 20, 8));
}

TEST(SigmoidThreshold, SwitchesAboutAsOftenAsItsProbability) {
  RandomStream random(5);
  SigmoidThreshold rule({20, 0, Onset::fixed, 100, 10, 1}, random);
  int switches = 0;
  for (int i = 0; i < 20000; ++i) switches += rule.shouldSwitch(100, 0);  // p = 1/2
  EXPECT_NEAR(switches / 20000.0, 0.5, 0.02);
}

TEST(SigmoidThreshold, OwnAverageOnsetFollowsTheWaitsExperienced) {
  RandomStream random(1);
  SigmoidThreshold rule({10, 5, Onset::own_average, 100, 4, 1}, random);
  EXPECT_DOUBLE_EQ(rule.onset(0), 100);
  rule.waitEnded(20, 0);  // 100 + (20 - 100) / 4
  EXPECT_DOUBLE_EQ(rule.onset(0), 80);
  rule.waitEnded(80, 1);  // both subtasks count
  EXPECT_DOUBLE_EQ(rule.onset(1), 80);
  rule.waitEnded(0, 1);  // says nothing
  EXPECT_DOUBLE_EQ(rule.onset(1), 80);
}

TEST(SigmoidThreshold, RatioRuleSwitchesSoonerInTheSubtaskThatWaitsMore) {
  RandomStream random(1);
  SigmoidThreshold rule({10, 5, Onset::ratio, 100, 2, 1}, random);
  // Harvesters (0) have waited long, storers (1) little.
  for (int i = 0; i < 10; ++i) {
    rule.waitEnded(300, 0);
    rule.waitEnded(20, 1);
  }
  EXPECT_LT(rule.onset(0), rule.onset(1));
  EXPECT_GT(SigmoidThreshold::probability(150, rule.onset(0), 10, 5),
            SigmoidThreshold::probability(150, rule.onset(1), 10, 5));
  // k = 1: the onset is the other subtask's average wait.
  EXPECT_NEAR(rule.onset(0), 20, 1);
  EXPECT_NEAR(rule.onset(1), 300, 1);
}

}  // namespace
}  // namespace swarmsim::behaviours
