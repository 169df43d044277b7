// Physical facts of the climbing body (hand-bot): its rope sticks only to a
// ferromagnetic ceiling, its winch lifts it and the rope then carries its
// weight; with no rope, or a winch weaker than its weight, it stays on the
// floor; its fans turn it as it hangs; foot-bots grip its ring.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "world/world.h"
#include "world_test_support.h"

namespace swarmsim::world {
namespace {

using testing::stepFor;

constexpr double kCeiling = 2.5;  // m
constexpr double kHeight = 0.36;  // m, the hand-bot's
constexpr double kMass = 1.8;     // kg

BodySpec handBot() {
  BodySpec s;
  s.radius = 0.14;
  s.height = kHeight;
  s.mass = kMass;
  s.friction = 0.6;
  s.ring = {true, 0.15, 0.1, 0.012};
  s.climbing.present = true;
  return s;
}

WorldDefinition hall(bool ferromagnetic = true) {
  WorldDefinition d = testing::squareArena(4);
  d.ceiling.present = true;
  d.ceiling.height = kCeiling;
  d.ceiling.all_ferromagnetic = ferromagnetic;
  return d;
}

RopeCommand rope(double length, double fans = 0) {
  return {.launched = true, .length = length, .fans = fans};
}

TEST(Climbing, TheRopeSticksToTheCeilingStraightAbove) {
  World w(hall());
  const BodyId id = w.addRobot(handBot(), {2, 2, 0});
  w.part<RopeControl>(id)->command(rope(INFINITY));
  w.step();
  ASSERT_TRUE(w.part<RopeControl>(id)->state().attached);
  EXPECT_FALSE(w.part<RopeControl>(id)->state().missed);
  EXPECT_NEAR(w.part<RopeControl>(id)->state().length, kCeiling - kHeight, 1e-3);
  EXPECT_NEAR(w.position(id).z(), 0, 0.005);  // paid out as it flew: not lifted
  stepFor(w, 5);
  EXPECT_NEAR(w.part<RopeControl>(id)->state().length, kCeiling - kHeight, 1e-3);  // a slack rope is not paid out
}

TEST(Climbing, WindingTheRopeLiftsItAndTheRopeThenCarriesItsWeight) {
  World w(hall());
  const BodyId id = w.addRobot(handBot(), {2, 2, 0});
  w.part<RopeControl>(id)->command(rope(INFINITY));
  w.step();
  const double lifted = 1.0;
  w.part<RopeControl>(id)->command(rope(w.part<RopeControl>(id)->state().length - lifted));
  stepFor(w, 10 + 5);  // 1 m at 0.1 m/s, then it settles
  // The rope stretches by its weight over its stiffness: 5.9 mm.
  EXPECT_NEAR(w.position(id).z(), lifted - kMass * 9.81 / 3000, 0.005);
  EXPECT_NEAR(w.position(id).x(), 2, 0.03);  // a pendulum of 1.1 m, swaying from the lift-off
  EXPECT_NEAR(w.part<RopeControl>(id)->state().tension, kMass * 9.81, 0.02 * kMass * 9.81);
  const Vec3 axis = w.orientation(id) * Vec3::UnitZ();
  EXPECT_GT(axis.z(), std::cos(0.02));  // it hangs upright under the rope
}

TEST(Climbing, WithoutARopeTheWinchCannotLiftIt) {
  World w(hall());
  const BodyId id = w.addRobot(handBot(), {2, 2, 0});
  w.part<RopeControl>(id)->command({.launched = false, .length = 0.5});
  stepFor(w, 10);
  EXPECT_FALSE(w.part<RopeControl>(id)->state().attached);
  EXPECT_EQ(w.part<RopeControl>(id)->state().tension, 0);
  EXPECT_NEAR(w.position(id).z(), 0, 0.005);
}

TEST(Climbing, TheRopeDoesNotStickWhereTheCeilingIsNotFerromagnetic) {
  World w(hall(/*ferromagnetic=*/false));
  const BodyId id = w.addRobot(handBot(), {2, 2, 0});
  w.part<RopeControl>(id)->command(rope(0.5));
  stepFor(w, 10);
  EXPECT_FALSE(w.part<RopeControl>(id)->state().attached);
  EXPECT_TRUE(w.part<RopeControl>(id)->state().missed);
  EXPECT_NEAR(w.position(id).z(), 0, 0.005);
}

TEST(Climbing, ARopeShorterThanTheCeilingIsHighMisses) {
  World w(hall());
  BodySpec short_rope = handBot();
  short_rope.climbing.rope_length = 1.5;  // the ceiling is 2.14 m above its top
  const BodyId id = w.addRobot(short_rope, {2, 2, 0});
  w.part<RopeControl>(id)->command(rope(0.5));
  w.step();
  EXPECT_TRUE(w.part<RopeControl>(id)->state().missed);
  EXPECT_FALSE(w.part<RopeControl>(id)->state().attached);
}

// A winch that slips at 10 N cannot lift 17.7 N: the rope pays out at the
// limit and the robot stays on the floor.
TEST(Climbing, AWinchWeakerThanItsWeightSlips) {
  World w(hall());
  BodySpec weak = handBot();
  weak.climbing.max_tension = 10;
  const BodyId id = w.addRobot(weak, {2, 2, 0});
  w.part<RopeControl>(id)->command(rope(INFINITY));
  w.step();
  w.part<RopeControl>(id)->command(rope(0.5));
  stepFor(w, 10);
  EXPECT_NEAR(w.position(id).z(), 0, 0.005);
  EXPECT_NEAR(w.part<RopeControl>(id)->state().tension, 10, 0.1);
  EXPECT_GT(w.part<RopeControl>(id)->state().length, kCeiling - kHeight - 0.02);
}

TEST(Climbing, ItsFansTurnItAsItHangs) {
  World w(hall());
  const BodyId id = w.addRobot(handBot(), {2, 2, 0});
  w.part<RopeControl>(id)->command(rope(INFINITY));
  w.step();
  w.part<RopeControl>(id)->command(rope(w.part<RopeControl>(id)->state().length - 0.5));
  stepFor(w, 8);
  const double before = w.pose(id).yaw;
  w.part<RopeControl>(id)->command(rope(w.part<RopeControl>(id)->state().length, 1.0));
  stepFor(w, 0.6);
  // 0.05 N m on 0.02 kg m^2: 2.5 rad/s^2, 0.45 rad in 0.6 s less the air's damping.
  EXPECT_NEAR(w.pose(id).yaw - before, 0.4, 0.1);
  w.part<RopeControl>(id)->command({.launched = false});
  stepFor(w, 2);
  EXPECT_FALSE(w.part<RopeControl>(id)->state().attached);
  EXPECT_LT(w.position(id).z(), 0.01);  // let go, it drops to the floor
}

// Foot-bots (jaws 0.1 m up) around a hand-bot whose ring is 1.5 cm lower,
// each facing it with its jaw on the ring, at the given bearings from it.
struct Carriers {
  World world{hall()};
  BodyId hand;
  std::vector<BodyId> feet;
  explicit Carriers(std::initializer_list<double> bearings) {
    BodySpec hand_bot = handBot();
    hand_bot.ring.height = 0.085;
    hand = world.addRobot(hand_bot, {0.8, 2, 0});
    for (double a : bearings) {
      const double r = 0.15 + 0.071;
      feet.push_back(world.addRobot(testing::footBot(), {0.8 + r * std::cos(a), 2 + r * std::sin(a), a + M_PI}));
    }
    world.step();
    for (BodyId f : feet) world.part<GripperControl>(f)->setClosed(true);
    stepFor(world, 2);
  }
};

TEST(Climbing, ThreeFootBotsLiftItOffItsBaseAndCarryIt) {
  Carriers c({0, 2 * M_PI / 3, -2 * M_PI / 3});
  for (BodyId f : c.feet) ASSERT_TRUE(c.world.part<GripperControl>(f)->state().gripping);
  EXPECT_EQ(c.world.grippedBy(c.hand), 3);
  EXPECT_NEAR(c.world.position(c.hand).z(), 0.01, 0.003);  // lifted by the jaws, 1.5 cm above its ring
  // Turrets free, each turns to face +x on the spot, then all drive.
  for (BodyId f : c.feet) c.world.part<GripperControl>(f)->setTurret(TurretMode::free, 0);
  for (int i = 0; i < 50; ++i) {
    for (BodyId f : c.feet) {
      const double turn = std::clamp(-std::remainder(c.world.pose(f).yaw, 2 * M_PI), -1.0, 1.0) * 0.05;
      c.world.setWheelSpeeds(f, -turn, turn);
    }
    c.world.step();
  }
  const double from = c.world.position(c.hand).x();
  for (BodyId f : c.feet) c.world.setWheelSpeeds(f, 0.1, 0.1);
  stepFor(c.world, 25);  // towards the wall 3 m ahead
  EXPECT_NEAR(c.world.position(c.hand).x() - from, 2.5, 0.1);  // 25 s at 0.1 m/s
  EXPECT_NEAR(c.world.position(c.hand).z(), 0.01, 0.003);  // riding on them
  for (BodyId f : c.feet) EXPECT_TRUE(c.world.part<GripperControl>(f)->state().gripping);
}

// It tips the hand-bot a little towards itself; the far side of the base
// stays on the floor.
TEST(Climbing, OneFootBotAloneCannotLiftIt) {
  Carriers c({0});
  ASSERT_TRUE(c.world.part<GripperControl>(c.feet[0])->state().gripping);
  const double up = (c.world.orientation(c.hand) * Vec3::UnitZ()).z();
  const double lowest = c.world.position(c.hand).z() - 0.14 * std::sqrt(1 - up * up);
  EXPECT_LT(lowest, 0.001);
}

}  // namespace
}  // namespace swarmsim::world
