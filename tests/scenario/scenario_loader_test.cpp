#include <gtest/gtest.h>

#include "scenario/scenario_test_support.h"

namespace swarmsim::scenario {
namespace {

using testing::kMinimal;
using testing::kScenarioFile;
using testing::load;
using testing::loadValid;
using testing::testOptions;

// E1's narrow-nest arena: 5 m2 harvest area, then a 1 m trapezoid to 0.4 m.
const std::string kNarrowNest = R"(name: narrow_nest
description: "N=${robots}, ${strategy}"
parameters:
  robots: 10
  strategy: partitioned
seed: 7
control_steps: 1000
sensor_noise: 0.05
physics:
  control_step: 0.1
  substeps: 10
  gravity: 9.8
prey:
  handover_distance: 0.03
arena:
  outline: [[0, 0], [3.125, 0], [4.125, 0.6], [4.125, 1.0], [3.125, 1.6], [0, 1.6]]
  wall_height: 0.3
  wall_thickness: 0.04
  floor_ground: 0.9
zones:
  - name: source
    role: source
    ground: 0.0
    stripe: [0, 0.25]
  - name: exchange
    role: exchange
    ground: 0.5
    stripe: [2.875, 3.375]
  - name: nest
    role: nest
    ground: 0.2
    stripe: [3.875, 4.125]
  - name: marker
    ground: 0.7
    rectangle: {min: [1, 0.5], max: [1.5, 1]}
lights:
  - position: [4.125, 0.8, 0.3]
    intensity: 2
robots:
  - group: sbots
    model: tiny.urdf
    count: ${robots}
    placement: {stripe: [0.25, 2.875]}
    level_of_detail: dynamic
    controller:
      name: walker
      params: {strategy: "${strategy}", theta_max: 1000}
outputs:
  timeseries_every: 5
  interference_map: false
  interference_cell: 0.02
)";

TEST(ScenarioLoader, NarrowNestLoadsEveryValue) {
  const auto s = loadValid(kNarrowNest);
  EXPECT_EQ(s.name, "narrow_nest");
  EXPECT_EQ(s.file, kScenarioFile);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.control_steps, 1000);
  EXPECT_DOUBLE_EQ(s.sensor_noise, 0.05);
  EXPECT_DOUBLE_EQ(s.handover_distance, 0.03);
  EXPECT_DOUBLE_EQ(s.world.physics.control_step, 0.1);
  EXPECT_EQ(s.world.physics.substeps, 10);
  EXPECT_DOUBLE_EQ(s.world.physics.gravity, 9.8);
  EXPECT_DOUBLE_EQ(s.world.arena.outline.area(), 6.0);
  EXPECT_DOUBLE_EQ(s.world.arena.wall_height, 0.3);
  EXPECT_DOUBLE_EQ(s.world.arena.wall_thickness, 0.04);
  EXPECT_DOUBLE_EQ(s.world.arena.floor_ground, 0.9);
  ASSERT_EQ(s.world.lights.size(), 1u);
  EXPECT_EQ(s.world.lights[0].position, world::Vec3(4.125, 0.8, 0.3));
  EXPECT_DOUBLE_EQ(s.world.lights[0].intensity, 2);
  EXPECT_EQ(s.outputs.timeseries_every, 5);
  EXPECT_FALSE(s.outputs.interference_map);
  EXPECT_DOUBLE_EQ(s.outputs.interference_cell, 0.02);
}

TEST(ScenarioLoader, StripesAreCutFromTheArenaOutline) {
  const auto s = loadValid(kNarrowNest);
  ASSERT_EQ(s.world.zones.size(), 4u);
  const auto& z = s.world.zones;
  EXPECT_EQ(z[0].name, "source");
  EXPECT_EQ(z[0].role, world::ZoneRole::source);
  EXPECT_DOUBLE_EQ(z[0].ground, 0.0);
  EXPECT_NEAR(z[0].area.area(), 0.25 * 1.6, 1e-12);
  // 0.25 m of the 1.6 m wide part, then 0.25 m of trapezoid from 1.6 m to 1.3 m wide.
  EXPECT_EQ(z[1].role, world::ZoneRole::exchange);
  EXPECT_NEAR(z[1].area.area(), 0.25 * 1.6 + 0.25 * (1.6 + 1.3) / 2, 1e-12);
  // The last 0.25 m of the trapezoid: 0.7 m to 0.4 m wide.
  EXPECT_EQ(z[2].role, world::ZoneRole::nest);
  EXPECT_NEAR(z[2].area.area(), 0.25 * (0.7 + 0.4) / 2, 1e-12);
  EXPECT_EQ(z[3].role, world::ZoneRole::plain);
  EXPECT_NEAR(z[3].area.area(), 0.25, 1e-12);
  EXPECT_TRUE(z[3].area.contains({1.25, 0.75}));
}

TEST(ScenarioLoader, RobotGroupHasModelPlacementAndController) {
  const auto s = loadValid(kNarrowNest);
  ASSERT_EQ(s.groups.size(), 1u);
  const auto& g = s.groups[0];
  EXPECT_EQ(g.name, "sbots");
  EXPECT_EQ(g.model, SWARMSIM_TEST_DATA "/scenario/tiny.urdf");
  EXPECT_EQ(g.model_where.line, 41);
  EXPECT_EQ(g.count, 10);
  EXPECT_EQ(s.robotCount(), 10);
  EXPECT_NEAR(g.placement.area(), 2.625 * 1.6, 1e-12);
  EXPECT_EQ(g.level_of_detail, world::LevelOfDetail::dynamic);
  EXPECT_EQ(g.controller.name, "walker");
  EXPECT_EQ(g.controller.where.line, 46);
  ASSERT_EQ(g.controller.params.size(), 2u);
  EXPECT_EQ(g.controller.params[0].key, "strategy");
  EXPECT_EQ(g.controller.params[0].text, "partitioned");
  EXPECT_EQ(g.controller.params[1].text, "1000");
  EXPECT_EQ(g.controller.params_where[1].key_path, "robots[0].controller.params.theta_max");
}

TEST(ScenarioLoader, OmittedKeysTakeTheirDefaults) {
  const auto s = loadValid(kMinimal);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.control_steps, 18000);
  EXPECT_DOUBLE_EQ(s.sensor_noise, 0.1);
  EXPECT_DOUBLE_EQ(s.handover_distance, 0.02);
  EXPECT_DOUBLE_EQ(s.world.physics.control_step, 0.2);
  EXPECT_EQ(s.world.physics.substeps, 20);
  EXPECT_DOUBLE_EQ(s.world.arena.wall_height, 0.2);
  EXPECT_DOUBLE_EQ(s.world.arena.wall_thickness, 0.05);
  EXPECT_DOUBLE_EQ(s.world.arena.floor_ground, 1.0);
  EXPECT_TRUE(s.world.zones.empty());
  EXPECT_EQ(s.groups[0].level_of_detail, world::LevelOfDetail::kinematic);
  EXPECT_TRUE(s.groups[0].controller.params.empty());
  EXPECT_EQ(s.outputs.timeseries_every, 1);
  EXPECT_TRUE(s.outputs.interference_map);
  EXPECT_DOUBLE_EQ(s.outputs.interference_cell, 0.01);
}

TEST(ScenarioLoader, RectangleArenaRunsFromTheOriginToLengthAndWidth) {
  const auto s = loadValid(kMinimal);
  const auto box = s.world.arena.outline.bounds();
  EXPECT_EQ(box.min, world::Vec2(0, 0));
  EXPECT_EQ(box.max, world::Vec2(2, 1));
  EXPECT_DOUBLE_EQ(s.groups[0].placement.area(), 0.5);
}

TEST(ScenarioLoader, ParametersAreSubstitutedWholeAndInsideText) {
  const auto s = loadValid(kNarrowNest);
  EXPECT_EQ(s.description, "N=10, partitioned");
  EXPECT_EQ(s.groups[0].count, 10);
  EXPECT_EQ(s.parameters, (std::map<std::string, std::string>{{"robots", "10"},
                                                               {"strategy", "partitioned"}}));
}

TEST(ScenarioLoader, CommandLineParametersOverrideTheDefaults) {
  auto options = testOptions();
  options.parameters = {{"robots", "18"}, {"strategy", "non_partitioned"}};
  const auto s = loadValid(kNarrowNest, options);
  EXPECT_EQ(s.groups[0].count, 18);
  EXPECT_EQ(s.groups[0].controller.params[0].text, "non_partitioned");
  EXPECT_EQ(s.description, "N=18, non_partitioned");
  EXPECT_EQ(s.parameters.at("robots"), "18");
}

TEST(ScenarioLoader, SeedOptionOverridesTheFile) {
  auto options = testOptions();
  options.seed = 42;
  EXPECT_EQ(loadValid(kNarrowNest, options).seed, 42u);
}

TEST(ScenarioLoader, ResolvedYamlLoadsToTheSameDefinition) {
  auto options = testOptions();
  options.parameters = {{"robots", "18"}};
  options.seed = 3;
  const auto first = loadValid(kNarrowNest, options);
  EXPECT_EQ(first.resolved_yaml.find("${"), std::string::npos);
  const auto again = loadValid(first.resolved_yaml);
  EXPECT_EQ(again.resolved_yaml, first.resolved_yaml);
  EXPECT_EQ(again.hash, first.hash);
  EXPECT_EQ(again.seed, 3u);
  EXPECT_EQ(again.parameters, first.parameters);
  EXPECT_EQ(again.description, first.description);
  EXPECT_EQ(again.groups[0].count, 18);
  EXPECT_EQ(again.groups[0].controller.params[0].text, "partitioned");
  ASSERT_EQ(again.world.zones.size(), first.world.zones.size());
  for (std::size_t i = 0; i < first.world.zones.size(); ++i)
    EXPECT_EQ(again.world.zones[i].area.points, first.world.zones[i].area.points);
}

TEST(ScenarioLoader, SeedIsWrittenIntoResolvedYamlWhenTheFileHasNone) {
  const auto s = loadValid(kMinimal);
  EXPECT_NE(s.resolved_yaml.find("seed: 1"), std::string::npos) << s.resolved_yaml;
}

TEST(ScenarioLoader, HashChangesWithAParameterAndTheSeedOnly) {
  const auto base = loadValid(kNarrowNest);
  EXPECT_EQ(loadValid(kNarrowNest).hash, base.hash);
  auto more_robots = testOptions();
  more_robots.parameters = {{"robots", "11"}};
  EXPECT_NE(loadValid(kNarrowNest, more_robots).hash, base.hash);
  auto other_seed = testOptions();
  other_seed.seed = 8;
  EXPECT_NE(loadValid(kNarrowNest, other_seed).hash, base.hash);
}

TEST(ScenarioLoader, ModelNameIsLookedUpAlongTheModelPath) {
  std::string text = kMinimal;
  text.replace(text.find("tiny.urdf"), 9, "tiny");
  auto options = testOptions();
  options.model_path = {"/nonexistent", SWARMSIM_TEST_DATA "/scenario"};
  EXPECT_EQ(loadValid(text, options).groups[0].model, SWARMSIM_TEST_DATA "/scenario/tiny.urdf");
}

TEST(ScenarioLoader, LoadsAFile) {
  const auto result = loadScenario(SWARMSIM_TEST_DATA "/scenario/minimal.yaml", testOptions());
  ASSERT_TRUE(result) << formatAll(result.errors());
  EXPECT_EQ(result->name, "minimal");
  EXPECT_EQ(result->groups[0].model, SWARMSIM_TEST_DATA "/scenario/tiny.urdf");
}

TEST(ScenarioLoader, WithoutARegistryTheBuiltinControllersAreUsed) {
  const auto result = loadScenarioText(kMinimal, kScenarioFile, {});
  EXPECT_TRUE(testing::hasError(result, 9, 24, "robots[0].controller.name",
                                "unknown controller 'walker'"));
}

}  // namespace
}  // namespace swarmsim::scenario
