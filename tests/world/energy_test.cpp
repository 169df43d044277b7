// Energy as physical facts (docs/physics.md, "Energy"): a robot's
// electronics draw their idle power all the time; its motors add their
// mechanical work over their efficiency; a flying robot spends what its
// battery loses.
#include <gtest/gtest.h>

#include <cmath>

#include "world/world.h"
#include "world_test_support.h"

namespace swarmsim::world {
namespace {

using testing::stepFor;

constexpr double kIdle = 20;         // W
constexpr double kEfficiency = 0.5;

BodySpec powered(BodySpec spec) {
  spec.power = {kIdle, kEfficiency};
  return spec;
}

TEST(Energy, AStandingRobotSpendsItsIdlePower) {
  World w(testing::squareArena(3));
  const BodyId id = w.addRobot(powered(testing::footBot()), {1.5, 1.5, 0});
  stepFor(w, 10);
  EXPECT_NEAR(w.energyUsed(id), kIdle * 10, 0.5);  // the motors hold still: no work
}

TEST(Energy, AKinematicRobotSpendsItsIdlePowerOnly) {
  World w(testing::squareArena(3));
  const BodyId id = w.addRobot(powered(testing::sbotBody()), {1.5, 1.5, 0});
  w.setWheelSpeeds(id, 0.1, 0.1);
  stepFor(w, 10);
  EXPECT_NEAR(w.energyUsed(id), kIdle * 10, 1e-9);
}

// Winding 1 m of rope lifts the 1.8 kg hand-bot 1 m: the winch's work is
// its weight times the height, m g h = 17.7 J, over the efficiency.
TEST(Energy, TheWinchSpendsTheWorkOfLiftingTheRobot) {
  WorldDefinition hall = testing::squareArena(4);
  hall.ceiling = {.present = true, .height = 2.5, .all_ferromagnetic = true, .ferromagnetic = {}};
  BodySpec hand_bot;
  hand_bot.radius = 0.14;
  hand_bot.height = 0.36;
  hand_bot.mass = 1.8;
  hand_bot.climbing.present = true;
  World w(hall);
  const BodyId id = w.addRobot(powered(hand_bot), {2, 2, 0});
  w.part<RopeControl>(id)->command({.launched = true, .length = INFINITY});
  w.step();
  const double before = w.energyUsed(id);
  w.part<RopeControl>(id)->command({.launched = true, .length = w.part<RopeControl>(id)->state().length - 1.0});
  stepFor(w, 15);  // 1 m at 0.1 m/s, then it settles
  const double lifted = w.position(id).z();
  const double work = (w.energyUsed(id) - before - kIdle * 15) * kEfficiency;
  EXPECT_NEAR(work, 1.8 * 9.81 * lifted, 0.05 * 1.8 * 9.81 * lifted);
}

TEST(Energy, AFlyingRobotSpendsWhatItsBatteryLoses) {
  WorldDefinition hall = testing::squareArena(6);
  hall.ceiling = {.present = true, .height = 3, .all_ferromagnetic = true, .ferromagnetic = {}};
  World w(hall);
  const BodyId id = w.addRobot(testing::eyeBot(), {3, 3, 0});
  w.part<FlightControl>(id)->setTarget(testing::flyTo({3, 3, 1}));
  stepFor(w, 10);
  EXPECT_NEAR(w.energyUsed(id), testing::eyeBot().flight.battery - w.part<FlightControl>(id)->state().battery, 1e-9);
  EXPECT_GT(w.energyUsed(id), 1000);  // about 120 W hovering
}

TEST(Energy, ARemovedRobotKeepsWhatItSpent) {
  World w(testing::squareArena(3));
  const BodyId id = w.addRobot(powered(testing::sbotBody()), {1.5, 1.5, 0});
  stepFor(w, 5);
  w.removeBody(id);
  stepFor(w, 5);
  EXPECT_NEAR(w.energyUsed(id), kIdle * 5, 1e-9);
}

}  // namespace
}  // namespace swarmsim::world
