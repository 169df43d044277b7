// The hand-bot's devices between a controller and the world: the rope
// launcher shoots and winds the rope, the fans turn the hanging robot, the
// rope sensor and the arm encoders read the world; the arms actuator turns
// the controller's targets into the world's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "robots/device.h"
#include "robots/model_loader.h"

namespace swarmsim::robots {
namespace {

constexpr double kCeiling = 2.5;  // m

// One shipped hand-bot under a ferromagnetic ceiling, with its own devices.
struct Hall {
  world::World world{definition()};
  world::BodyId body;
  std::vector<Signals> signals{1};
  RandomStream random{3};
  double noise = 0;
  std::vector<std::unique_ptr<Sensor>> sensors;
  std::vector<std::unique_ptr<Actuator>> actuators;

  Hall() {
    const auto model = loadRobotModel(SWARMSIM_SOURCE_DIR "/models/urdf/handbot.urdf",
                                      builtinDevices());
    EXPECT_TRUE(model.ok()) << formatAll(model.errors());
    world::BodySpec spec = model->body;
    spec.level_of_detail = world::LevelOfDetail::dynamic;
    body = world.addRobot(spec, {2, 2, 0});
    for (const auto& d : model->sensors)
      sensors.push_back(builtinDevices().sensors.find(d.type)->create(d.params));
    for (const auto& d : model->actuators)
      actuators.push_back(builtinDevices().actuators.find(d.type)->create(d.params));
  }

  static world::WorldDefinition definition() {
    world::WorldDefinition d;
    d.arena.outline = world::Polygon::rectangle({0, 0}, {4, 4});
    d.ceiling.present = true;
    d.ceiling.height = kCeiling;
    d.ceiling.all_ferromagnetic = true;
    return d;
  }

  // Actuates `commands` for `seconds`, then reads every sensor.
  ReadingBuffers run(const Commands& commands, double seconds) {
    ActuationContext actuation{world, body, signals[0]};
    const long steps = std::max(1L, std::lround(seconds / world.definition().physics.control_step));
    for (long i = 0; i < steps; ++i) {
      for (const auto& actuator : actuators) actuator->apply(commands, actuation);
      world.step();
    }
    ReadingBuffers out;
    const world::Pose2 p = world.pose(body);
    const SensingContext sensing{world, body, p, {std::cos(p.yaw), std::sin(p.yaw)},
                                 signals, out.nearby, random, noise};
    for (const auto& sensor : sensors) sensor->read(sensing, out);
    return out;
  }
};

Commands launched(double length, double fans = 0) {
  Commands c;
  c.rope_launched = true;
  c.rope_length = length;
  c.fans = fans;
  return c;
}

TEST(RopeLauncher, ShootsTheRopeAndTheWinchLiftsTheRobot) {
  Hall hall;
  const auto shot = hall.run(launched(std::numeric_limits<double>::infinity()), 0.2);
  ASSERT_TRUE(shot.rope.has_value());
  EXPECT_TRUE(shot.rope->attached);
  EXPECT_FALSE(shot.rope->missed);
  const double reach = kCeiling - 0.36;  // from the launcher on the robot's top
  EXPECT_NEAR(shot.rope->length, reach, 1e-3);
  const auto hanging = hall.run(launched(reach - 0.5), 10);
  EXPECT_NEAR(hanging.rope->length, reach - 0.5, 0.01);
  EXPECT_NEAR(hanging.rope->tension, 1.8 * 9.81, 0.05 * 1.8 * 9.81);
  EXPECT_NEAR(hall.world.position(hall.body).z(), 0.5, 0.02);
  // A NaN length holds the rope where it is (the world's rule).
  const auto held = hall.run(launched(std::numeric_limits<double>::quiet_NaN()), 2);
  EXPECT_NEAR(held.rope->length, hanging.rope->length, 1e-3);
  EXPECT_NEAR(hall.world.position(hall.body).z(), 0.5, 0.02);
}

TEST(RopeLauncher, TheRopeReadsWithTheScenariosNoise) {
  Hall hall;
  hall.noise = 0.1;
  const double reach = kCeiling - 0.36;
  for (int i = 0; i < 20; ++i) {
    const auto r = hall.run(launched(std::numeric_limits<double>::infinity()), 0.2);
    ASSERT_TRUE(r.rope->attached);
    EXPECT_GE(r.rope->length, 0.9 * reach - 1e-3);
    EXPECT_LE(r.rope->length, 1.1 * reach + 1e-3);
  }
}

TEST(Fans, TurnTheHangingRobotAboutItsRope) {
  Hall hall;
  hall.run(launched(std::numeric_limits<double>::infinity()), 0.2);
  const double length = hall.world.part<world::RopeControl>(hall.body)->state().length - 0.5;
  hall.run(launched(length), 8);
  const double before = hall.world.pose(hall.body).yaw;
  hall.run(launched(length, 1.0), 0.6);
  EXPECT_GT(hall.world.pose(hall.body).yaw - before, 0.2);  // counter-clockwise from above
}

TEST(ArmEncoders, ReadTheWorldsArms) {
  Hall hall;
  const auto r = hall.run(Commands{}, 0.2);
  ASSERT_TRUE(r.arms.has_value());
  const world::ArmsState state = hall.world.part<world::ArmsControl>(hall.body)->state();
  EXPECT_EQ(r.arms->nose, state.nose);
  EXPECT_EQ(r.arms->nose_torque, state.nose_torque);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(r.arms->hands[k].reach, state.arms[k].reach);
    EXPECT_EQ(r.arms->hands[k].angle, state.arms[k].hand);
    EXPECT_EQ(r.arms->hands[k].force, state.arms[k].force);
    EXPECT_EQ(r.arms->hands[k].torque, state.arms[k].hand_torque);
    EXPECT_EQ(r.arms->hands[k].claw_closed, state.arms[k].claw_closed);
    EXPECT_EQ(r.arms->hands[k].gripping, state.arms[k].gripping);
    EXPECT_EQ(r.arms->hands[k].claw_broke, state.arms[k].claw_broke);
  }
}

TEST(Arms, HandTheControllersTargetsToTheWorld) {
  ArmsCommand command;
  command.nose = 0.4;
  command.hands[0] = {.reach = 0.25, .angle = -1.0, .claw_closed = true};
  command.hands[1] = {.reach = 0.3, .angle = 0.5, .claw_closed = false};
  const world::ArmsCommand target = armsCommand(command);
  EXPECT_EQ(target.nose, 0.4);
  EXPECT_EQ(target.arms[0].reach, 0.25);
  EXPECT_EQ(target.arms[0].hand, -1.0);
  EXPECT_TRUE(target.arms[0].claw_closed);
  EXPECT_EQ(target.arms[1].reach, 0.3);
  EXPECT_EQ(target.arms[1].hand, 0.5);
  EXPECT_FALSE(target.arms[1].claw_closed);
}

TEST(ClimbingDevices, RejectBadParametersAndListTheirUnits) {
  const auto* launcher = builtinDevices().actuators.find("rope_launcher");
  ASSERT_NE(launcher, nullptr);
  const auto errors = launcher->check({{"max_tension", "0"}, {"fan_torque", "1"}});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].message.find("outside"), std::string::npos);
  EXPECT_NE(errors[1].message.find("unknown parameter 'fan_torque'"), std::string::npos);
  for (const char* type : {"rope_launcher", "fans", "arms"})
    for (const auto& param : builtinDevices().actuators.find(type)->params)
      EXPECT_NE(param.description.find(" ("), std::string::npos) << param.name << ": no unit";
}

}  // namespace
}  // namespace swarmsim::robots
