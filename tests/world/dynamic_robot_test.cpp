// The dynamic level of detail, seen only through the World API.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "world/world.h"

namespace swarmsim::world {
namespace {

constexpr double kArena = 4.0;  // m, side of the square arena

WorldDefinition squareArena() {
  WorldDefinition d;
  d.arena.outline = Polygon::rectangle({0, 0}, {kArena, kArena});
  return d;
}

BodySpec footBot() {
  BodySpec s;
  s.radius = 0.058;
  s.height = 0.1;
  s.mass = 0.7;
  s.wheel_radius = 0.02;
  s.wheel_separation = 0.1;
  s.max_wheel_speed = 0.1;
  s.max_wheel_torque = 0.15;
  s.level_of_detail = LevelOfDetail::dynamic;
  return s;
}

// Steps until `seconds` have passed, calling `each()` after every step.
template <typename F>
void simulate(World& w, double seconds, F each) {
  const int steps = static_cast<int>(std::lround(seconds / w.definition().physics.control_step));
  for (int i = 0; i < steps; ++i) {
    w.step();
    each();
  }
}
void simulate(World& w, double seconds) {
  simulate(w, seconds, [] {});
}

double distance(const Pose2& a, const Pose2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

// Tilt from vertical of the body's z axis, rad.
double tilt(const World& w, BodyId id) {
  return std::acos(std::clamp((w.orientation(id) * Vec3::UnitZ()).z(), -1.0, 1.0));
}

TEST(DynamicRobot, DrivesStraightAlongItsHeading) {
  World w(squareArena());
  const Pose2 start{1.0, 1.5, 0.6};
  const BodyId id = w.addRobot(footBot(), start);
  w.setWheelSpeeds(id, 0.1, 0.1);
  simulate(w, 10.0);
  const Pose2 end = w.pose(id);
  const Vec2 moved(end.x - start.x, end.y - start.y);
  const Vec2 heading(std::cos(start.yaw), std::sin(start.yaw));
  const double forward = moved.dot(heading);
  const double sideways = moved.x() * heading.y() - moved.y() * heading.x();
  EXPECT_NEAR(forward, 1.0, 0.05);
  EXPECT_LT(std::abs(sideways), 0.01);
  EXPECT_LT(std::abs(std::remainder(end.yaw - start.yaw, 2 * M_PI)), 0.02);
}

TEST(DynamicRobot, TurnsOnTheSpotWithOppositeWheelSpeeds) {
  World w(squareArena());
  const Pose2 start{2.0, 2.0, 0.4};
  const BodyId id = w.addRobot(footBot(), start);
  const double v = 0.05, seconds = 4.0;
  w.setWheelSpeeds(id, -v, v);
  double turned = 0, yaw = start.yaw, furthest = 0;
  simulate(w, seconds, [&] {
    const Pose2 p = w.pose(id);
    turned += std::remainder(p.yaw - yaw, 2 * M_PI);
    yaw = p.yaw;
    furthest = std::max(furthest, distance(start, p));
  });
  const double expected = 2 * v * seconds / footBot().wheel_separation;  // 4 rad
  EXPECT_NEAR(turned, expected, 0.1 * expected);
  EXPECT_LT(furthest, 0.02);
}

TEST(DynamicRobot, StandsStillAndUprightWithoutCommands) {
  World w(squareArena());
  const Pose2 start{2.0, 2.0, 1.0};
  const BodyId id = w.addRobot(footBot(), start);
  double lowest = 1, highest = -1, worst_tilt = 0;
  simulate(w, 10.0, [&] {
    const double z = w.position(id).z();
    lowest = std::min(lowest, z);
    highest = std::max(highest, z);
    worst_tilt = std::max(worst_tilt, tilt(w, id));
  });
  EXPECT_GT(lowest, -0.002);
  EXPECT_LT(highest, 0.002);
  EXPECT_LT(worst_tilt, 0.02);
  const Pose2 end = w.pose(id);
  EXPECT_LT(distance(start, end), 0.001);
  EXPECT_LT(std::abs(std::remainder(end.yaw - start.yaw, 2 * M_PI)), 0.001);
}

// Its motors out-push its traction, so against the wall the robot rears up
// onto its rear track ends, as a tracked robot does; it neither enters the
// wall nor tips over.
TEST(DynamicRobot, StopsAtAWall) {
  World w(squareArena());
  const BodySpec spec = footBot();
  const BodyId id = w.addRobot(spec, {kArena - 0.5, 2.0, 0.0});
  w.setWheelSpeeds(id, 0.1, 0.1);
  double nearest = kArena;  // distance from the centre to the wall's inner face x = kArena
  double worst_tilt = 0;
  simulate(w, 20.0, [&] {
    nearest = std::min(nearest, kArena - w.position(id).x());
    worst_tilt = std::max(worst_tilt, tilt(w, id));
  });
  EXPECT_GE(nearest, spec.radius - 0.01);
  EXPECT_LT(kArena - w.position(id).x(), spec.radius + 0.01);  // it did reach the wall
  EXPECT_LT(worst_tilt, 0.5);
  w.setWheelSpeeds(id, -0.1, -0.1);
  simulate(w, 2.0);
  EXPECT_NEAR(w.position(id).z(), 0, 0.005);  // backing off, it is on its wheels again
  EXPECT_LT(tilt(w, id), 0.05);
}

// Pushing head-on, the frictionless hulls slide off each other sooner or
// later, or both robots rear up onto their track ends and lean on each
// other, but neither passes through the other. (Measured at the axles: a
// robot rearing back swings its footprint's centre forwards, under the
// other's hull; both reared 15 degrees, the footprints came 11 mm closer.)
TEST(DynamicRobot, HeadOnRobotsDoNotPassThroughEachOther) {
  World w(squareArena());
  const BodySpec spec = footBot();
  const BodyId a = w.addRobot(spec, {1.5, 2.0, 0.0});
  const BodyId b = w.addRobot(spec, {2.5, 2.0, M_PI});
  w.setWheelSpeeds(a, 0.1, 0.1);
  w.setWheelSpeeds(b, 0.1, 0.1);
  auto axle = [&](BodyId id) -> Vec3 {
    const Vec3 up = w.orientation(id) * Vec3::UnitZ();
    return w.position(id) + spec.wheel_radius * up;
  };
  double closest = 1;
  simulate(w, 15.0, [&] { closest = std::min(closest, (axle(a) - axle(b)).head<2>().norm()); });
  EXPECT_GE(closest, 2 * spec.radius - 0.01);
  EXPECT_LT(closest, 2 * spec.radius + 0.01);  // they met
}

// Traction is the wheels' friction on the floor: on a slippery floor the
// robot accelerates at friction * g, however strong its motors.
TEST(DynamicRobot, ASlipperyFloorLimitsAccelerationToFrictionTimesGravity) {
  World w(squareArena());
  BodySpec slippery = footBot();
  slippery.friction = 0.02;
  const Pose2 start{1.0, 2.0, 0.3};
  const BodyId id = w.addRobot(slippery, start);
  w.setWheelSpeeds(id, 0.1, 0.1);
  const double seconds = 0.4;
  simulate(w, seconds);
  const double reachable = slippery.friction * w.definition().physics.gravity * seconds * seconds / 2;
  EXPECT_NEAR(distance(start, w.pose(id)), reachable, 0.15 * reachable);
}

std::vector<Pose2> crowdedRun() {
  World w(squareArena());
  std::vector<BodyId> ids;
  for (int i = 0; i < 6; ++i)
    ids.push_back(w.addRobot(footBot(), {1.5 + 0.2 * (i % 3), 1.8 + 0.3 * (i / 3), 0.7 * i}));
  std::vector<Pose2> poses;
  for (int step = 0; step < 100; ++step) {
    for (BodyId id : ids)
      w.setWheelSpeeds(id, 0.1 * std::sin(0.05 * step + id), 0.1 * std::cos(0.03 * step * id));
    w.step();
    for (BodyId id : ids) poses.push_back(w.pose(id));
  }
  return poses;
}

TEST(DynamicRobot, SameInputsGiveBitIdenticalPoses) {
  const std::vector<Pose2> first = crowdedRun(), second = crowdedRun();
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_EQ(first[i].x, second[i].x) << "pose " << i;
    ASSERT_EQ(first[i].y, second[i].y) << "pose " << i;
    ASSERT_EQ(first[i].yaw, second[i].yaw) << "pose " << i;
  }
}

// With 0.001 N m per wheel the robot can only accelerate at
// 2 * torque / (wheel radius * mass) = 0.14 m/s^2: after 0.4 s it has
// covered about a quarter of the commanded 4 cm.
TEST(DynamicRobot, WeakMotorsDriveMuchSlowerThanCommanded) {
  World w(squareArena());
  BodySpec weak = footBot();
  weak.max_wheel_torque = 0.001;
  const Pose2 start_strong{1.0, 1.0, 0.0}, start_weak{1.0, 3.0, 0.0};
  const BodyId strong = w.addRobot(footBot(), start_strong);
  const BodyId slow = w.addRobot(weak, start_weak);
  w.setWheelSpeeds(strong, 0.1, 0.1);
  w.setWheelSpeeds(slow, 0.1, 0.1);
  const double seconds = 0.4, commanded = 0.1 * seconds;
  simulate(w, seconds);
  EXPECT_GT(distance(start_strong, w.pose(strong)), 0.9 * commanded);
  const double acceleration = 2 * weak.max_wheel_torque / (weak.wheel_radius * weak.mass);
  const double reachable = acceleration * seconds * seconds / 2;
  EXPECT_LT(distance(start_weak, w.pose(slow)), 0.5 * commanded);
  EXPECT_NEAR(distance(start_weak, w.pose(slow)), reachable, 0.2 * reachable);
}

// The optimised build has no asserts: a body that cannot be assembled is
// named before it reaches the world.
TEST(DynamicRobot, ABodyWhoseWheelsDoNotFitIsNamed) {
  EXPECT_EQ(dynamicWheeledProblem(footBot()), std::nullopt);
  BodySpec wide = footBot();
  wide.wheel_separation = 2 * wide.radius;
  EXPECT_EQ(dynamicWheeledProblem(wide), "wheels that stick out of the body's footprint");
  BodySpec heavy_wheels = footBot();
  heavy_wheels.wheel_mass = heavy_wheels.mass / 2;
  EXPECT_EQ(dynamicWheeledProblem(heavy_wheels), "the model's wheels weigh as much as the whole robot");
  BodySpec flat = footBot();
  flat.height = flat.wheel_radius / 4;
  EXPECT_EQ(dynamicWheeledProblem(flat), "a body lower than half its wheels' radius");
}

}  // namespace
}  // namespace swarmsim::world
