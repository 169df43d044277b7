#include "behaviours/harvester_storer.h"

#include <gtest/gtest.h>

#include "behaviours/builtin_controllers.h"
#include "behaviours/senses.h"

namespace swarmsim::behaviours {
namespace {

using testing::kExchange;
using testing::kFloor;
using testing::kNest;
using testing::kPi;
using testing::kSource;
using testing::Senses;
using testing::step;

constexpr std::uint64_t kSeed = 42;
constexpr long kSmallThetaMax = 20;

bool turnsRight(const Commands& c) { return c.left_wheel_speed > c.right_wheel_speed; }
bool turnsLeft(const Commands& c) { return c.right_wheel_speed > c.left_wheel_speed; }
bool standsStill(const Commands& c) { return c.left_wheel_speed == 0 && c.right_wheel_speed == 0; }

class HarvesterStorerTest : public ::testing::Test {
 protected:
  HarvesterStorer& make(HarvesterStorerParams params = {}) {
    theta_max_ = params.theta_max;
    random_ = RandomStream(kSeed);
    controller_ = std::make_unique<HarvesterStorer>(params, ControllerContext{0, 0.2, &random_});
    return *controller_;
  }
  HarvesterStorer& makeWithThetaMax(long theta_max) {
    HarvesterStorerParams params;
    params.theta_max = theta_max;
    return make(params);
  }
  // The theta the controller draws at construction from the same stream.
  static long drawnTheta(long theta_max) {
    RandomStream random(kSeed);
    return DeterministicThreshold::drawn(theta_max, random).theta();
  }
  std::string_view subtask() const { return controller_->status().subtask; }
  bool inPartition() const { return controller_->status().in_partition_manoeuvre; }

  // Harvester picks prey at the source and reaches the exchange zone: t_w = 1.
  Commands arriveWithPrey() {
    step(*controller_, Senses().on(kSource).lightAt(kPi));
    step(*controller_, Senses().on(kFloor).lightAt(0).holding(true));
    return step(*controller_, Senses().on(kExchange).lightAt(0).holding(true));
  }
  // Arrives with prey and offers until the switching rule makes it a storer
  // or `limit` steps have passed; returns the steps it waited (from 1).
  long offerUntilSwitch(long limit) {
    arriveWithPrey();
    long waited = 1;
    for (; waited < limit && subtask() == "harvest"; ++waited)
      step(*controller_, Senses().on(kExchange).lightAt(0).holding(true));
    return waited;
  }
  // Offers until the switching rule turns it into a (loaded) storer.
  void waitUntilStorer() {
    offerUntilSwitch(theta_max_ + 1);
    EXPECT_EQ(subtask(), "store");
  }
  // A storer that delivered its prey and came back to the exchange zone: t_w = 1.
  Commands seekingStorer() {
    waitUntilStorer();
    step(*controller_, Senses().on(kNest).lightAt(0).holding(true));
    step(*controller_, Senses().on(kNest).lightAt(kPi));
    return step(*controller_, Senses().on(kExchange).lightAt(kPi));
  }

  long theta_max_ = 0;
  RandomStream random_{kSeed};
  std::unique_ptr<HarvesterStorer> controller_;
};

TEST_F(HarvesterStorerTest, StartsAsHarvester) {
  make();
  EXPECT_EQ(subtask(), "harvest");
  EXPECT_FALSE(inPartition());
}

TEST_F(HarvesterStorerTest, EmptyHarvesterGoesAwayFromTheLight) {
  auto& c = make();
  const Commands ahead = step(c, Senses().lightAt(0));
  EXPECT_LE(ahead.left_wheel_speed + ahead.right_wheel_speed, 0) << "does not advance towards it";
  EXPECT_NE(ahead.left_wheel_speed, ahead.right_wheel_speed);
  EXPECT_TRUE(turnsRight(step(c, Senses().lightAt(0.5))));
  const Commands behind = step(c, Senses().lightAt(kPi));
  EXPECT_DOUBLE_EQ(behind.left_wheel_speed, 0.1);
  EXPECT_DOUBLE_EQ(behind.right_wheel_speed, 0.1);
  EXPECT_EQ(behind.leds, signal::harvesting);
  EXPECT_EQ(behind.prey, PreyIntent::hold);
}

TEST_F(HarvesterStorerTest, EmptyHarvesterGrabsOverTheSource) {
  auto& c = make();
  EXPECT_EQ(step(c, Senses().on(kSource).lightAt(kPi)).prey, PreyIntent::grab);
}

TEST_F(HarvesterStorerTest, CarryingHarvesterHeadsToTheLight) {
  auto& c = make();
  EXPECT_TRUE(turnsLeft(step(c, Senses().lightAt(0.5).holding(true))));
  const Commands ahead = step(c, Senses().lightAt(0).holding(true));
  EXPECT_DOUBLE_EQ(ahead.left_wheel_speed, 0.1);
  EXPECT_DOUBLE_EQ(ahead.right_wheel_speed, 0.1);
  EXPECT_EQ(ahead.prey, PreyIntent::hold);
  EXPECT_EQ(ahead.leds, signal::harvesting);
}

TEST_F(HarvesterStorerTest, StopsAndOffersInTheExchangeZone) {
  make();
  const Commands c = arriveWithPrey();
  EXPECT_TRUE(standsStill(c));
  EXPECT_EQ(c.leds, signal::offering);
  EXPECT_EQ(c.prey, PreyIntent::release);
  EXPECT_EQ(subtask(), "harvest");
  EXPECT_TRUE(inPartition());
}

TEST_F(HarvesterStorerTest, WithAnOfferSpeedItCreepsThroughTheZoneThenStops) {
  HarvesterStorerParams params;
  params.offer_speed = 0.05;
  make(params);
  const Commands creeping = arriveWithPrey();
  EXPECT_DOUBLE_EQ(creeping.left_wheel_speed, 0.05);
  EXPECT_DOUBLE_EQ(creeping.right_wheel_speed, 0.05);
  EXPECT_EQ(creeping.leds, signal::offering);
  // Past the zone's far edge it still offers, standing still.
  const Commands beyond = step(*controller_, Senses().on(kFloor).lightAt(0).holding(true));
  EXPECT_TRUE(standsStill(beyond));
  EXPECT_EQ(beyond.leds, signal::offering);
  EXPECT_TRUE(inPartition());
}

TEST_F(HarvesterStorerTest, OfferingHarvesterStandsStillWhenCrowded) {
  auto& c = make();
  arriveWithPrey();
  const Commands crowded =
      step(c, Senses().on(kExchange).lightAt(0).holding(true).obstacleAt(0, 0.9));
  EXPECT_TRUE(standsStill(crowded));
  EXPECT_TRUE(c.status().perceives_obstacle);
}

TEST_F(HarvesterStorerTest, BecomesStorerOnceItWaitedLongerThanTheta) {
  auto& c = makeWithThetaMax(kSmallThetaMax);
  const long theta = drawnTheta(kSmallThetaMax);
  ASSERT_GE(theta, 2) << "choose another seed";
  arriveWithPrey();  // t_w = 1
  for (long waited = 2; waited <= theta; ++waited) {
    step(c, Senses().on(kExchange).lightAt(0).holding(true));
    ASSERT_EQ(subtask(), "harvest") << "t_w = " << waited << ", theta = " << theta;
  }
  const Commands storer = step(c, Senses().on(kExchange).lightAt(0.5).holding(true));
  EXPECT_EQ(subtask(), "store");
  EXPECT_FALSE(inPartition());
  EXPECT_EQ(storer.leds, signal::storing_loaded);
  EXPECT_EQ(storer.prey, PreyIntent::hold);
  EXPECT_TRUE(turnsLeft(storer)) << "carries its own prey towards the nest";
}

TEST_F(HarvesterStorerTest, NewParametersKeepTheDrawnThresholdUnlessTheRuleChanges) {
  auto& c = makeWithThetaMax(kSmallThetaMax);
  const long theta = drawnTheta(kSmallThetaMax);
  HarvesterStorerParams slower;
  slower.theta_max = kSmallThetaMax;
  slower.speed = 0.05;
  c.reconfigure(slower);
  const Commands ahead = step(c, Senses().lightAt(0).holding(true));
  EXPECT_DOUBLE_EQ(ahead.left_wheel_speed, 0.05);
  arriveWithPrey();  // t_w = 1
  for (long waited = 2; waited <= theta; ++waited)
    step(c, Senses().on(kExchange).lightAt(0).holding(true));
  EXPECT_EQ(subtask(), "harvest");  // the same theta: not yet
  step(c, Senses().on(kExchange).lightAt(0).holding(true));
  EXPECT_EQ(subtask(), "store");
  EXPECT_TRUE(switchingRuleChanges(slower, HarvesterStorerParams{}));
  EXPECT_FALSE(switchingRuleChanges(slower, [&] {
    auto p = slower;
    p.speed = 0.2;
    return p;
  }()));
}

TEST_F(HarvesterStorerTest, PassingPreyResetsTheWait) {
  auto& c = makeWithThetaMax(kSmallThetaMax);
  const long theta = drawnTheta(kSmallThetaMax);
  ASSERT_GE(theta, 2) << "choose another seed";
  arriveWithPrey();
  for (long waited = 2; waited <= theta; ++waited)
    step(c, Senses().on(kExchange).lightAt(0).holding(true));
  const Commands passed = step(c, Senses().on(kExchange).lightAt(0));
  EXPECT_EQ(subtask(), "harvest");
  EXPECT_FALSE(inPartition());
  EXPECT_EQ(passed.leds, signal::harvesting);
  EXPECT_FALSE(standsStill(passed));
  arriveWithPrey();
  for (long waited = 2; waited <= theta; ++waited)
    step(c, Senses().on(kExchange).lightAt(0).holding(true));
  EXPECT_EQ(subtask(), "harvest") << "t_w started again from zero";
}

TEST_F(HarvesterStorerTest, EmptyHarvesterPassesThroughTheExchangeZone) {
  auto& c = makeWithThetaMax(0);
  for (int i = 0; i < 50; ++i) {
    const Commands out = step(c, Senses().on(kExchange).lightAt(kPi));
    ASSERT_EQ(subtask(), "harvest");
    ASSERT_FALSE(inPartition());
    ASSERT_DOUBLE_EQ(out.left_wheel_speed, 0.1);
    ASSERT_EQ(out.prey, PreyIntent::hold);
  }
}

TEST_F(HarvesterStorerTest, NonPartitionedRobotDoesTheWholeTrip) {
  HarvesterStorerParams params;
  params.strategy = "non_partitioned";
  auto& c = make(params);
  const Senses trip[] = {
      Senses().on(kSource).lightAt(kPi),                  // grabs
      Senses().on(kFloor).lightAt(0).holding(true),       // to the exchange zone
      Senses().on(kExchange).lightAt(0).holding(true),    // switches at once
      Senses().on(kNest).lightAt(0).holding(true),        // releases
      Senses().on(kNest).lightAt(kPi),                    // back
      Senses().on(kExchange).lightAt(kPi),                // switches at once
  };
  const std::string_view subtasks[] = {"harvest", "harvest", "store", "store", "store", "harvest"};
  const PreyIntent intents[] = {PreyIntent::grab, PreyIntent::hold, PreyIntent::hold,
                                PreyIntent::release, PreyIntent::hold, PreyIntent::hold};
  for (std::size_t i = 0; i < std::size(trip); ++i) {
    const Commands out = step(c, trip[i]);
    EXPECT_EQ(subtask(), subtasks[i]) << "step " << i;
    EXPECT_EQ(out.prey, intents[i]) << "step " << i;
    EXPECT_FALSE(inPartition()) << "step " << i;
    EXPECT_FALSE(standsStill(out)) << "step " << i;
  }
}

TEST_F(HarvesterStorerTest, SeekingStorerApproachesTheNearestOfferingRobotAndGrabs) {
  make();
  ASSERT_GT(drawnTheta(1000), 10) << "choose another seed";
  const Commands seeking = seekingStorer();
  EXPECT_EQ(subtask(), "store");
  EXPECT_TRUE(inPartition());
  EXPECT_EQ(seeking.leds, signal::storing_empty);
  EXPECT_EQ(seeking.prey, PreyIntent::grab);
  const Commands left = step(*controller_, Senses().on(kExchange).lightAt(kPi).blob(
                                               signal::offering, 0.6, 0.3));
  EXPECT_TRUE(turnsLeft(left));
  EXPECT_EQ(left.prey, PreyIntent::grab);
  const Commands nearer = step(*controller_, Senses()
                                                 .on(kExchange)
                                                 .blob(signal::offering, 0.6, 0.4)
                                                 .blob(signal::offering, -0.6, 0.2)
                                                 .blob(signal::storing_empty, -0.1, 0.1));
  EXPECT_TRUE(turnsRight(nearer));
  EXPECT_TRUE(inPartition());
}

TEST_F(HarvesterStorerTest, ApproachIgnoresTheEchoOfTheRobotToTouch) {
  make();
  seekingStorer();
  const Commands out = step(*controller_, Senses()
                                              .on(kExchange)
                                              .blob(signal::offering, 0, 0.14)
                                              .obstacleAt(0, 0.9)
                                              .obstacleAt(kPi / 8, 0.6));
  EXPECT_DOUBLE_EQ(out.left_wheel_speed, 0.05);
  EXPECT_DOUBLE_EQ(out.right_wheel_speed, 0.05);
  EXPECT_TRUE(controller_->status().perceives_obstacle);
}

TEST_F(HarvesterStorerTest, ReceivedPreyGoesToTheNestAndIsReleasedThere) {
  make();
  seekingStorer();
  const Commands received =
      step(*controller_, Senses().on(kExchange).lightAt(0.5).holding(true));
  EXPECT_EQ(subtask(), "store");
  EXPECT_FALSE(inPartition());
  EXPECT_TRUE(turnsLeft(received));
  EXPECT_EQ(received.leds, signal::storing_loaded);
  EXPECT_EQ(received.prey, PreyIntent::hold);
  EXPECT_EQ(step(*controller_, Senses().on(kNest).lightAt(0).holding(true)).prey,
            PreyIntent::release);
  const Commands back = step(*controller_, Senses().on(kNest).lightAt(0.5));
  EXPECT_EQ(back.leds, signal::storing_empty);
  EXPECT_TRUE(turnsRight(back)) << "away from the light";
  EXPECT_FALSE(inPartition());
}

TEST_F(HarvesterStorerTest, SeekingStorerTurnsBackIntoTheZone) {
  make();
  seekingStorer();
  const double light_at_edge = 0.5;
  step(*controller_, Senses().on(kExchange).lightAt(light_at_edge));
  const Commands over_edge = step(*controller_, Senses().on(kFloor).lightAt(light_at_edge));
  EXPECT_DOUBLE_EQ(over_edge.left_wheel_speed, -over_edge.right_wheel_speed) << "turns round";
  EXPECT_TRUE(inPartition());
  const Commands turned_round =
      step(*controller_, Senses().on(kFloor).lightAt(light_at_edge + kPi));
  EXPECT_DOUBLE_EQ(turned_round.left_wheel_speed, 0.05) << "drives back the way it came";
  EXPECT_DOUBLE_EQ(turned_round.right_wheel_speed, 0.05);
  const Commands nearly_round =
      step(*controller_, Senses().on(kFloor).lightAt(light_at_edge + kPi - 0.3));
  EXPECT_TRUE(turnsRight(nearly_round));
}

TEST_F(HarvesterStorerTest, StorerSwitchesBackToHarvesterAfterTheta) {
  makeWithThetaMax(kSmallThetaMax);
  const long theta = drawnTheta(kSmallThetaMax);
  seekingStorer();  // t_w = 1
  for (long waited = 2; waited <= theta; ++waited) {
    step(*controller_, Senses().on(kExchange).lightAt(kPi));
    ASSERT_EQ(subtask(), "store");
  }
  const Commands out = step(*controller_, Senses().on(kExchange).lightAt(kPi));
  EXPECT_EQ(subtask(), "harvest");
  EXPECT_EQ(out.leds, signal::harvesting);
  EXPECT_FALSE(inPartition());
}

TEST_F(HarvesterStorerTest, StorerThatLostTheZoneStillSwitches) {
  makeWithThetaMax(kSmallThetaMax);
  seekingStorer();
  for (long waited = 2; waited <= drawnTheta(kSmallThetaMax); ++waited)
    step(*controller_, Senses().on(kFloor).lightAt(kPi));
  EXPECT_EQ(subtask(), "store");
  step(*controller_, Senses().on(kFloor).lightAt(kPi));
  EXPECT_EQ(subtask(), "harvest");
}

// --- The reinforced rule (E4) in the controller.

HarvesterStorerParams reinforcedParams() {
  HarvesterStorerParams p;
  p.switching = "reinforced";
  p.response_steps = 1;  // T itself per step: quick, decided switches
  return p;
}

TEST_F(HarvesterStorerTest, ReinforcedRuleForgetsEveryStepNotOnlyWhileWaiting) {
  // Forgetting the store task as fast as allowed: from the first step on,
  // before it waits, the harvester all but never takes storing up.
  const auto wait = [&](double phi) {
    HarvesterStorerParams p = reinforcedParams();
    p.phi = phi;
    p.theta_max_reinforced = 1000;
    make(p);
    return offerUntilSwitch(300);
  };
  EXPECT_LT(wait(0), 300) << "theta = 1 switches";
  EXPECT_EQ(wait(100), 300);
  EXPECT_EQ(subtask(), "harvest");
}

TEST_F(HarvesterStorerTest, SuccessLearningCountsItsOwnDelivery) {
  // A harvester switches, delivers its own prey (a unit of both subtasks)
  // and comes back a storer: with success learning its harvest threshold
  // fell to 0, so it takes harvesting up again at once.
  const auto seekingSteps = [&](double xi_success) {
    HarvesterStorerParams p = reinforcedParams();
    p.learning = "success";
    p.xi_success = xi_success;
    p.phi_success = 0;
    p.theta_min = 0;
    make(p);
    offerUntilSwitch(1001);
    EXPECT_EQ(subtask(), "store");
    step(*controller_, Senses().on(kNest).lightAt(0).holding(true));
    step(*controller_, Senses().on(kNest).lightAt(kPi));  // dropped
    long waited = 0;
    while (waited < 10 && subtask() == "store") {
      step(*controller_, Senses().on(kExchange).lightAt(kPi));
      ++waited;
    }
    return waited;
  };
  EXPECT_LT(seekingSteps(1000), 10);
  EXPECT_GE(seekingSteps(0), 10) << "without learning, a short wait seldom makes it switch";
}

TEST_F(HarvesterStorerTest, TimeStuckOnTheWayToTheSourceTiesItToHarvestingOnlyWithTimeLearning) {
  // A weak robot stalled on the rough ground for a minute before it reached
  // the source. With time learning that minute raised its store threshold,
  // so it then offers longer before it takes storing up; with success
  // learning it completed nothing, so it waits as a robot that was not held up.
  const auto offeringSteps = [&](const std::string& learning, int stalled) {
    HarvesterStorerParams p = reinforcedParams();
    p.learning = learning;
    p.phi = 0.5;  // time learning: the store threshold rises to its ceiling in the minute
    make(p);
    for (int i = 0; i < stalled; ++i) step(*controller_, Senses().on(kFloor).lightAt(kPi));
    return offerUntilSwitch(2000);
  };
  EXPECT_GT(offeringSteps("time", 300), offeringSteps("time", 0));
  EXPECT_EQ(offeringSteps("success", 300), offeringSteps("success", 0));
  EXPECT_LT(offeringSteps("success", 300), 2000);
}

TEST_F(HarvesterStorerTest, ReinforcedParametersChangeTheRule) {
  const HarvesterStorerParams p = reinforcedParams();
  EXPECT_TRUE(switchingRuleChanges(HarvesterStorerParams{}, p));
  for (auto field : {&HarvesterStorerParams::xi, &HarvesterStorerParams::phi,
                     &HarvesterStorerParams::xi_success, &HarvesterStorerParams::phi_success,
                     &HarvesterStorerParams::theta_initial,
                     &HarvesterStorerParams::theta_spread, &HarvesterStorerParams::theta_min,
                     &HarvesterStorerParams::theta_max_reinforced,
                     &HarvesterStorerParams::response_steps}) {
    HarvesterStorerParams q = p;
    q.*field += 0.5;
    EXPECT_TRUE(switchingRuleChanges(p, q));
  }
  HarvesterStorerParams success = p;
  success.learning = "success";
  EXPECT_TRUE(switchingRuleChanges(p, success));
  RandomStream random(kSeed);
  const auto earlier = makeSwitchingRule(p, random);
  const auto* first = dynamic_cast<const ReinforcedThreshold*>(earlier.get());
  ASSERT_NE(first, nullptr);
  for (int i = 0; i < 100; ++i) earlier->tick(1, 0.2);
  HarvesterStorerParams faster = p;
  faster.xi = 0.05;
  const auto later = makeSwitchingRule(faster, random, earlier.get());
  EXPECT_EQ(dynamic_cast<const ReinforcedThreshold&>(*later).thresholds(), first->thresholds())
      << "a new rule of the same kind keeps the learnt thresholds";
}

TEST_F(HarvesterStorerTest, AvoidsAnObstacleOnTheFrontLeft) {
  auto& c = make();
  const Commands out = step(c, Senses().lightAt(kPi).obstacleAt(kPi / 8, 0.8));
  EXPECT_TRUE(turnsRight(out));
  EXPECT_TRUE(c.status().perceives_obstacle);
}

TEST_F(HarvesterStorerTest, ObstacleBesideCountsAsPerceivedWithoutSteering) {
  auto& c = make();
  const Commands out = step(c, Senses().lightAt(kPi).obstacleAt(kPi / 2, 0.8));
  EXPECT_DOUBLE_EQ(out.left_wheel_speed, out.right_wheel_speed);
  EXPECT_TRUE(c.status().perceives_obstacle) << "T_int counts every echo above the threshold";
}

TEST_F(HarvesterStorerTest, EchoBelowTheThresholdIsNoObstacle) {
  auto& c = make();
  const Commands out = step(c, Senses().lightAt(kPi).obstacleAt(kPi / 8, 0.05));
  EXPECT_DOUBLE_EQ(out.left_wheel_speed, out.right_wheel_speed);
  EXPECT_FALSE(c.status().perceives_obstacle);
}

// A harvester whose motors strain at stall_torque for stall_steps backs off,
// turning, for escape_steps, then heads on; below the torque, or with the
// escape off (the default), it keeps driving.
TEST_F(HarvesterStorerTest, AStalledRobotBacksOffAndTriesAgain) {
  HarvesterStorerParams p;
  p.stall_torque = 0.045;
  p.stall_steps = 5;
  p.escape_steps = 3;
  auto& c = make(p);
  const Senses stuck = Senses().lightAt(kPi).wheelTorque(0.05);
  for (int i = 0; i < 4; ++i) EXPECT_GT(step(c, stuck).left_wheel_speed, 0) << i;
  for (int i = 0; i < 3; ++i) {
    const Commands out = step(c, stuck);
    EXPECT_LT(out.left_wheel_speed, 0) << i;
    EXPECT_LT(out.right_wheel_speed, 0) << i;
    EXPECT_NE(out.left_wheel_speed, out.right_wheel_speed) << "it turns";
  }
  EXPECT_GT(step(c, stuck).left_wheel_speed, 0) << "and drives on";
  auto& climbing = make(p);
  for (int i = 0; i < 20; ++i)
    EXPECT_GT(step(climbing, Senses().lightAt(kPi).wheelTorque(0.04)).left_wheel_speed, 0);
  auto& off = make();
  for (int i = 0; i < 50; ++i) EXPECT_GT(step(off, stuck).left_wheel_speed, 0);
}

TEST_F(HarvesterStorerTest, SameSeedSameCommands) {
  const Senses crowded = Senses().on(kExchange).lightAt(kPi).obstacleAt(0, 0.7);
  auto run = [&] {
    auto& c = make();
    seekingStorer();
    std::vector<double> wheels;
    for (int i = 0; i < 20; ++i) wheels.push_back(step(c, crowded).left_wheel_speed);
    return wheels;
  };
  EXPECT_EQ(run(), run());
}

TEST(HarvesterStorerRegistration, RegisteredWithItsParameters) {
  const auto* type = builtinControllers().find("harvester_storer");
  ASSERT_NE(type, nullptr);
  std::vector<std::string> names;
  for (const auto& p : type->params) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "speed", "seek_speed", "offer_speed", "avoidance_threshold", "theta_max", "strategy",
                       "switching", "a", "c", "onset", "onset_steps", "window", "ratio_exponent",
                       "learning", "xi", "phi", "xi_success", "phi_success", "theta_initial", "theta_spread",
                       "theta_min", "theta_max_reinforced", "response_steps", "floor_level", "exchange_level", "nest_level", "source_level", "assemble_for", "pair_speed", "search_speed",
                       "approach_speed", "creep_speed", "grip_proximity", "contact_proximity",
                       "seed_patience", "seed_wait", "grip_steps", "follow_speed", "follow_force",
                       "still_force", "hole_threshold", "stall_torque", "stall_steps", "escape_steps"}));
  EXPECT_TRUE(type->check({{"strategy", "non_partitioned"}, {"speed", "0.05"}}).empty());
  EXPECT_TRUE(type->check({{"switching", "sigmoid"}, {"a", "30"}, {"c", "10"}, {"onset", "ratio"}})
                  .empty());
  EXPECT_TRUE(type->check({{"switching", "reinforced"}, {"learning", "success"}, {"xi", "0.02"},
                           {"theta_min", "0"}, {"theta_max_reinforced", "1000"}})
                  .empty());
}

TEST(HarvesterStorerRegistration, RejectsBadParameters) {
  const auto* type = builtinControllers().find("harvester_storer");
  ASSERT_NE(type, nullptr);
  for (const ParamEntry& bad : {ParamEntry{"strategy", "foo"}, ParamEntry{"speed", "-1"},
                                ParamEntry{"theta_max", "2.5"}, ParamEntry{"theta", "3"},
                                ParamEntry{"avoidance_threshold", "1.5"}, ParamEntry{"a", "0"},
                                ParamEntry{"window", "0"}, ParamEntry{"onset", "median"},
                                ParamEntry{"switching", "bonabeau"}, ParamEntry{"learning", "both"},
                                ParamEntry{"phi", "-0.1"}, ParamEntry{"theta_min", "1.5"},
                                ParamEntry{"theta_max_reinforced", "0.5"},
                                ParamEntry{"response_steps", "0"}})
    EXPECT_EQ(type->check({bad}).size(), 1u) << bad.key << " = " << bad.text;
}

TEST(HarvesterStorerRegistration, CreatesAWorkingController) {
  RandomStream random(kSeed);
  const auto controller = builtinControllers().find("harvester_storer")->create(
      {{"theta_max", "5"}}, ControllerContext{3, 0.2, &random});
  Commands out;
  controller->step(Senses().on(kSource).readings(), out);
  EXPECT_EQ(out.prey, PreyIntent::grab);
  EXPECT_EQ(controller->status().subtask, "harvest");
}

}  // namespace
}  // namespace swarmsim::behaviours
