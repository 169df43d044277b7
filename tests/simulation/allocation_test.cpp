// The convergence time every tier reports, on series built by hand.
#include "simulation/allocation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmsim::simulation {
namespace {

struct Series {
  std::vector<double> times, shares;
  // One sample a second over [from, to) of share(t).
  template <class F>
  Series(double from, double to, F share) {
    for (double t = from; t < to; t += 1) times.push_back(t), shares.push_back(share(t));
  }
};

TEST(Allocation, RatioAndShareOfStorersAndHarvesters) {
  EXPECT_DOUBLE_EQ(*storerHarvesterRatio(3, 7), 3.0 / 7);
  EXPECT_FALSE(storerHarvesterRatio(3, 0));
  EXPECT_DOUBLE_EQ(*storerShare(3, 7), 0.3);
  EXPECT_FALSE(storerShare(0, 0));
}

TEST(Allocation, AStepChangeConvergesWhenTheWindowHoldsLittleOfTheOldShare) {
  // Share 0 until 200 s, then 0.5: the average over a 60 s window centred
  // on t is within 0.05 of 0.5 once at most a tenth of it holds zeros.
  const Series s(0, 1000, [](double t) { return t < 200 ? 0.0 : 0.5; });
  const auto t = convergenceTime(s.times, s.shares, 0, 1000, {0.05, 60});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 224, 1.0);
}

TEST(Allocation, AlreadySettledConvergesAfterHalfAWindow) {
  const Series s(0, 1000, [](double) { return 0.3; });
  EXPECT_DOUBLE_EQ(*convergenceTime(s.times, s.shares, 0, 1000, {0.05, 60}), 30);
}

TEST(Allocation, AShareThatKeepsSwingingNeverConverges) {
  const Series s(0, 1000, [](double t) { return 0.5 + 0.4 * std::sin(t / 100); });
  EXPECT_FALSE(convergenceTime(s.times, s.shares, 0, 1000, {0.05, 60}));
}

TEST(Allocation, SegmentsAreMeasuredFromTheirOwnStart) {
  // A population change at 500 s moves the share from 0.5 to 0.2.
  const Series s(0, 1000, [](double t) { return t < 500 ? 0.5 : (t < 600 ? 0.35 : 0.2); });
  EXPECT_DOUBLE_EQ(*convergenceTime(s.times, s.shares, 0, 500, {0.05, 60}), 30);
  const auto after = convergenceTime(s.times, s.shares, 500, 1000, {0.05, 60});
  ASSERT_TRUE(after);
  EXPECT_GT(*after, 100);
  EXPECT_LT(*after, 160);
}

TEST(Allocation, TooShortASegmentHasNoConvergenceTime) {
  const Series s(0, 100, [](double) { return 0.3; });
  EXPECT_FALSE(convergenceTime(s.times, s.shares, 0, 100, {0.05, 60}));
}

TEST(Allocation, SamplesWithoutRobotsCountInNoAverage) {
  Series s(0, 1000, [](double) { return 0.4; });
  for (std::size_t i = 300; i < 320; ++i) s.shares[i] = std::nan("");
  EXPECT_DOUBLE_EQ(*convergenceTime(s.times, s.shares, 0, 1000, {0.05, 60}), 30);
}

}  // namespace
}  // namespace swarmsim::simulation
