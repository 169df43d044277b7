// E5 (scenarios/parallel/ratio.yaml) as facts about what the swarm
// delivers: blue and red prey in the target ratio 2 : 1, reached by each
// robot's threshold rule on its own estimate, with and without messages.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "common/json.h"
#include "model/tiers.h"
#include "simulation/outputs.h"
#include "simulation/simulation_fixture.h"
#include "simulation/swarm_run.h"

namespace swarmsim::simulation {
namespace {

struct Delivered {
  double prey = 0, blue = 0, red = 0, blue_share = 0, error = 1;
};

// 20 robots for 20 simulated minutes.
Delivered run(std::map<std::string, std::string> parameters, std::uint64_t seed) {
  parameters["control_steps"] = "6000";
  auto run = model::buildRun(testing::prepareFile(SWARMSIM_SOURCE_DIR "/scenarios/parallel/ratio.yaml",
                                           parameters, seed, 6000));
  EXPECT_TRUE(run.ok()) << formatAll(run.errors());
  if (!run) return {};
  while (!(*run)->finished()) (*run)->step();
  const JsonParse parsed = parseJson(metricsJson(**run));
  EXPECT_TRUE(parsed.value) << parsed.error;
  if (!parsed.value) return {};
  const auto number = [&](const char* key) {
    const Json* v = parsed.value->find(key);
    EXPECT_TRUE(v && v->type == Json::Type::number) << key;
    return v ? v->number : 0.0;
  };
  return {number("prey_delivered"), number("task_finished_blue"), number("task_finished_red"),
          number("task_share_blue"), number("task_ratio_error_foraging")};
}

class E5 : public ::testing::TestWithParam<const char*> {};

TEST_P(E5, TheDeliveredShareComesNearTheTarget) {
  double error_sum = 0;
  constexpr int kSeeds = 4;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const Delivered d = run({{"consensus", GetParam()}}, seed);
    EXPECT_GT(d.prey, 150) << "seed " << seed;
    // Each delivery finishes a unit of the type delivered, which the robot
    // reports the step after (those of the last step are not reported).
    EXPECT_LE(d.blue + d.red, d.prey) << "seed " << seed;
    EXPECT_GE(d.blue + d.red, d.prey - 20) << "seed " << seed;
    EXPECT_LT(d.error, 0.1) << "seed " << seed << ": blue share " << d.blue_share;
    error_sum += d.error;
  }
  // The target is 2/3 blue; half of all robots fetching blue would give 0.5.
  EXPECT_LT(error_sum / kSeeds, 0.06);
}

INSTANTIATE_TEST_SUITE_P(LocalAndWithMessages, E5, ::testing::Values("0", "0.05"));

// All start on blue: without the rule they would deliver nothing else.
TEST(E5Switching, RobotsThatAllStartOnBlueMoveSomeToRed) {
  const Delivered d = run({{"start", "blue"}}, 1);
  EXPECT_GT(d.red, 0.2 * d.prey);
  EXPECT_LT(d.blue_share, 0.8);
}

// Messages on a model without range and bearing: refused at the parameter.
TEST(E5Errors, ConsensusNeedsRangeAndBearing) {
  std::ifstream in(SWARMSIM_SOURCE_DIR "/scenarios/parallel/ratio.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("model: footbot\n"), 15, "model: footbot_study\n");
  scenario::LoadOptions options;
  options.parameters = {{"consensus", "0.05"}};
  auto definition = scenario::loadScenarioText(yaml, SWARMSIM_SOURCE_DIR "/scenarios/parallel/ratio.yaml", options);
  ASSERT_TRUE(definition.ok()) << formatAll(definition.errors());
  const auto prepared = prepare(std::move(*definition));
  ASSERT_FALSE(prepared.ok());
  EXPECT_EQ(prepared.errors()[0].where.key_path, "robots[0].controller.params.consensus_rate");
  EXPECT_NE(prepared.errors()[0].message.find("range_and_bearing"), std::string::npos);
}

}  // namespace
}  // namespace swarmsim::simulation
