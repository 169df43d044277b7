// scenarios/robots/handbot_climb.yaml as physical facts: the hand-bot winds
// itself up its rope until its nose camera sees the cube on the board at
// 1 m, takes the cube with its claw, and the run ends with the cube on the
// floor at the foot of the shelf.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

TEST(HandbotClimb, TheCubeEndsOnTheFloorAtTheFootOfTheShelf) {
  auto created = Simulation::create(testing::prepareFile(
      SWARMSIM_SOURCE_DIR "/scenarios/robots/handbot_climb.yaml", {}, 1, 450));
  ASSERT_TRUE(created.ok()) << formatAll(created.errors());
  Simulation& run = **created;
  const world::World& w = run.world();
  const std::size_t cube = w.definition().obstacles.size() - 1;
  ASSERT_EQ(w.definition().obstacles[cube].name, "cube");
  std::vector<std::string> order;
  double highest_cube = 0, highest_robot = 0;
  int cube_in_the_air = 0;  // steps: neither on the board nor on the floor
  while (!run.finished()) {
    run.step();
    const Robot& robot = run.robots().front();
    const std::string subtask(robot.status.subtask);
    if (order.empty() || order.back() != subtask) order.push_back(subtask);
    highest_cube = std::max(highest_cube, w.obstaclePosition(cube).z());
    const double z = w.obstaclePosition(cube).z();
    cube_in_the_air += z > 0.1 && z < 0.95;
    highest_robot = std::max(highest_robot, w.position(robot.body).z());
  }
  EXPECT_EQ(order, (std::vector<std::string>{"launch", "climb", "settle", "reach", "raise",
                                             "push_off", "descend", "put_down", "done"}));
  // Up to the board: its nose camera stopped it with its hands level with
  // the cube, well short of the scenario's lift of 1.2 m.
  EXPECT_GT(highest_robot, 0.75);
  EXPECT_LT(highest_robot, 0.86);
  EXPECT_GT(highest_cube, 1.0 + 0.03 + 0.003);  // lifted off the board
  EXPECT_GT(cube_in_the_air, 20);                // carried down, 4 s and more
  const world::Vec3 at = w.obstaclePosition(cube);
  EXPECT_NEAR(at.z(), 0.03, 0.005);  // on the floor (a 6 cm cube)
  // In front of the shelf, whose front is at x = 1.25 and spans y 1.36 to 1.86.
  EXPECT_LT(at.x(), 1.25);
  EXPECT_GT(at.x(), 1.0);
  EXPECT_GT(at.y(), 1.3);
  EXPECT_LT(at.y(), 1.9);
  EXPECT_LT(w.position(run.robots().front().body).z(), 0.01);  // back on the floor
}

// A climb the ceiling does not leave room for is refused at load, at `lift`.
TEST(HandbotClimb, AClimbAboveTheCeilingIsAnErrorAtItsKey) {
  scenario::LoadOptions options;
  options.parameters = {{"lift", "2.2"}};
  auto definition = scenario::loadScenario(
      SWARMSIM_SOURCE_DIR "/scenarios/robots/handbot_climb.yaml", options);
  ASSERT_TRUE(definition.ok()) << formatAll(definition.errors());
  const auto prepared = prepare(std::move(*definition));
  ASSERT_FALSE(prepared.ok());
  ASSERT_EQ(prepared.errors().size(), 1u);
  const Diagnostic& e = prepared.errors()[0];
  EXPECT_EQ(e.where.key_path, "robots[0].controller.params.lift");
  EXPECT_NE(e.message.find("it needs 2.61 m under the ceiling, which is at 2.5 m"), std::string::npos)
      << e.message;
}

}  // namespace
}  // namespace swarmsim::simulation
