// Loose objects' ways through a run, as the climb moves its cube: up off the
// board, down a metre in the claw, onto the floor; and stored once put down
// in a nest zone (the storage of E6).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "common/json.h"
#include "model/tiers.h"
#include "simulation/outputs.h"
#include "simulation/simulation_fixture.h"
#include "simulation/swarm_run.h"

namespace swarmsim::simulation {
namespace {

const std::string kClimb = SWARMSIM_SOURCE_DIR "/scenarios/robots/handbot_climb.yaml";

std::unique_ptr<SwarmRun> runClimb(const std::string& text) {
  auto definition = scenario::loadScenarioText(text, kClimb, {});
  EXPECT_TRUE(definition.ok()) << formatAll(definition.errors());
  if (!definition) return nullptr;
  auto run = model::buildRun(*prepare(std::move(*definition)));
  EXPECT_TRUE(run.ok()) << formatAll(run.errors());
  if (!run) return nullptr;
  while (!(*run)->finished()) (*run)->step();
  return std::move(*run);
}

std::string climbText() {
  std::ifstream in(kClimb);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Objects, TheClimbsCubeIsTrackedUpOffTheBoardAndDownToTheFloor) {
  const auto run = runClimb(climbText());
  ASSERT_TRUE(run);
  ASSERT_EQ(run->metrics().objects().size(), 1u);
  const ObjectTrack& cube = run->metrics().objects()[0];
  EXPECT_EQ(cube.name, "cube");
  EXPECT_NEAR(cube.start.z(), 1.03, 1e-3);  // on the board at 1 m
  EXPECT_GT(cube.highest, 1.033);           // raised off it
  EXPECT_GT(cube.path, 1.0);                // carried a metre down
  EXPECT_NEAR(cube.now.z(), 0.03, 0.005);   // on the floor
  EXPECT_FALSE(cube.stored);                // no storage here
  const std::string json = metricsJson(*run);
  EXPECT_NE(json.find("\"objects\": 1,\n  \"objects_stored\": 0,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"first_store_time\": null"), std::string::npos);
}

TEST(Objects, ACubePutDownInANestZoneIsStoredByType) {
  std::string text = climbText();
  text.replace(text.find("colour: [0.15, 0.3, 0.85]}"), 26, "colour: [0.15, 0.3, 0.85], type: blue}");
  text.replace(text.find("robots:\n"), 8,
               "zones:\n  - {name: storage, role: nest, ground: 0.3, rectangle: {min: [0.9, 1.2], max: [1.25, 1.9]}}\n"
               "robots:\n");
  const auto run = runClimb(text);
  ASSERT_TRUE(run);
  const ObjectTrack& cube = run->metrics().objects()[0];
  EXPECT_EQ(cube.type, "blue");
  EXPECT_TRUE(cube.stored);
  ASSERT_TRUE(cube.stored_at);
  // Not while the hand-bot held it over the storage: once it was put down.
  EXPECT_GT(*cube.stored_at, 20);
  const std::string json = metricsJson(*run);
  EXPECT_NE(json.find("\"objects_stored_blue\": 1,"), std::string::npos) << json;
  const std::string csv = timeseriesCsv(*run);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.substr(header.size() - 12), ",stored_blue") << header;
  EXPECT_EQ(csv.substr(csv.size() - 3), ",1\n");
  EXPECT_NE(objectsCsv(*run).find("\ncube,blue,"), std::string::npos) << objectsCsv(*run);
}

}  // namespace
}  // namespace swarmsim::simulation
