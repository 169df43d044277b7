// scenarios/warehouse/one_line.yaml, E6's collect (+) transport on one line,
// as physical facts: the cube leaves the board in the hand-bot's claw, three
// porters grip its ring and carry it, and the cube is put down in the
// storage. 15 of seeds 1 to 20 store it (docs/controllers.md); 1 to 3 run here.
#include <gtest/gtest.h>

#include <string>

#include "common/json.h"
#include "model/tiers.h"
#include "simulation/outputs.h"
#include "simulation/simulation_fixture.h"
#include "simulation/swarm_run.h"

namespace swarmsim::simulation {
namespace {

class OneLine : public ::testing::TestWithParam<unsigned> {};

TEST_P(OneLine, CollectsACubeAndCarriesItIntoTheStorage) {
  auto run = model::buildRun(testing::prepareFile(SWARMSIM_SOURCE_DIR "/scenarios/warehouse/one_line.yaml",
                                           {}, GetParam(), 1500));
  ASSERT_TRUE(run.ok()) << formatAll(run.errors());
  SwarmRun& line = **run;
  while (!line.finished()) line.step();
  ASSERT_EQ(line.metrics().objects().size(), 1u);
  const ObjectTrack& cube = line.metrics().objects()[0];
  EXPECT_GT(cube.highest, 1.033);  // off the board at 1 m
  EXPECT_GT(cube.path, 2.5);       // down the shelf and across the floor
  EXPECT_NEAR(cube.now.z(), 0.03, 0.005);
  EXPECT_TRUE(cube.stored);
  // The storage spans x and y from 0.1 to 0.95 m.
  EXPECT_LT(cube.now.x(), 0.95);
  EXPECT_LT(cube.now.y(), 0.95);
  const JsonParse metrics = parseJson(metricsJson(line));
  ASSERT_TRUE(metrics.value);
  EXPECT_EQ(metrics.value->find("task_finished_collect")->number, 1);  // handed to the porters
  EXPECT_EQ(metrics.value->find("task_finished_transport")->number, 3);  // each porter let go there
  EXPECT_EQ(metrics.value->find("objects_stored_blue")->number, 1);
}

INSTANTIATE_TEST_SUITE_P(Seeds, OneLine, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace swarmsim::simulation
