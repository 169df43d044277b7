// Physical facts of the hand-bot's arms: joints go to their targets; a claw
// closed on an object holds it and lifts it with the arm, one closed on air
// lifts nothing; a hold pulled harder than the claw's force breaks.
#include <gtest/gtest.h>

#include <cmath>

#include "world/world.h"
#include "world_test_support.h"

namespace swarmsim::world {
namespace {

using testing::stepFor;

constexpr double kRobotX = 2.0;

BodySpec handBot() {
  BodySpec s;
  s.radius = 0.14;
  s.height = 0.36;
  s.mass = 1.8;
  s.friction = 0.6;
  s.climbing.present = true;
  s.climbing.arms.present = true;
  return s;
}

// A step 0.2 m high ahead of the robot with a 0.1 m cube on it, in front of
// the left hand (y + 0.1), its front face 0.28 m ahead of the robot's axis:
// the hands' centres are 0.27 m up, the cube spans 0.2 to 0.3 m.
WorldDefinition bench(double cube_mass) {
  WorldDefinition d = testing::squareArena(4);
  d.terrain.steps.push_back({{{kRobotX + 0.2, 1.5}, {kRobotX + 0.6, 2.5}}, 0.2});
  ObstacleDefinition cube;
  cube.name = "cube";
  cube.size = {0.1, 0.1, 0.1};
  cube.position = {kRobotX + 0.33, 2.1};
  cube.mass = cube_mass;
  d.obstacles.push_back(cube);
  return d;
}

ArmsCommand reach(double left, double right, bool left_claw = false, double nose = 0) {
  ArmsCommand c;
  c.nose = nose;
  c.arms[0] = {.reach = left, .hand = 0, .claw_closed = left_claw};
  c.arms[1] = {.reach = right, .hand = 0, .claw_closed = false};
  return c;
}

TEST(HandBotArms, JointsGoToTheirTargetsAtTheirSpeed) {
  World w(testing::squareArena(4));
  const BodyId id = w.addRobot(handBot(), {kRobotX, 2, 0});
  w.step();
  EXPECT_NEAR(w.part<ArmsControl>(id)->state().arms[0].reach, 0.2, 0.002);  // retracted
  ArmsCommand c = reach(0.35, 0.3, false, 0.5);
  c.arms[0].hand = 1.0;
  w.part<ArmsControl>(id)->command(c);
  w.step();  // 0.2 s at 0.1 m/s: 2 cm of the 15
  EXPECT_NEAR(w.part<ArmsControl>(id)->state().arms[0].reach, 0.22, 0.005);
  stepFor(w, 2);
  const ArmsState s = w.part<ArmsControl>(id)->state();
  EXPECT_NEAR(s.nose, 0.5, 0.01);
  EXPECT_NEAR(s.arms[0].reach, 0.35, 0.003);
  EXPECT_NEAR(s.arms[1].reach, 0.3, 0.003);
  EXPECT_NEAR(s.arms[0].hand, 1.0, 0.02);
  // The left hand is 0.35 m ahead, turned up by the nose about the forward axis.
  const Vec3 left = w.part<ArmsControl>(id)->hand(0).position;
  EXPECT_NEAR(left.x(), kRobotX + 0.35, 0.005);
  EXPECT_NEAR(left.y(), 2 + 0.1 * std::cos(0.5), 0.005);
  EXPECT_NEAR(left.z(), 0.27 + 0.1 * std::sin(0.5), 0.005);
}

// Extends the left hand onto the cube (or short of it), closes the claw,
// then winds the rope to lift the robot 30 cm; returns how far the cube rose.
double liftTheCube(World& w, BodyId id, double left_reach) {
  w.part<RopeControl>(id)->command({.launched = true, .length = INFINITY});
  w.part<ArmsControl>(id)->command(reach(left_reach, 0.2));
  stepFor(w, 1.5);
  w.part<ArmsControl>(id)->command(reach(left_reach, 0.2, /*left_claw=*/true));
  w.step();
  const double before = w.obstaclePosition(0).z();
  w.part<RopeControl>(id)->command({.launched = true, .length = w.part<RopeControl>(id)->state().length - 0.3 - 0.006});  // and its stretch
  stepFor(w, 4);
  return w.obstaclePosition(0).z() - before;
}

WorldDefinition hall(double cube_mass) {
  WorldDefinition d = bench(cube_mass);
  d.ceiling.present = true;
  d.ceiling.height = 2.0;
  return d;
}

TEST(HandBotArms, AClawClosedOnAnObjectLiftsIt) {
  World w(hall(0.2));
  const BodyId id = w.addRobot(handBot(), {kRobotX, 2, 0});
  const double risen = liftTheCube(w, id, 0.2505);  // the hand's face on the cube's
  EXPECT_TRUE(w.part<ArmsControl>(id)->state().arms[0].gripping);
  EXPECT_NEAR(w.position(id).z(), 0.3, 0.02);
  // Off the step, though less than the robot: hanging from the rope at its
  // axis, it pitches forward under its hands' and the cube's weight ahead.
  EXPECT_GT(risen, 0.1);
}

TEST(HandBotArms, AClawClosedOnAirLiftsNothing) {
  World w(hall(0.2));
  const BodyId id = w.addRobot(handBot(), {kRobotX, 2, 0});
  const double risen = liftTheCube(w, id, 0.22);  // 3 cm short of the cube
  EXPECT_FALSE(w.part<ArmsControl>(id)->state().arms[0].gripping);
  EXPECT_TRUE(w.part<ArmsControl>(id)->state().arms[0].claw_closed);
  EXPECT_NEAR(w.position(id).z(), 0.3, 0.02);
  EXPECT_NEAR(risen, 0, 0.001);
}

// Closed before it reaches, the claw shuts when the hand meets the cube.
TEST(HandBotArms, AClosedClawShutsOnWhatTheHandMeets) {
  World w(hall(0.2));
  const BodyId id = w.addRobot(handBot(), {kRobotX, 2, 0});
  w.part<ArmsControl>(id)->command(reach(0.2, 0.2, /*left_claw=*/true));
  stepFor(w, 1);
  EXPECT_FALSE(w.part<ArmsControl>(id)->state().arms[0].gripping);
  EXPECT_FALSE(w.part<ArmsControl>(id)->state().arms[0].touching);
  w.part<ArmsControl>(id)->command(reach(0.2505, 0.2, true));
  stepFor(w, 1.5);
  EXPECT_TRUE(w.part<ArmsControl>(id)->state().arms[0].gripping);
  EXPECT_TRUE(w.part<ArmsControl>(id)->state().arms[0].touching);
}

TEST(HandBotArms, AHoldPulledHarderThanTheClawBreaks) {
  World w(hall(2.0));  // 19.6 N of cube
  BodySpec weak = handBot();
  weak.climbing.arms.claw_force = 5;
  const BodyId id = w.addRobot(weak, {kRobotX, 2, 0});
  w.part<RopeControl>(id)->command({.launched = true, .length = INFINITY});
  w.part<ArmsControl>(id)->command(reach(0.2505, 0.2));
  stepFor(w, 1.5);
  w.part<ArmsControl>(id)->command(reach(0.2505, 0.2, true));
  w.step();
  ASSERT_TRUE(w.part<ArmsControl>(id)->state().arms[0].gripping);
  w.part<RopeControl>(id)->command({.launched = true, .length = w.part<RopeControl>(id)->state().length - 0.1});
  bool broke = false;
  for (int i = 0; i < 10 && !broke; ++i) {
    w.step();
    broke = w.part<ArmsControl>(id)->state().arms[0].claw_broke;
  }
  EXPECT_TRUE(broke);
  EXPECT_FALSE(w.part<ArmsControl>(id)->state().arms[0].gripping);
  stepFor(w, 1);
  EXPECT_NEAR(w.obstaclePosition(0).z(), 0.2 + 0.05, 0.005);  // still on the step
}

}  // namespace
}  // namespace swarmsim::world
