#include "behaviours/switching_rule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

// --- ReinforcedThreshold (E4).

ReinforcedParams reinforced(double response_steps = 25) {
  ReinforcedParams p;
  p.response_steps = response_steps;
  return p;
}

// Waiting steps in `subtask` until the rule switches, at most `longest`.
long stepsToSwitch(ReinforcedThreshold& rule, int subtask, long longest) {
  long waited = 1;
  while (waited < longest && !rule.shouldSwitch(waited, subtask)) ++waited;
  return waited;
}

TEST(ReinforcedThreshold, ResponseAtKnownPoints) {
  EXPECT_DOUBLE_EQ(ReinforcedThreshold::response(1, 1), 0.5);
  EXPECT_DOUBLE_EQ(ReinforcedThreshold::response(3, 3), 0.5);
  EXPECT_DOUBLE_EQ(ReinforcedThreshold::response(2, 1), 0.8);
  EXPECT_DOUBLE_EQ(ReinforcedThreshold::response(1, 2), 0.2);
  EXPECT_DOUBLE_EQ(ReinforcedThreshold::response(0, 1), 0);
  EXPECT_DOUBLE_EQ(ReinforcedThreshold::response(0, 0), 0);
  EXPECT_DOUBLE_EQ(ReinforcedThreshold::response(0.5, 0), 1);
  EXPECT_GT(ReinforcedThreshold::response(100, 1), 0.9999);
}

TEST(ReinforcedThreshold, StimulusIsTheWaitOverTheOtherSubtasksAverageWait) {
  RandomStream random(1);
  ReinforcedParams p = reinforced(10);
  p.window = 2;
  ReinforcedThreshold rule(p, random);
  EXPECT_DOUBLE_EQ(rule.stimulus(50, 0), 0.5);  // averages start at onset_steps = 100
  rule.waitEnded(20, 1);                        // storers' average: 100 + (20 - 100) / 2
  EXPECT_DOUBLE_EQ(rule.averageWait(1), 60);
  EXPECT_DOUBLE_EQ(rule.stimulus(30, 0), 0.5);
  EXPECT_DOUBLE_EQ(rule.stimulus(30, 1), 0.3);  // the harvesters' average is still 100
  rule.waitEnded(0, 1);                         // says nothing
  EXPECT_DOUBLE_EQ(rule.averageWait(1), 60);
  // theta = 1: T = 1/2 at s = 1; per step 1 - exp(-T / response_steps).
  EXPECT_DOUBLE_EQ(rule.switchProbability(60, 0), -std::expm1(-0.05));
  EXPECT_DOUBLE_EQ(rule.switchProbability(120, 0), -std::expm1(-0.08));
  EXPECT_LT(rule.switchProbability(30, 0), rule.switchProbability(31, 0));
}

TEST(ReinforcedThreshold, SwitchesAboutAsOftenAsItsProbability) {
  RandomStream random(5);
  ReinforcedThreshold rule(reinforced(1), random);
  const double p = rule.switchProbability(100, 0);  // T = 1/2
  EXPECT_NEAR(p, 1 - std::exp(-0.5), 1e-12);
  int switches = 0;
  for (int i = 0; i < 20000; ++i) switches += rule.shouldSwitch(100, 0);
  EXPECT_NEAR(switches / 20000.0, p, 0.02);
}

TEST(ReinforcedThreshold, RateIsSaneAtControlSteps) {
  // Default parameters, a robot that has met the default average wait of
  // 100 steps: it does not switch at once, and seldom waits 5 times that.
  RandomStream random(8);
  ReinforcedThreshold rule(ReinforcedParams{}, random);
  EXPECT_LT(rule.switchProbability(1, 0), 1e-5);
  EXPECT_LT(rule.switchProbability(100, 0), 0.05);
  long total = 0, longest = 0;
  for (int i = 0; i < 2000; ++i) {
    const long steps = stepsToSwitch(rule, 0, 100'000);
    total += steps;
    longest = std::max(longest, steps);
  }
  EXPECT_GT(total / 2000.0, 50);
  EXPECT_LT(total / 2000.0, 150);
  EXPECT_LT(longest, 500);
}

TEST(ReinforcedThreshold, LearningLowersThePerformedTaskAndForgettingRaisesTheOther) {
  RandomStream random(1);
  ReinforcedParams p;
  p.xi = 0.1;
  p.phi = 0.05;
  p.theta_min = 0.5;
  p.theta_max = 2;
  ReinforcedThreshold rule(p, random);
  EXPECT_EQ(rule.thresholds(), (std::vector<double>{1, 1}));
  for (int i = 0; i < 10; ++i) rule.tick(0, 0.2);  // 2 s harvesting
  EXPECT_NEAR(rule.thresholds()[0], 0.8, 1e-12);
  EXPECT_NEAR(rule.thresholds()[1], 1.1, 1e-12);
  for (int i = 0; i < 1000; ++i) rule.tick(0, 0.2);
  EXPECT_EQ(rule.thresholds(), (std::vector<double>{0.5, 2})) << "clamped";
  rule.tick(1, 1);  // a second storing
  EXPECT_NEAR(rule.thresholds()[0], 0.55, 1e-12);
  EXPECT_NEAR(rule.thresholds()[1], 1.9, 1e-12);
  rule.unitDone(1);  // learning by time: units do not count
  EXPECT_NEAR(rule.thresholds()[1], 1.9, 1e-12);
}

TEST(ReinforcedThreshold, InitialThresholdsDrawnWithinTheSpreadAndClamped) {
  ReinforcedParams p;
  p.theta_initial = 2;
  p.theta_spread = 1;
  RandomStream random(11), again(11);
  double lowest = 10, highest = 0;
  for (int i = 0; i < 500; ++i)
    for (double theta : ReinforcedThreshold(p, random).thresholds()) {
      lowest = std::min(lowest, theta);
      highest = std::max(highest, theta);
    }
  EXPECT_GE(lowest, 1);
  EXPECT_LT(lowest, 1.05);
  EXPECT_LE(highest, 3);
  EXPECT_GT(highest, 2.95);
  const auto first = ReinforcedThreshold(p, again).thresholds();
  EXPECT_NE(first[0], first[1]) << "one draw per task";
  RandomStream same(11);
  EXPECT_EQ(ReinforcedThreshold(p, same).thresholds(), first) << "reproducible from the seed";
  p.theta_initial = 50;  // above theta_max = 10
  EXPECT_EQ(ReinforcedThreshold(p, random).thresholds(), (std::vector<double>{10, 10}));
}

TEST(ReinforcedThreshold, ARobotThatKeepsHarvestingBecomesLessLikelyToSwitch) {
  RandomStream fresh_stream(21), seasoned_stream(21);
  ReinforcedThreshold fresh(ReinforcedParams{}, fresh_stream);
  ReinforcedThreshold seasoned(ReinforcedParams{}, seasoned_stream);
  for (int i = 0; i < 3000; ++i) seasoned.tick(0, 0.2);  // 10 minutes harvesting
  EXPECT_GT(seasoned.thresholds()[1], fresh.thresholds()[1]);
  EXPECT_LT(seasoned.switchProbability(100, 0), fresh.switchProbability(100, 0));
  // Over the same draws, it waits longer before it gives harvesting up.
  long fresh_total = 0, seasoned_total = 0;
  for (int i = 0; i < 1000; ++i) {
    fresh_total += stepsToSwitch(fresh, 0, 100'000);
    seasoned_total += stepsToSwitch(seasoned, 0, 100'000);
  }
  EXPECT_GT(seasoned_total, 2 * fresh_total);
  // Its threshold for harvesting fell: as a storer it goes back sooner.
  EXPECT_GT(seasoned.switchProbability(100, 1), fresh.switchProbability(100, 1));
}

TEST(ReinforcedThreshold, SuccessLearningCountsUnitsNotTime) {
  RandomStream random(1);
  ReinforcedParams p;
  p.learning = Learning::success;
  p.xi_success = 0.25;
  p.phi_success = 0.1;
  ReinforcedThreshold rule(p, random);
  rule.tick(0, 1000);  // time in a task teaches nothing, nor makes the robot forget
  EXPECT_EQ(rule.thresholds(), (std::vector<double>{1, 1}));
  rule.unitDone(0);
  rule.unitDone(0);
  EXPECT_NEAR(rule.thresholds()[0], 0.5, 1e-12);
  EXPECT_NEAR(rule.thresholds()[1], 1.2, 1e-12);
  for (int i = 0; i < 10; ++i) rule.unitDone(0);
  EXPECT_NEAR(rule.thresholds()[0], p.theta_min, 1e-12) << "clamped";
  rule.unitDone(1);
  EXPECT_NEAR(rule.thresholds()[1], 1.95, 1e-12);
  EXPECT_NEAR(rule.thresholds()[0], p.theta_min + 0.1, 1e-12);
}

TEST(ReinforcedThreshold, ARobotSlowAtHarvestingTurnsToStoringWithSuccessLearning) {
  // Two robots spend the same time in each subtask and store alike, but one
  // harvests at half the rate (its trips cross the rough ground slowly): it
  // ends with the higher harvest and the lower store threshold, so it gives
  // harvesting up sooner and takes it up later.
  ReinforcedParams p;
  p.learning = Learning::success;
  p.xi_success = 0.1;
  p.phi_success = 0.1;
  RandomStream fast_stream(3), slow_stream(3);
  ReinforcedThreshold fast(p, fast_stream), slow(p, slow_stream);
  for (int unit = 0; unit < 8; ++unit) {
    fast.unitDone(0);
    if (unit % 2 == 1) slow.unitDone(0);
  }
  for (int unit = 0; unit < 6; ++unit) {
    fast.unitDone(1);
    slow.unitDone(1);
  }
  EXPECT_LT(fast.thresholds()[0], slow.thresholds()[0]);
  EXPECT_GT(fast.thresholds()[1], slow.thresholds()[1]);
  long fast_leaves = 0, slow_leaves = 0, fast_returns = 0, slow_returns = 0;
  for (int i = 0; i < 1000; ++i) {
    fast_leaves += stepsToSwitch(fast, 0, 100'000);
    slow_leaves += stepsToSwitch(slow, 0, 100'000);
    fast_returns += stepsToSwitch(fast, 1, 100'000);
    slow_returns += stepsToSwitch(slow, 1, 100'000);
  }
  EXPECT_GT(fast_leaves, slow_leaves);
  EXPECT_LT(fast_returns, slow_returns);
}

TEST(ReinforcedThreshold, KeepsWhatAnEarlierRuleLearnt) {
  RandomStream random(1);
  ReinforcedThreshold earlier(ReinforcedParams{}, random);
  for (int i = 0; i < 1000; ++i) earlier.tick(1, 0.2);  // theta: 0 rises by 1, 1 falls by 2
  earlier.waitEnded(40, 0);
  ReinforcedParams tighter;
  tighter.theta_max = 1.5;
  ReinforcedThreshold later(tighter, random);
  later.keepExperienceOf(earlier);
  EXPECT_NEAR(later.thresholds()[0], 1.5, 1e-12) << "clamped to the new bounds";
  EXPECT_NEAR(later.thresholds()[1], 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(later.averageWait(0), earlier.averageWait(0));
}

}  // namespace
}  // namespace swarmsim::behaviours
