// Physical facts on terrain and about grippers, seen through the World API:
// troughs stop single robots but not gripped pairs, weak motors climb
// slowly and too weak ones not at all, friction decides whether a robot
// holds on a slope, grips hold and break.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "world/terrain.h"
#include "world/world.h"
#include "world_test_support.h"

namespace swarmsim::world {
namespace {

// Centre distance of a gripped pair: the jaw reaches the other's ring.
constexpr double kPairSpacing = 0.071 + 0.06;

// Three troughs 7 cm wide and 6 cm deep across a 1 m wide corridor, from x = 1.
WorldDefinition troughStrip() {
  WorldDefinition d;
  d.arena.outline = Polygon::rectangle({0, 0}, {3, 1});
  for (int k = 0; k < 3; ++k) d.terrain.troughs.push_back({{{1.0 + 0.3 * k, -0.5}, {1.07 + 0.3 * k, 1.5}}, 0.06});
  return d;
}
constexpr double kBeyondStrip = 1.07 + 0.6 + 0.3;

int steps(const World& w, double seconds) {
  return static_cast<int>(std::lround(seconds / w.definition().physics.control_step));
}

TEST(Terrain, GroundHeightFollowsTheFeatures) {
  TerrainDefinition t;
  t.troughs.push_back({{{1, 0}, {2, 1}}, 0.05});
  t.steps.push_back({{{3, 0}, {4, 1}}, 0.03});
  t.ramps.push_back({{{5, 0}, {6, 1}}, true, 0.0, 0.1});
  HeightField f;
  f.origin = {7, 0};
  f.spacing = 0.5;
  f.columns = f.rows = 3;
  f.heights = {0, 0, 0, 0, 0.2f, 0, 0, 0, 0};
  t.height_fields.push_back(f);
  EXPECT_EQ(groundHeight(t, {0.5, 0.5}), 0);
  EXPECT_EQ(groundHeight(t, {1.5, 0.5}), -0.05);
  EXPECT_EQ(groundHeight(t, {3.5, 0.5}), 0.03);
  EXPECT_NEAR(groundHeight(t, {5.25, 0.5}), 0.025, 1e-12);
  EXPECT_NEAR(groundHeight(t, {7.5, 0.5}), 0.2, 1e-6);
  EXPECT_NEAR(groundHeight(t, {7.25, 0.5}), 0.1, 1e-6);
}

TEST(Terrain, FloorTilesCoverAllButTheTroughs) {
  const Box2 bounds{{0, 0}, {4, 2}};
  const std::vector<Trough> troughs{{{{1, -1}, {1.5, 3}}, 0.05}, {{{2, 0.5}, {3, 1}}, 0.05}};
  double area = 0;
  for (const Box2& tile : floorTiles(bounds, troughs)) {
    area += (tile.max - tile.min).prod();
    for (const Trough& t : troughs) EXPECT_FALSE(t.area.contains((tile.min + tile.max) / 2));
  }
  EXPECT_NEAR(area, 8 - 0.5 * 2 - 0.5, 1e-12);
}

TEST(Terrain, ARobotStandsOnAStepAndInATrough) {
  WorldDefinition d;
  d.arena.outline = Polygon::rectangle({0, 0}, {3, 1});
  d.terrain.steps.push_back({{{0.2, 0.2}, {0.8, 0.8}}, 0.03});
  d.terrain.troughs.push_back({{{1.5, 0.2}, {2.1, 0.8}}, 0.04});
  World w(d);
  const BodyId up = w.addRobot(testing::footBot(), {0.5, 0.5, 0});
  const BodyId down = w.addRobot(testing::footBot(), {1.8, 0.5, 0});
  for (int i = 0; i < steps(w, 2); ++i) w.step();
  EXPECT_NEAR(w.position(up).z(), 0.03, 0.002);
  EXPECT_NEAR(w.position(down).z(), -0.04, 0.002);
}

// E3's physical premise: a single robot's treels drop into a trough wider
// than half its track and it cannot climb out; a gripped pair is held up by
// whichever robot stands on firm ground and crosses.
TEST(RoughTerrain, ASingleRobotCannotCrossTheTroughsAGrippedPairCan) {
  World single(troughStrip());
  const BodyId alone = single.addRobot(testing::footBot(), {0.6, 0.5, 0});
  single.setWheelSpeeds(alone, 0.1, 0.1);
  for (int i = 0; i < steps(single, 60); ++i) single.step();
  EXPECT_LT(single.position(alone).x(), 1.2);  // stuck in the first trough
  EXPECT_LT(single.position(alone).z(), 0.0);

  World paired(troughStrip());
  const BodyId front = paired.addRobot(testing::footBot(), {0.6 + kPairSpacing, 0.5, 0});
  const BodyId back = paired.addRobot(testing::footBot(), {0.6, 0.5, 0});
  paired.step();
  paired.part<GripperControl>(back)->setClosed(true);
  ASSERT_TRUE(paired.part<GripperControl>(back)->state().gripping);
  for (BodyId id : {front, back}) paired.setWheelSpeeds(id, 0.1, 0.1);
  double seconds = 0;
  while (paired.position(back).x() < kBeyondStrip && seconds < 60) {
    paired.step();
    seconds = paired.time();
  }
  EXPECT_GT(paired.position(back).x(), kBeyondStrip);
  EXPECT_TRUE(paired.part<GripperControl>(back)->state().gripping);
  EXPECT_LT(seconds, 25);  // 1.4 m at 0.1 m/s is 14 s on flat ground
}

// A hill across the corridor: a 0.5 m run up at `degrees`, 0.2 m flat on
// top, 0.5 m down. The foot-bot starts at x = 0.5 and is timed to x = 2.2
// (1.76 m along the ground on 20 degrees: 17.6 s at 0.1 m/s).
WorldDefinition hill(double degrees) {
  WorldDefinition d;
  d.arena.outline = Polygon::rectangle({0, 0}, {3, 1});
  const double rise = 0.5 * std::tan(degrees * M_PI / 180);
  d.terrain.ramps.push_back({{{0.8, 0}, {1.3, 1}}, true, 0.0, rise});
  d.terrain.steps.push_back({{{1.3, 0}, {1.5, 1}}, rise});
  d.terrain.ramps.push_back({{{1.5, 0}, {2.0, 1}}, true, rise, 0.0});
  return d;
}
constexpr double kHillEnd = 2.2;

// Seconds a foot-bot driven at 0.1 m/s takes to cross the hill (or the
// limit, if it does not), and its final pose.
std::pair<double, Pose2> crossHill(double degrees, double torque, double limit = 120) {
  World w(hill(degrees));
  const BodyId id = w.addRobot(testing::footBot(torque), {0.5, 0.5, 0});
  w.setWheelSpeeds(id, 0.1, 0.1);
  while (w.position(id).x() < kHillEnd && w.time() < limit) w.step();
  return {w.time(), w.pose(id)};
}

const double kGravity = WorldDefinition().physics.gravity;

// The DC motor's speed on a slope: it turns at the speed where its torque
// has fallen to the load, m g sin(slope) r / 2 per wheel.
double climbingSpeed(double degrees, double torque) {
  const BodySpec s = testing::footBot(torque);
  const double load = s.mass * kGravity * std::sin(degrees * M_PI / 180) * s.wheel_radius / 2;
  return std::min(s.max_wheel_speed, s.no_load_wheel_speed * (1 - load / torque));
}

// A hill of 15 degrees: up its slope a weak motor (0.06 N m per wheel
// against a load of 0.031 N m) slows to 0.072 m/s, a strong one (0.2 N m)
// keeps its 0.1 m/s. (Measured: 19.0 s against 17.4 s.)
TEST(RoughTerrain, AWeakRobotClimbsAHillMoreSlowlyThanAStrongOne) {
  const double strong = crossHill(15, 0.2).first, weak = crossHill(15, 0.06).first;
  EXPECT_LT(strong, 19);  // 1.73 m at 0.1 m/s is 17.3 s
  EXPECT_GT(weak, 1.03 * strong);
  EXPECT_LT(weak, 120);
}

// A 20 degree hill needs 0.041 N m per wheel to hold the 0.84 kg robot.
// With 0.05 N m the motor climbs at 0.027 m/s, where its torque has fallen
// to that load: it takes 1.75 times as long as a strong robot, and does not
// stall where the slope meets the floor, where the track takes the load
// off the wheel (it did: the wheel spun free with all the motor's torque
// and the track got none). More torque never crosses more slowly.
// (Measured: 31.2 s against 17.8 s; the motor alone predicts 31.7 s.)
TEST(RoughTerrain, AWeakRobotClimbsA20DegreeHillAtItsMotorsSpeed) {
  const double strong = crossHill(20, 0.2).first;
  const auto [weak, end] = crossHill(20, 0.05);
  EXPECT_LT(strong, 19);
  EXPECT_GT(weak, 1.3 * strong);
  const double slope = 0.5 / std::cos(20 * M_PI / 180);  // up, and as far down
  const double predicted = slope / climbingSpeed(20, 0.05) + (0.7 + slope) / 0.1;
  EXPECT_NEAR(weak, predicted, 0.1 * predicted);
  EXPECT_NEAR(end.y, 0.5, 0.1);  // straight up and over, not turned off on the slope

  double slower = 120;
  for (double torque : {0.045, 0.05, 0.06, 0.08, 0.1, 0.15, 0.2}) {
    const double seconds = crossHill(20, torque).first;
    EXPECT_LT(seconds, 120) << torque << " N m";
    EXPECT_LE(seconds, slower) << torque << " N m";
    slower = seconds;
  }

  const auto [again, same] = crossHill(20, 0.05);  // deterministic over the hill too
  EXPECT_EQ(again, weak);
  EXPECT_EQ(same.x, end.x);
  EXPECT_EQ(same.y, end.y);
  EXPECT_EQ(same.yaw, end.yaw);
}

// Below the holding torque (0.035 < 0.041 N m per wheel) the robot cannot
// climb 20 degrees: it never reaches the top.
TEST(RoughTerrain, ARobotBelowItsHoldingTorqueCannotClimbA20DegreeHill) {
  World w(hill(20));
  const BodyId id = w.addRobot(testing::footBot(0.035), {0.5, 0.5, 0});
  w.setWheelSpeeds(id, 0.1, 0.1);
  double highest = 0;
  for (int i = 0; i < steps(w, 60); ++i) {
    w.step();
    highest = std::max(highest, w.position(id).z());
  }
  EXPECT_LT(highest, 0.5 * 0.5 * std::tan(20 * M_PI / 180));  // not even half way up
  EXPECT_LT(w.position(id).x(), 1.3);
}

// Climbing, the torque sensors read the slope's load: the motors' torques
// (through wheel and track) hold m g sin(slope) at the wheels' radius.
TEST(RoughTerrain, TheTorqueSensorsReadTheLoadOfASlope) {
  World w(hill(20));
  const BodySpec s = testing::footBot(0.06);
  const BodyId id = w.addRobot(s, {0.5, 0.5, 0});
  w.setWheelSpeeds(id, 0.1, 0.1);
  while (w.position(id).x() < 0.95) w.step();  // well up the slope
  double sum = 0;
  const int n = steps(w, 2);
  for (int i = 0; i < n; ++i) {
    w.step();
    sum += w.part<DriveSensors>(id)->forces().left_torque + w.part<DriveSensors>(id)->forces().right_torque;
  }
  const double load = s.mass * kGravity * std::sin(20 * M_PI / 180) * s.wheel_radius;
  EXPECT_NEAR(sum / n, load, 0.1 * load);
}

// Braked wheels (commanded speed 0) hold on a 30 degree slope when their
// friction exceeds tan 30 = 0.58, and slide down when it does not.
TEST(RoughTerrain, ARobotOnA30DegreeSlopeHoldsOrSlidesAsItsFrictionSays) {
  WorldDefinition d;
  d.arena.outline = Polygon::rectangle({0, 0}, {3, 1});
  const double run = 2.0, rise = run * std::tan(30 * M_PI / 180);
  d.terrain.ramps.push_back({{{0.5, 0}, {0.5 + run, 1}}, true, 0.0, rise});
  auto slid = [&](double friction) {
    World w(d);
    BodySpec s = testing::footBot();
    s.friction = friction;
    const BodyId id = w.addRobot(s, {2.0, 0.5, M_PI / 2});  // across the slope
    w.step();  // dropped onto it
    const Vec3 start = w.position(id);
    for (int i = 0; i < steps(w, 3); ++i) w.step();
    return (w.position(id) - start).norm();
  };
  EXPECT_LT(slid(1.0), 0.01);
  EXPECT_GT(slid(0.4), 0.1);
}

class Grippers : public ::testing::Test {
 protected:
  Grippers() : world_(arena()) {}
  static WorldDefinition arena() {
    WorldDefinition d;
    d.arena.outline = Polygon::rectangle({0, 0}, {3, 3});
    return d;
  }
  World world_;
};

TEST_F(Grippers, AGripperClosedAwayFromAnyRingGripsNothing) {
  const BodyId a = world_.addRobot(testing::footBot(), {1.0, 1.5, 0});
  world_.addRobot(testing::footBot(), {1.0 + kPairSpacing + 0.03, 1.5, 0});  // 3 cm out of reach
  world_.step();
  world_.part<GripperControl>(a)->setClosed(true);
  EXPECT_TRUE(world_.part<GripperControl>(a)->state().closed);
  EXPECT_FALSE(world_.part<GripperControl>(a)->state().gripping);
  EXPECT_FALSE(world_.part<GripperControl>(a)->held().has_value());
}

TEST_F(Grippers, AGripClosedOnARingHoldsAndOpeningReleasesIt) {
  const BodyId a = world_.addRobot(testing::footBot(), {1.0, 1.5, 0});
  const BodyId b = world_.addRobot(testing::footBot(), {1.0 + kPairSpacing, 1.5, 0});
  world_.step();
  world_.part<GripperControl>(a)->setClosed(true);
  ASSERT_TRUE(world_.part<GripperControl>(a)->state().gripping);
  EXPECT_EQ(world_.part<GripperControl>(a)->held(), b);
  EXPECT_EQ(world_.grippedBy(b), 1);
  // The held robot drives backwards: it drags the gripper along, the pair
  // keeps its spacing, and both feel the pull.
  world_.setWheelSpeeds(b, -0.1, -0.1);
  for (int i = 0; i < 25; ++i) world_.step();
  EXPECT_TRUE(world_.part<GripperControl>(a)->state().gripping);
  EXPECT_NEAR((world_.position(a) - world_.position(b)).norm(), kPairSpacing, 0.005);
  EXPECT_LT(world_.position(a).x(), 1.0 - 0.1);
  EXPECT_LT(world_.part<DriveSensors>(a)->forces().traction.x(), -1.0);  // pulled towards its front (b is ahead)... backwards
  world_.part<GripperControl>(a)->setClosed(false);
  world_.step();
  EXPECT_FALSE(world_.part<GripperControl>(a)->state().gripping);
  EXPECT_EQ(world_.grippedBy(b), 0);
  const double x = world_.position(a).x();
  for (int i = 0; i < 10; ++i) world_.step();
  EXPECT_NEAR(world_.position(a).x(), x, 0.01);  // no longer dragged
}

TEST_F(Grippers, APullAboveTheLimitBreaksTheGripAndTheBreakIsReported) {
  BodySpec fragile = testing::footBot();
  fragile.gripper.break_force = 2;  // N; the held robot pulls with up to about 4 N
  const BodyId a = world_.addRobot(fragile, {1.0, 1.5, 0});
  const BodyId b = world_.addRobot(testing::footBot(), {1.0 + kPairSpacing, 1.5, 0});
  world_.step();
  world_.part<GripperControl>(a)->setClosed(true);
  ASSERT_TRUE(world_.part<GripperControl>(a)->state().gripping);
  world_.setWheelSpeeds(b, 0.1, 0.1);  // pulls away; a's wheels hold still
  bool broke = false;
  for (int i = 0; i < 25 && !broke; ++i) {
    world_.step();
    broke = world_.part<GripperControl>(a)->state().broke;
  }
  EXPECT_TRUE(broke);
  EXPECT_FALSE(world_.part<GripperControl>(a)->state().gripping);
  EXPECT_TRUE(world_.part<GripperControl>(a)->state().closed);
  world_.step();
  EXPECT_FALSE(world_.part<GripperControl>(a)->state().broke);  // reported for one control step
}

TEST_F(Grippers, AFreeTurretLetsTheHeldRobotSwingRound) {
  const BodyId a = world_.addRobot(testing::footBot(), {1.5, 1.5, 0});
  const BodyId b = world_.addRobot(testing::footBot(), {1.5 + kPairSpacing, 1.5, 0});
  world_.step();
  world_.part<GripperControl>(a)->setClosed(true);
  ASSERT_TRUE(world_.part<GripperControl>(a)->state().gripping);
  world_.part<GripperControl>(a)->setTurret(TurretMode::speed, 0.5);
  for (int i = 0; i < 10; ++i) world_.step();  // 2 s at 0.5 rad/s
  EXPECT_NEAR(world_.part<GripperControl>(a)->state().turret_angle, 1.0, 0.15) << world_.pose(a).yaw << " " << world_.pose(b).x << "," << world_.pose(b).y;
  const Vec3 offset = world_.position(b) - world_.position(a);
  EXPECT_NEAR(std::atan2(offset.y(), offset.x()) - world_.pose(a).yaw, 1.0, 0.15);
}

// One turret carries gripper and ring: a held robot whose turret is free
// turns on the spot under the ring the other's gripper holds, and its turret
// angle follows; locked, it cannot turn against the other's braked wheels.
TEST_F(Grippers, AHeldRobotWithAFreeTurretTurnsUnderItsRing) {
  for (const TurretMode mode : {TurretMode::free, TurretMode::locked}) {
    World world(arena());
    const BodyId a = world.addRobot(testing::footBot(), {1.5, 1.5, 0});
    const BodyId b = world.addRobot(testing::footBot(), {1.5 + kPairSpacing, 1.5, 0});
    world.step();
    world.part<GripperControl>(a)->setClosed(true);
    ASSERT_TRUE(world.part<GripperControl>(a)->state().gripping);
    world.part<GripperControl>(b)->setTurret(mode, 0);
    world.setWheelSpeeds(b, -0.05, 0.05);
    for (int i = 0; i < 8; ++i) world.step();  // 1.6 s, about 1.6 rad free
    const double turned = world.pose(b).yaw;
    const double moved = (world.position(a) - Vec3(1.5, 1.5, world.position(a).z())).norm();
    EXPECT_TRUE(world.part<GripperControl>(a)->state().gripping);
    EXPECT_NEAR((world.position(a) - world.position(b)).norm(), kPairSpacing, 0.005);
    if (mode == TurretMode::free) {
      EXPECT_GT(turned, 1.0);
      EXPECT_LT(moved, 0.01);
      EXPECT_NEAR(std::remainder(world.part<GripperControl>(b)->state().turret_angle + turned, 2 * M_PI), 0, 0.05);
    } else {
      EXPECT_LT(std::abs(turned), 0.3);
    }
  }
}

}  // namespace
}  // namespace swarmsim::world
