// What the simulator records for a task graph: each subtask's finished
// units, from the controllers' ControllerStatus::finished, agree with the
// prey events; metrics.json and timeseries.csv carry them for E2's graph,
// harvest (+) store, at both simulated tiers.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "common/json.h"
#include "model/tiers.h"
#include "simulation/outputs.h"
#include "simulation/swarm_run.h"
#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

double number(const Json& json, const std::string& key) {
  const Json* value = json.find(key);
  EXPECT_NE(value, nullptr) << key;
  return value ? value->number : -1;
}

// E2's symmetric arena, 10 robots, 20 simulated minutes.
std::unique_ptr<SwarmRun> e2(const std::string& tier) {
  auto run = model::buildRun(testing::prepareFile(SWARMSIM_SOURCE_DIR "/scenarios/abstract/symmetric.yaml",
                                           {{"tier", tier}}, 3, 6000));
  EXPECT_TRUE(run.ok()) << formatAll(run.errors());
  if (!run) return nullptr;
  while (!(*run)->finished()) (*run)->step();
  return std::move(*run);
}

class TaskMetrics : public ::testing::TestWithParam<const char*> {};

TEST_P(TaskMetrics, FinishedUnitsAreTheHandOversAndDeliveries) {
  const auto run = e2(GetParam());
  ASSERT_TRUE(run);
  EXPECT_EQ(run->scenario().definition.tier == scenario::Tier::abstract, std::string(GetParam()) == "abstract");
  const JsonParse metrics = parseJson(metricsJson(*run));
  ASSERT_TRUE(metrics.value) << metrics.error;
  const Json& m = *metrics.value;
  EXPECT_EQ(number(m, "task_rank"), 1);
  const double delivered = number(m, "prey_delivered"), passed = number(m, "prey_passed");
  ASSERT_GT(delivered, 5);
  // Every delivery finishes a unit of store; every hand-over one of harvest,
  // and so does a harvester that switched and stores its own prey. A robot
  // reports its unit the step after; those of the last step are not counted.
  EXPECT_LE(number(m, "task_finished_store"), delivered);
  EXPECT_GE(number(m, "task_finished_store"), delivered - 10);
  EXPECT_GE(number(m, "task_finished_harvest"), passed - 10);
  EXPECT_LE(number(m, "task_finished_harvest"), delivered + 10);  // at most one load a robot in hand
  EXPECT_NEAR(number(m, "task_throughput_store"), number(m, "task_finished_store") / (6000 * 0.2 / 3600), 1e-9);
  EXPECT_NEAR(number(m, "task_allocation_harvest") + number(m, "task_allocation_store"), 10, 1e-9);
  const std::string csv = timeseriesCsv(*run);
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",finished_harvest,finished_store"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(BothTiers, TaskMetrics, ::testing::Values("physics", "abstract"));

}  // namespace
}  // namespace swarmsim::simulation
