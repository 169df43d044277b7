// scenarios/generic: robots we did not model, from URDFs in the shapes
// common in the wild, run through the whole simulation (controllers,
// joint_motor and joint_state, the world), and refused where they cannot run.
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

TEST(GenericRobots, TheArmsControllerDrivesItsJointsThroughPosesAndReadsThemBack) {
  auto simulation = Simulation::create(
      testing::prepareFile(SWARMSIM_SOURCE_DIR "/scenarios/generic/arm.yaml", {}, 1, 20));  // 4 s: the first pose
  ASSERT_TRUE(simulation.ok()) << formatAll(simulation.errors());
  Simulation& run = **simulation;
  while (!run.finished()) run.step();
  const Robot& arm = run.robots().front();
  const double first_pose[] = {0, -0.6, 0.9, -0.3, 0};
  ASSERT_EQ(arm.buffers.joints.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(arm.buffers.joints[k].position, first_pose[k], 0.01) << k;
  EXPECT_EQ(arm.status.subtask, "holding");
}

TEST(GenericRobots, TheRoverDrivesAtItsRimSpeedAndTheSpinnerTurnsOnTheSpot) {
  auto simulation = Simulation::create(
      testing::prepareFile(SWARMSIM_SOURCE_DIR "/scenarios/generic/rover.yaml", {{"speed", "0.3"}}, 1, 25));
  ASSERT_TRUE(simulation.ok()) << formatAll(simulation.errors());
  Simulation& run = **simulation;
  const world::Pose2 start = run.world().pose(run.robots()[0].body);
  while (!run.finished()) run.step();
  const world::Pose2 rover = run.world().pose(run.robots()[0].body);
  EXPECT_NEAR(rover.x - start.x, 0.3 * 5, 0.05 * 0.3 * 5);  // 5 s
  EXPECT_GT(std::abs(run.world().pose(run.robots()[1].body).yaw), 0.5);
}

// A model text: the arm of models/urdf/generic, by path, at `lod`.
std::string armAt(const std::string& lod) {
  return R"(name: arm_at
control_steps: 5
arena: {rectangle: [2, 2]}
robots:
  - {group: arms, model: )" SWARMSIM_SOURCE_DIR R"(/models/urdf/generic/arm5.urdf, count: 1,
     placement: {rectangle: {min: [0.9, 0.9], max: [1.1, 1.1]}}, level_of_detail: )" + lod + R"(,
     controller: {name: joint_poses, params: {poses: "0 0 0 0 0"}}}
)";
}

TEST(GenericRobots, AnArmIsRefusedAtTheKinematicLevelOfDetailWhereItsJointsCouldNotMove) {
  scenario::LoadOptions options;
  options.catalogue = &testing::testCatalogue();
  auto definition = scenario::loadScenarioText(armAt("kinematic"), "/tmp/arm_at.yaml", options);
  ASSERT_TRUE(definition.ok()) << formatAll(definition.errors());
  const auto prepared = model::prepareRun(std::move(*definition), testing::testCatalogue());
  ASSERT_FALSE(prepared.ok());
  EXPECT_EQ(prepared.errors().front().where.line, 5);
  EXPECT_NE(prepared.errors().front().message.find("its joints move at level_of_detail: dynamic only"),
            std::string::npos)
      << prepared.errors().front().message;
  EXPECT_TRUE(testing::prepareText(armAt("dynamic")));
}

}  // namespace
}  // namespace swarmsim::simulation
