// The devices of self-assembly on the shipped study foot-bot: the gripper
// and its turret, the grippable ring, the torque and traction sensors, and
// the IR sensors that look down for holes.
#include <gtest/gtest.h>

#include "robots/device.h"
#include "robots/model_loader.h"
#include "world/world.h"

namespace swarmsim::robots {
namespace {

using world::BodyId;

const RobotModel& studyFootBot() {
  static const RobotModel model = [] {
    auto loaded = loadRobotModel(SWARMSIM_SOURCE_DIR "/models/urdf/footbot_study.urdf",
                                 builtinDevices());
    EXPECT_TRUE(loaded.ok()) << formatAll(loaded.errors());
    return *loaded;
  }();
  return model;
}

world::BodySpec body(world::LevelOfDetail level) {
  world::BodySpec s = studyFootBot().body;
  s.level_of_detail = level;
  return s;
}

// The parameters the study foot-bot declares for a device type.
std::vector<ParamEntry> declared(const std::vector<DeviceDeclaration>& devices,
                                 const std::string& type) {
  for (const auto& device : devices)
    if (device.type == type) return device.params;
  ADD_FAILURE() << "the study foot-bot declares no " << type;
  return {};
}

std::unique_ptr<Sensor> sensor(const std::string& type) {
  return builtinDevices().sensors.find(type)->create(declared(studyFootBot().sensors, type));
}

std::unique_ptr<Actuator> actuator(const std::string& type) {
  return builtinDevices().actuators.find(type)->create(declared(studyFootBot().actuators, type));
}

// A world of robots, their signals, and each device's reading of one of them.
struct Arena {
  world::World world;
  std::vector<Signals> signals;
  RandomStream random{3};

  explicit Arena(const world::WorldDefinition& d) : world(d) {}
  BodyId add(world::LevelOfDetail level, double x, double y, double yaw) {
    signals.emplace_back();
    return world.addRobot(body(level), {x, y, yaw});
  }
  ReadingBuffers read(const std::string& type, BodyId who) {
    ReadingBuffers out;
    const world::Pose2 p = world.pose(who);
    const world::Vec2 heading(std::cos(p.yaw), std::sin(p.yaw));
    const SensingContext context{world, who, p, heading, signals, out.nearby, random, 0, nullptr};
    sensor(type)->read(context, out);
    return out;
  }
  void command(BodyId who, const Commands& commands) {
    ActuationContext context{world, who, signals[who]};
    actuator("gripper")->apply(commands, context);
  }
};

world::WorldDefinition room() {
  world::WorldDefinition d;
  d.arena.outline = world::Polygon::rectangle({0, 0}, {3, 2});
  return d;
}

// Centre distance of a gripped study pair (gripper reach + ring radius).
constexpr double kPairSpacing = 0.071 + 0.06;

TEST(GroundProximity, TheSensorsOverAHoleReadZeroAndTheOthersOne) {
  world::WorldDefinition d = room();
  d.terrain.troughs.push_back({{{1.03, 0}, {1.2, 2}}, 0.06});  // starts 3 cm ahead of the centre
  Arena arena(d);
  const BodyId robot = arena.add(world::LevelOfDetail::kinematic, 1.0, 1.0, 0);
  const auto out = arena.read("ground_proximity", robot);
  ASSERT_EQ(out.ground_proximity.size(), 8u);
  EXPECT_DOUBLE_EQ(out.ground_proximity[0].angle, 0);
  EXPECT_DOUBLE_EQ(out.ground_proximity[0].value, 0);  // 5 cm ahead: over the trough
  for (std::size_t k = 2; k <= 6; ++k) EXPECT_DOUBLE_EQ(out.ground_proximity[k].value, 1) << k;
}

TEST(GroundProximity, AShallowDropReadsInBetween) {
  world::WorldDefinition d = room();
  d.terrain.troughs.push_back({{{1.03, 0}, {1.2, 2}}, 0.02});
  Arena arena(d);
  const BodyId robot = arena.add(world::LevelOfDetail::kinematic, 1.0, 1.0, 0);
  // 2 cm down of the 5 cm range.
  EXPECT_NEAR(arena.read("ground_proximity", robot).ground_proximity[0].value, 0.6, 1e-9);
}

TEST(Gripper, ClosingOnAPartnersRingGripsItAndBothRobotsCanTell) {
  Arena arena(room());
  const BodyId follower = arena.add(world::LevelOfDetail::dynamic, 1.0, 1.0, 0);
  const BodyId leader = arena.add(world::LevelOfDetail::dynamic, 1.0 + kPairSpacing, 1.0, 0);
  arena.world.step();
  EXPECT_FALSE(arena.read("gripper", follower).gripper->gripping);
  EXPECT_EQ(*arena.read("grippable_ring", leader).gripped_by, 0);

  Commands close;
  close.gripper_closed = true;
  arena.command(follower, close);
  arena.world.step();
  const auto state = *arena.read("gripper", follower).gripper;
  EXPECT_TRUE(state.closed);
  EXPECT_TRUE(state.gripping);
  EXPECT_FALSE(state.broke);
  EXPECT_NEAR(state.turret_angle, 0, 0.05);  // the partner is straight ahead
  EXPECT_EQ(*arena.read("grippable_ring", leader).gripped_by, 1);
  EXPECT_EQ(*arena.read("grippable_ring", follower).gripped_by, 0);
}

TEST(Traction, AFollowerFeelsItsLeaderPullAhead) {
  Arena arena(room());
  const BodyId follower = arena.add(world::LevelOfDetail::dynamic, 1.0, 1.0, 0);
  const BodyId leader = arena.add(world::LevelOfDetail::dynamic, 1.0 + kPairSpacing, 1.0, 0);
  arena.world.step();
  Commands close;
  close.gripper_closed = true;
  arena.command(follower, close);
  arena.world.setWheelSpeeds(leader, 0.1, 0.1);  // the follower's wheels stay braked
  for (int i = 0; i < 10; ++i) arena.world.step();
  const auto forces = *arena.read("traction", follower).forces;
  EXPECT_GT(forces.traction_x, 1.0);  // N, forwards
  EXPECT_LT(std::abs(forces.traction_y), 0.5 * forces.traction_x);
  // The braked motors resist being dragged forwards.
  EXPECT_LT(forces.left_wheel_torque, 0);
  EXPECT_LT(forces.right_wheel_torque, 0);
}

TEST(Traction, AKinematicRobotFeelsNothing) {
  Arena arena(room());
  const BodyId robot = arena.add(world::LevelOfDetail::kinematic, 1.0, 1.0, 0);
  arena.world.setWheelSpeeds(robot, 0.1, 0.1);
  arena.world.step();
  const auto forces = *arena.read("traction", robot).forces;
  EXPECT_EQ(forces.traction_x, 0);
  EXPECT_EQ(forces.left_wheel_torque, 0);
}

TEST(Gripper, ATurretDrivenAtSpeedReportsItsAngle) {
  Arena arena(room());
  const BodyId robot = arena.add(world::LevelOfDetail::dynamic, 1.0, 1.0, 0);
  Commands turn;
  turn.turret = TurretDrive::speed;
  turn.turret_speed = 0.5;
  arena.command(robot, turn);
  for (int i = 0; i < 10; ++i) arena.world.step();
  EXPECT_NEAR(arena.read("gripper", robot).gripper->turret_angle,
              0.5 * arena.world.time(), 0.05);
}

}  // namespace
}  // namespace swarmsim::robots
