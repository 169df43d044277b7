// scenarios/warehouse/delivery_line_small.yaml, E6 reduced, as physical
// facts: the eye-bots each mark a shelf of their own type from the ceiling,
// and each line's cube leaves its board in a hand-bot's claw and is carried
// by foot-bots that chose that line into the storage. Over seeds 1 to 32
// the run stores 36 of the 64 cubes in 20 minutes (docs/controllers.md,
// "Warehouse"); seed 29 stores both within 300 s. In the full warehouse
// the ten eye-bots spread over the ten shelves.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "common/json.h"
#include "simulation/outputs.h"
#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

constexpr const char* kScenario = SWARMSIM_SOURCE_DIR "/scenarios/warehouse/delivery_line_small.yaml";

class ShelfMarking : public ::testing::TestWithParam<unsigned> {};

// The eye-bots are robots 2 and 3; the shelves stand at x 0.65 (red) and
// 4.35 (blue), the storage between them at x 2.5.
TEST_P(ShelfMarking, EachEyeBotHangsBeforeAShelfOfItsOwnType) {
  auto created = Simulation::create(testing::prepareFile(kScenario, {}, GetParam(), 200));
  ASSERT_TRUE(created.ok()) << formatAll(created.errors());
  Simulation& run = **created;
  while (!run.finished()) run.step();
  int blue = 0, red = 0;
  for (std::size_t k : {2u, 3u}) {
    const Robot& eyebot = run.robots()[k];
    EXPECT_EQ(eyebot.status.subtask, "mark") << k;
    const world::Vec3 at = run.world().position(eyebot.body);
    EXPECT_GT(at.z(), 1.85) << k;  // on the ceiling at 2.5 m
    if (eyebot.commands.leds == colours::blue) {
      ++blue;
      EXPECT_GT(at.x(), 3.2) << k;  // on the blue shelf's side, within 1.2 m of it
    } else if (eyebot.commands.leds == colours::red) {
      ++red;
      EXPECT_LT(at.x(), 1.8) << k;
    }
  }
  EXPECT_EQ(blue, 1);
  EXPECT_EQ(red, 1);
}

INSTANTIATE_TEST_SUITE_P(Seeds, ShelfMarking, ::testing::Values(1u, 2u, 3u, 4u));

TEST(Warehouse, BothLinesCarryTheirCubeIntoTheStorage) {
  auto created = Simulation::create(testing::prepareFile(kScenario, {}, 29, 1500));  // 300 s
  ASSERT_TRUE(created.ok()) << formatAll(created.errors());
  Simulation& run = **created;
  while (!run.finished()) run.step();
  ASSERT_EQ(run.metrics().objects().size(), 2u);
  for (const ObjectTrack& cube : run.metrics().objects()) {
    EXPECT_TRUE(cube.stored) << cube.name;
    EXPECT_GT(cube.highest, 1.033) << cube.name;  // off the board at 1 m
    EXPECT_GT(cube.path, 2.0) << cube.name;       // down the shelf and 1.3 m across the floor
    EXPECT_NEAR(cube.now.z(), 0.03, 0.005) << cube.name;
    EXPECT_LT(std::hypot(cube.now.x() - 2.5, cube.now.y() - 1.5), 0.6) << cube.name;
  }
  const JsonParse metrics = parseJson(metricsJson(run));
  ASSERT_TRUE(metrics.value);
  // Electronics alone: 12 robots at 20 W for 300 s, 72 kJ; the eye-bots'
  // flights add about 100 W each for 20 s, the motors a little.
  const double energy = metrics.value->find("energy_used")->number;
  EXPECT_GT(energy, 72000 + 2 * 100 * 15);
  EXPECT_LT(energy, 72000 + 2 * 100 * 40 + 3000);
  EXPECT_DOUBLE_EQ(metrics.value->find("energy_per_object")->number, energy / 2);
  for (const std::string line : {"blue", "red"}) {
    EXPECT_EQ(metrics.value->find("objects_stored_" + line)->number, 1) << line;
    EXPECT_EQ(metrics.value->find("task_finished_collect_" + line)->number, 1) << line;
    EXPECT_EQ(metrics.value->find("task_finished_transport_" + line)->number, 3) << line;
  }
}

// The full warehouse without its 40 porters, 3 simulated minutes: the
// eye-bots (robots 10 to 19) hang from the ceiling, at least 8 of them
// before a shelf, marking at least 7 of the 10 shelves. Over seeds 1 to 8,
// 8 to 10 hang before a shelf and 8 or 9 shelves are marked. The porters
// take three quarters of the run's time, and their lights and bodies
// disturb the eye-bots: with them, 7 to 10 hang before a shelf (seeds 1 to
// 7), and 7 to 9 shelves are marked by 4 minutes (docs/controllers.md,
// "Warehouse").
TEST(Warehouse, TheEyeBotsSpreadOverTheShelves) {
  scenario::LoadOptions options;
  options.seed = 1;
  auto definition =
      scenario::loadScenario(SWARMSIM_SOURCE_DIR "/scenarios/warehouse/delivery_line.yaml", options);
  ASSERT_TRUE(definition.ok()) << formatAll(definition.errors());
  definition->control_steps = 900;
  ASSERT_EQ(std::erase_if(definition->groups, [](const auto& g) { return g.name == "porters"; }), 1u);
  auto prepared = prepare(std::move(*definition));
  ASSERT_TRUE(prepared.ok()) << formatAll(prepared.errors());
  auto created = Simulation::create(*prepared);
  ASSERT_TRUE(created.ok()) << formatAll(created.errors());
  Simulation& run = **created;
  while (!run.finished()) run.step();
  const auto& shelves = run.world().definition().shelves;
  ASSERT_EQ(shelves.size(), 10u);
  const auto from = [&](const world::Vec3& at, std::size_t s) {
    return std::hypot(at.x() - shelves[s].position.x(), at.y() - shelves[s].position.y());
  };
  std::set<std::size_t> marked;
  int before_a_shelf = 0;
  for (std::size_t k = 10; k < 20; ++k) {
    const Robot& eyebot = run.robots()[k];
    ASSERT_EQ(eyebot.group->definition->name, "eyebots");
    if (eyebot.status.subtask != "mark") continue;
    const world::Vec3 at = run.world().position(eyebot.body);
    EXPECT_GT(at.z(), 1.85) << k;  // on the ceiling at 2.5 m
    std::size_t nearest = 0;
    for (std::size_t s = 1; s < shelves.size(); ++s)
      if (from(at, s) < from(at, nearest)) nearest = s;
    // Before the shelf (0.8 m from its front is 1.2 m from its centre),
    // not over the storage, whose rim is 1.9 m from the nearest shelf's
    // centre.
    if (from(at, nearest) > 1.8) continue;
    ++before_a_shelf;
    marked.insert(nearest);
  }
  EXPECT_GE(before_a_shelf, 8);
  EXPECT_GE(marked.size(), 7u);
}

}  // namespace
}  // namespace swarmsim::simulation
