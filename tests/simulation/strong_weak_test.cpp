// E4's physical premise on its own terrain: weak foot-bots (less motor
// torque) cross the bumpy strip of scenarios/heterogeneous/strong_weak.yaml
// more slowly than strong ones. Not by driving slowly: a weak robot crosses
// a lane at full speed or stalls in it for good, and the stalls make the sum.
#include <gtest/gtest.h>

#include "robots/model_loader.h"
#include "scenario/scenario_loader.h"
#include "world/world.h"

namespace swarmsim::simulation {
namespace {

// Seconds a study foot-bot driven straight at 0.1 m/s takes from x = 0.55 to
// 1.85 (the strip is 0.8 to 1.6) in four lanes, capped at `limit` each.
std::vector<double> crossingTimes(double wheel_torque, double limit) {
  const auto scenario = scenario::loadScenario(
      SWARMSIM_SOURCE_DIR "/scenarios/heterogeneous/strong_weak.yaml", {});
  EXPECT_TRUE(scenario.ok()) << formatAll(scenario.errors());
  const auto model = robots::loadRobotModel(SWARMSIM_SOURCE_DIR "/models/urdf/footbot_study.urdf",
                                            robots::builtinDevices());
  world::WheeledBodySpec spec = model->body;
  spec.level_of_detail = world::LevelOfDetail::dynamic;
  spec.max_wheel_torque = wheel_torque;
  std::vector<double> times;
  for (double y : {0.4, 0.8, 1.2, 1.6}) {
    world::World world(scenario->world);
    const auto robot = world.addWheeledRobot(spec, {0.55, y, 0});
    world.setWheelSpeeds(robot, 0.1, 0.1);
    while (world.pose(robot).x < 1.85 && world.time() < limit) world.step();
    times.push_back(world.time());
  }
  return times;
}

TEST(StrongWeak, WeakFootBotsCrossTheBumpsMoreSlowly) {
  constexpr double kLimit = 60;  // s
  double strong = 0, weak = 0;
  for (double t : crossingTimes(0.2, kLimit)) {
    EXPECT_LT(t, 15);  // 13 s at full speed: the bumps hardly slow a strong robot
    strong += t;
  }
  for (double t : crossingTimes(0.05, kLimit)) weak += t;  // the scenario's weak_torque
  EXPECT_GT(weak, 1.25 * strong);
}

}  // namespace
}  // namespace swarmsim::simulation
