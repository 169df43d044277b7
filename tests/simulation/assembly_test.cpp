// Self-assembly end to end, with the physics deciding: foot-bots pair up
// by gripping, and a pair crosses troughs that stop a robot alone.
#include <gtest/gtest.h>

#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

using testing::prepareText;
using testing::runToEnd;

// A 3 m x 1 m corridor with two troughs 7 cm wide and 6 cm deep at x = 1.3
// and 1.6; the goal zone and the light at the right end. `count` study
// foot-bots with assembly_phototaxis start left of the troughs.
const std::string kCorridor = R"(name: assembly
seed: ${seed}
parameters: {seed: 3, count: 2, steps: 1200}
control_steps: ${steps}
physics: {control_step: 0.1}
arena: {rectangle: [3, 1], wall_height: 0.2, floor_ground: 1.0}
zones:
  - {name: goal, role: nest, ground: 0.25, stripe: [2.6, 3]}
terrain:
  - {type: trough, stripe: [1.3, 1.37], depth: 0.06}
  - {type: trough, stripe: [1.6, 1.67], depth: 0.06}
lights:
  - {position: [3, 0.5, 0.3], intensity: 1.0}
robots:
  - group: footbots
    model: footbot_study
    count: ${count}
    placement: {rectangle: {min: [0.3, 0.2], max: [1.0, 0.8]}}
    level_of_detail: dynamic
    controller:
      name: assembly_phototaxis
      params: {disband_ground: 0.25, search_bearing: 0}
)";

double furthestX(const Simulation& run) {
  double x = 0;
  for (const auto& robot : run.robots()) x = std::max(x, run.world().pose(robot.body).x);
  return x;
}

// How many timeseries rows have both robots assembled.
long rowsAssembled(const Simulation& run) {
  const auto& names = run.metrics().subtasks();
  const auto k = std::find(names.begin(), names.end(), "assembled") - names.begin();
  long rows = 0;
  if (k < static_cast<long>(names.size()))
    for (const auto& row : run.metrics().timeseries()) rows += row.robots_per_subtask[k] == 2;
  return rows;
}

// Pairs grip in every run; about half cross (7 of 14 seeds run from the
// CLI; the rest stuck in a trough, twisted: docs/controllers.md): at least
// two of these four do.
TEST(SelfAssembly, TwoFootBotsGripAndPairsCrossTheTroughsToTheGoal) {
  int crossed = 0;
  for (const char* seed : {"3", "4", "5", "6"}) {
    const auto run = runToEnd(prepareText(kCorridor, {{"seed", seed}}));
    ASSERT_TRUE(run);
    ASSERT_FALSE(run->failure());
    EXPECT_GT(rowsAssembled(*run), 20) << "seed " << seed;
    bool both_beyond = true;
    for (const auto& robot : run->robots()) both_beyond &= run->world().pose(robot.body).x > 2.0;
    crossed += both_beyond;
  }
  EXPECT_GE(crossed, 2);
}

TEST(SelfAssembly, ARobotAloneFindsNoPartnerAndStaysBeforeTheTroughs) {
  const auto run = runToEnd(prepareText(kCorridor, {{"count", "1"}}));
  ASSERT_TRUE(run);
  ASSERT_FALSE(run->failure());
  // Its downward IR sees the first trough: it neither falls in nor crosses.
  EXPECT_LT(furthestX(*run), 1.3);
  EXPECT_GT(run->world().position(run->robots().front().body).z(), -0.01);
}

}  // namespace
}  // namespace swarmsim::simulation

namespace swarmsim::simulation {
namespace {

// E3: harvesters travel as pairs, so the source side of the trough strip is
// reached only by gripped pairs; a pair made there stays gripped.
TEST(RoughStore, OnlyGrippedPairsReachTheSourceSide) {
  auto created = Simulation::create(testing::prepareFile(
      SWARMSIM_SOURCE_DIR "/scenarios/assembly/rough_store.yaml", {{"robots", "6"}}, 2, 2000));
  ASSERT_TRUE(created.ok()) << formatAll(created.errors());
  Simulation& run = **created;
  bool gripped = false;
  int seen_beyond = 0;
  while (!run.finished()) {
    run.step();
    for (const auto& robot : run.robots()) {
      const auto state = run.world().part<world::GripperControl>(robot.body)->state();
      gripped |= state.gripping;
      if (run.world().pose(robot.body).x > 0.95) continue;  // before the first trough
      ++seen_beyond;
      EXPECT_TRUE(state.gripping || run.world().grippedBy(robot.body) > 0) << "robot " << robot.body;
    }
  }
  ASSERT_FALSE(run.failure());
  EXPECT_TRUE(gripped);
  EXPECT_GT(seen_beyond, 0);
}

}  // namespace
}  // namespace swarmsim::simulation
