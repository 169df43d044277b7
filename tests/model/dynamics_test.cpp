// Tier 1: the mean-field allocation dynamics on the E2 arenas, and the report
// `swarmsim model` prints.
#include "model/dynamics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/e2_scenarios.h"
#include "model/prediction.h"

namespace swarmsim::model {
namespace {

using testing::e2;
using testing::setControllerParam;

AllocationDynamics dynamicsOf(const scenario::ScenarioDefinition& s) {
  const auto flow = predictFlow(s);
  EXPECT_TRUE(flow.ok()) << formatAll(flow.errors());
  const auto d = predictAllocation(s, *flow);
  EXPECT_TRUE(d.ok()) << formatAll(d.errors());
  return *d;
}

double balancedShare(const scenario::ScenarioDefinition& s) {
  const auto flow = predictFlow(s);
  return flow->storers / static_cast<double>(flow->robots);
}

TEST(AllocationDynamics, ConservesRobotsAndStartsWithHarvesters) {
  for (const char* arena : {"symmetric", "asymmetric"}) {
    auto s = e2(arena);
    s.outputs.timeseries_every = 1;
    const auto d = dynamicsOf(s);
    ASSERT_EQ(d.samples.size(), 18000u);
    EXPECT_EQ(d.samples.front().storers, 0);  // nobody has reached the zone yet
    double delivered = 0;
    for (const auto& sample : d.samples) {
      EXPECT_NEAR(sample.harvesters + sample.storers, 10, 1e-9) << arena << " step " << sample.step;
      EXPECT_GE(sample.harvesters, -1e-12);
      EXPECT_GE(sample.storers, -1e-12);
      EXPECT_GE(sample.delivered, delivered);
      delivered = sample.delivered;
    }
    EXPECT_DOUBLE_EQ(d.prey, delivered);
  }
}

TEST(AllocationDynamics, SamplesAsTheTimeseries) {
  const auto d = dynamicsOf(e2("symmetric", {{"control_steps", "1002"}}));  // timeseries_every 5
  ASSERT_EQ(d.samples.size(), 201u);
  EXPECT_EQ(d.samples[0].step, 5);
  EXPECT_DOUBLE_EQ(d.samples[0].time, 1.0);
  EXPECT_EQ(d.samples.back().step, 1002);
}

TEST(AllocationDynamics, GentleSwitchingSettlesAtTheFlowBalance) {
  // (a, c) = (10, 5): both sides switch now and then even on ordinary waits,
  // which evens the waits out and so brings the meeting to x_m.
  for (const char* arena : {"symmetric", "asymmetric"}) {
    const auto s = e2(arena, {{"a", "10"}, {"c", "5"}});
    const auto d = dynamicsOf(s);
    const auto flow = predictFlow(s);
    EXPECT_NEAR(d.settled_share, balancedShare(s), 0.01) << arena;
    EXPECT_NEAR(d.settled_ratio, flow->ratio, 0.02) << arena;
    ASSERT_TRUE(d.convergence_time) << arena;
    // Without interference only the start and the switches cost prey.
    EXPECT_LT(d.prey, flow->prey_per_run) << arena;
    EXPECT_GT(d.prey, 0.95 * flow->prey_per_run) << arena;
  }
}

// s until the first storers (half a robot in ten) appear.
double firstStorers(const AllocationDynamics& d) {
  for (const auto& sample : d.samples)
    if (sample.storers > 0.05 * (sample.harvesters + sample.storers)) return sample.time;
  return INFINITY;
}

TEST(AllocationDynamics, SteeperLaterSwitchingReactsLaterAndSettlesSlower) {
  // (30, 10): p(t_w) rises 150 steps later and three times more slowly.
  // Harvesters piling up at the start wait about 25 s longer before the
  // first turn storer. Afterwards ordinary waits hardly ever end in a switch, so
  // after an hour the swarm is still drifting toward r_t from the storer-poor
  // side it reached at the start. (Which converges first by the convergence
  // rule depends on the arena: the gentle rule swings for a few minutes
  // first; the steep one drifts inside the tolerance.)
  for (const char* arena : {"symmetric", "asymmetric"}) {
    const auto gentle = dynamicsOf(e2(arena, {{"a", "10"}, {"c", "5"}}));
    const auto steep = dynamicsOf(e2(arena, {{"a", "30"}, {"c", "10"}}));
    EXPECT_GT(firstStorers(steep), firstStorers(gentle) + 15) << arena;
    const double r_t_share = balancedShare(e2(arena));
    EXPECT_GT(std::abs(steep.settled_share - r_t_share),
              std::abs(gentle.settled_share - r_t_share) + 0.05)
        << arena;
  }
}

TEST(AllocationDynamics, ScaleWithTheSwarm) {
  // A fluid without interference: N scales every population and P.
  const auto five = dynamicsOf(e2("asymmetric", {{"robots", "5"}}));
  const auto twenty = dynamicsOf(e2("asymmetric", {{"robots", "20"}}));
  EXPECT_NEAR(twenty.settled_share, five.settled_share, 1e-9);
  EXPECT_NEAR(twenty.prey / five.prey, 4, 1e-9);
}

TEST(AllocationDynamics, EveryOnsetRuleSettles) {
  for (const char* onset : {"fixed", "own_average", "ratio"}) {
    const auto s = e2("symmetric", {{"onset", onset}});
    const auto d = dynamicsOf(s);
    EXPECT_NEAR(d.settled_share, 0.5, 0.05) << onset;
    EXPECT_TRUE(d.convergence_time) << onset;
  }
}

TEST(AllocationDynamics, RemovingRobotsShrinksEveryStateAlikeAndStartsASegment) {
  // Half the swarm leaves at 1800 s: the split stays, the delivery rate halves.
  const auto d = dynamicsOf(e2("asymmetric", {{"removed", "5"}}));
  const auto whole = dynamicsOf(e2("asymmetric"));
  ASSERT_EQ(d.segments.size(), 2u);
  EXPECT_DOUBLE_EQ(d.segments[1].from, 1800);
  const auto at = [](const AllocationDynamics& x, double t) {
    return *std::find_if(x.samples.begin(), x.samples.end(),
                         [&](const auto& sample) { return sample.time >= t; });
  };
  const auto before = at(d, 1799), after = at(d, 1801);
  EXPECT_NEAR(after.harvesters + after.storers, 5, 1e-9);
  EXPECT_NEAR(after.storers / 5, before.storers / 10, 0.02);
  const double rate_before = at(d, 1790).delivered - at(d, 1490).delivered;
  const double rate_after = at(d, 2400).delivered - at(d, 2100).delivered;
  EXPECT_NEAR(rate_after / rate_before, 0.5, 0.02);
  EXPECT_LT(d.prey, whole.prey);
  EXPECT_NEAR(d.settled_share, whole.settled_share, 0.01);
}

TEST(AllocationDynamics, AddedRobotsJoinAsHarvesters) {
  auto s = e2("symmetric");
  scenario::EventDefinition add;
  add.action = scenario::AddAction{10, s.groups[0].placement};
  add.step = 9000;
  s.events.push_back(add);
  const auto d = dynamicsOf(s);
  ASSERT_EQ(d.segments.size(), 2u);
  const auto after = *std::find_if(d.samples.begin(), d.samples.end(),
                                   [](const auto& sample) { return sample.step > 9000; });
  EXPECT_NEAR(after.harvesters + after.storers, 20, 1e-9);
  EXPECT_GT(after.harvesters, 14);  // the ten newcomers among them
  EXPECT_NEAR(d.settled_share, 0.5, 0.05);
}

// Robots pushed or broken still work: the swarm stays as it was.
TEST(AllocationDynamics, IgnorePushesAndFaults) {
  auto s = e2("symmetric");
  const auto whole = dynamicsOf(s);
  scenario::EventDefinition push, fault;
  push.action = scenario::PushAction{{3, {}}, world::Vec3(1, 0, 0)};
  push.step = 9000;
  fault.action = scenario::FaultAction{{2, {}}, {}};
  fault.step = 9000;
  s.events = {push, fault};
  const auto d = dynamicsOf(s);
  EXPECT_EQ(d.events_ignored, 2);
  EXPECT_EQ(d.segments.size(), whole.segments.size());
  EXPECT_DOUBLE_EQ(d.prey, whole.prey);
}

TEST(AllocationDynamics, CoverTheSigmoidRuleOnly) {
  auto s = e2("symmetric");
  setControllerParam(s, "switching", "deterministic");
  const auto flow = predictFlow(s);
  ASSERT_TRUE(flow.ok());
  const auto d = predictAllocation(s, *flow);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(formatAll(d.errors()).find("sigmoid switching rule only"), std::string::npos);
  // The flow balance still holds, and the report says why the rest is missing.
  const auto p = predict(s);
  ASSERT_TRUE(p.ok());
  EXPECT_FALSE(p->dynamics);
  EXPECT_NE(
      describe(*p, s).find("dynamics not modelled: the allocation dynamics cover the sigmoid"),
      std::string::npos);
  EXPECT_EQ(dynamicsCsv(*p), "step,time,harvest,store,delivered,ratio,storer_share\n");
}

TEST(ModelPrediction, DescribesTheBalanceAndTheDynamics) {
  const auto s = e2("symmetric");
  const auto p = predict(s);
  ASSERT_TRUE(p.ok()) << formatAll(p.errors());
  ASSERT_TRUE(p->dynamics);
  const std::string text = describe(*p, s);
  for (const char* expected :
       {"meeting point x_m = 2.500 m", "T_h = 45.0 s", "T_s = 45.0 s", "r_t = T_s / T_h = 1.000",
        "400 prey in 3600 s", "settled (second half): r = 1.000", "converged after"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " in\n" << text;
}

TEST(ModelPrediction, WritesTheDynamicsAsCsv) {
  const auto s = e2("asymmetric", {{"control_steps", "1000"}});
  const auto p = predict(s);
  ASSERT_TRUE(p.ok()) << formatAll(p.errors());
  const std::string csv = dynamicsCsv(*p);
  EXPECT_EQ(csv.rfind("step,time,harvest,store,delivered,ratio,storer_share\n5,1,10,0,0,0,0\n", 0),
            0u)
      << csv.substr(0, 200);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 201);
}

}  // namespace
}  // namespace swarmsim::model
