// Every kind of bad input gives a diagnostic at the right line, column and
// key path. The documents are kMinimal (9 lines) with one change.
#include <gtest/gtest.h>

#include "scenario/scenario_test_support.h"

namespace swarmsim::scenario {
namespace {

using testing::hasError;
using testing::kMinimal;
using testing::kScenarioFile;
using testing::load;
using testing::testOptions;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// kMinimal with another placement region; the value starts at 8:16.
std::string withPlacement(const std::string& region) {
  return replaced(kMinimal, "{stripe: [0, 0.5]}", region);
}

TEST(ScenarioErrors, UnknownKeyIsLocatedAtTheKeyAndListsTheValidOnes) {
  EXPECT_TRUE(hasError(load(kMinimal + "colour: red\n"), 10, 1, "colour",
                       "unknown key 'colour'; valid: name, description, parameters, seed"));
  EXPECT_TRUE(hasError(load(kMinimal + "physics:\n  substep: 10\n"), 11, 3, "physics.substep",
                       "valid: control_step, substeps, gravity"));
}

TEST(ScenarioErrors, WrongTypeIsLocatedAtTheValue) {
  EXPECT_TRUE(hasError(load(replaced(kMinimal, "count: 3", "count: many")), 7, 12,
                       "robots[0].count", "expected an integer, got 'many'"));
  EXPECT_TRUE(hasError(load(kMinimal + "description: [a, b]\n"), 10, 14, "description",
                       "expected a string, got a list"));
  EXPECT_TRUE(hasError(load(kMinimal + "outputs: {interference_map: yes}\n"), 10, 29,
                       "outputs.interference_map", "expected true or false, got 'yes'"));
}

TEST(ScenarioErrors, OutOfRangeNamesTheRange) {
  EXPECT_TRUE(hasError(load(kMinimal + "sensor_noise: 1.5\n"), 10, 15, "sensor_noise",
                       "expected a value in [0, 1], got 1.5"));
  EXPECT_TRUE(hasError(load(kMinimal + "physics: {control_step: 0}\n"), 10, 25,
                       "physics.control_step", "expected a value in (0, 10], got 0"));
  EXPECT_TRUE(hasError(load(kMinimal + "control_steps: 0\n"), 10, 16, "control_steps",
                       "expected a value >= 1, got 0"));
}

TEST(ScenarioErrors, MissingRequiredKeyIsLocatedAtItsMapping) {
  const std::string without_name = kMinimal.substr(kMinimal.find('\n') + 1);
  EXPECT_TRUE(hasError(load(without_name), 1, 1, "name", "missing required key 'name'"));
  EXPECT_TRUE(hasError(load(replaced(kMinimal, "    count: 3\n", "")), 5, 5, "robots[0].count",
                       "missing required key 'count'"));
}

TEST(ScenarioErrors, KeyGivenTwiceIsLocatedAtTheSecond) {
  EXPECT_TRUE(hasError(load(kMinimal + "seed: 2\nseed: 3\n"), 11, 1, "seed",
                       "key 'seed' is given twice"));
}

TEST(ScenarioErrors, UndefinedParameterIsLocatedAtItsScalar) {
  const auto text = replaced(kMinimal, "count: 3", "count: ${robot}") + "parameters: {robots: 3}\n";
  EXPECT_TRUE(hasError(load(text), 7, 12, "robots[0].count",
                       "undefined parameter 'robot'; declared: robots"));
}

TEST(ScenarioErrors, UnterminatedParameterIsAnError) {
  EXPECT_TRUE(hasError(load(kMinimal + "description: a ${b\n"), 10, 14, "description",
                       "'${' without a closing '}'"));
}

TEST(ScenarioErrors, ParameterValuesCannotHoldParameters) {
  EXPECT_TRUE(hasError(load(kMinimal + "parameters: {a: \"x${b}\"}\n"), 10, 17, "parameters.a",
                       "cannot contain '${'"));
  auto options = testOptions();
  options.parameters = {{"a", "${a}"}};
  const auto result = load(kMinimal + "parameters: {a: 1}\n", options);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.errors()[0].format(),
            "command line: --param a: a parameter value cannot contain '${'");
}

TEST(ScenarioErrors, UnknownCommandLineParameterIsLocatedOnTheCommandLine) {
  auto options = testOptions();
  options.parameters = {{"robot", "3"}};
  const auto result = load(kMinimal, options);
  ASSERT_FALSE(result);
  const auto& where = result.errors()[0].where;
  EXPECT_EQ(where.file, "command line");
  EXPECT_EQ(where.key_path, "--param robot");
  EXPECT_EQ(result.errors()[0].format(),
            "command line: --param robot: unknown parameter 'robot'; declared: (none)");
}

TEST(ScenarioErrors, UnknownControllerListsTheValidNames) {
  EXPECT_TRUE(hasError(load(replaced(kMinimal, "name: walker", "name: walkr")), 9, 24,
                       "robots[0].controller.name", "unknown controller 'walkr'; valid: walker"));
}

TEST(ScenarioErrors, ControllerParameterIsCheckedByItsTypeAtItsKey) {
  const auto text =
      replaced(kMinimal, "{name: walker}", "{name: walker, params: {theta_max: 2000, speed: 1}}");
  const auto result = load(text);
  EXPECT_TRUE(hasError(result, 9, 41, "robots[0].controller.params.theta_max",
                       "value 2000 is outside [0, 1000]"));
  EXPECT_TRUE(hasError(result, 9, 58, "robots[0].controller.params.speed",
                       "unknown parameter 'speed'; valid: theta_max, strategy"));
}

TEST(ScenarioErrors, BadRegionsAreLocated) {
  EXPECT_TRUE(hasError(load(withPlacement("{stripe: [0.5, 0]}")), 8, 25,
                       "robots[0].placement.stripe", "x_from must be below x_to"));
  EXPECT_TRUE(hasError(load(withPlacement("{stripe: [3, 4]}")), 8, 25,
                       "robots[0].placement.stripe", "does not overlap the arena"));
  EXPECT_TRUE(hasError(load(withPlacement("{polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]}")), 8,
                       26, "robots[0].placement.polygon", "not simple"));
  EXPECT_TRUE(hasError(load(withPlacement("{polygon: [[0, 0], [1, 1]]}")), 8, 26,
                       "robots[0].placement.polygon", "at least 3 points, got 2"));
  EXPECT_TRUE(hasError(load(withPlacement("{rectangle: {min: [1, 0], max: [0, 1]}}")), 8, 28,
                       "robots[0].placement.rectangle", "min must be below max"));
  EXPECT_TRUE(hasError(load(withPlacement("{circle: {centre: [1, 0.5], radius: 0}}")), 8, 52,
                       "robots[0].placement.circle.radius", "must be above 0"));
  EXPECT_TRUE(hasError(load(withPlacement("{circle: {radius: 0.2}}")), 8, 25,
                       "robots[0].placement.circle.centre", "missing required key"));
  EXPECT_TRUE(hasError(load(withPlacement("{}")), 8, 16, "robots[0].placement",
                       "expected one of stripe, rectangle, circle, polygon"));
  EXPECT_TRUE(hasError(load(withPlacement("{stripe: [0, 1], rectangle: {min: [0, 0], max: [1, 1]}}")),
                       8, 44, "robots[0].placement.rectangle", "give only one of"));
  EXPECT_TRUE(hasError(load(withPlacement("{stripe: [0, 1, 2]}")), 8, 25,
                       "robots[0].placement.stripe", "expected 2 coordinates, got 3"));
}

TEST(ScenarioErrors, StripeThatSplitsTheArenaIsAnError) {
  // A C-shaped arena open towards +x: beyond x = 1 it has two arms.
  const auto text = replaced(replaced(kMinimal, "rectangle: [2, 1]",
                                      "outline: [[0, 0], [3, 0], [3, 0.4], [1, 0.4], [1, 0.6], "
                                      "[3, 0.6], [3, 1], [0, 1]]"),
                             "[0, 0.5]", "[2, 3]");
  EXPECT_TRUE(hasError(load(text), 8, 25, "robots[0].placement.stripe", "separate pieces"));
}

TEST(ScenarioErrors, ZoneNamesAreUnique) {
  const auto text = kMinimal +
                    "zones:\n"
                    "  - {name: a, ground: 0, stripe: [0, 1]}\n"
                    "  - {name: a, ground: 1, stripe: [1, 2]}\n";
  EXPECT_TRUE(hasError(load(text), 12, 12, "zones[1].name", "already used by zones[0].name"));
}

TEST(ScenarioErrors, OnlyASourceGivesPreyOfAType) {
  const auto text = kMinimal +
                    "zones:\n"
                    "  - {name: blue, role: source, prey: blue, ground: 0, stripe: [0, 1]}\n"
                    "  - {name: nest, role: nest, prey: red, ground: 1, stripe: [1, 2]}\n";
  EXPECT_TRUE(hasError(load(text), 12, 36, "zones[1].prey", "zone 'nest' is not a source"));
  EXPECT_EQ(testing::loadValid(kMinimal + "zones:\n  - {name: blue, role: source, prey: blue, ground: 0, stripe: [0, 1]}\n")
                .world.zones[0].prey,
            "blue");
}

TEST(ScenarioErrors, MissingModelFileNamesThePathsTried) {
  EXPECT_TRUE(hasError(load(replaced(kMinimal, "tiny.urdf", "absent.urdf")), 6, 12,
                       "robots[0].model", "tried " SWARMSIM_TEST_DATA "/scenario/absent.urdf"));
  auto options = testOptions();
  options.model_path = {"/nonexistent"};
  const auto result = load(replaced(kMinimal, "tiny.urdf", "absent"), options);
  EXPECT_TRUE(hasError(result, 6, 12, "robots[0].model",
                       "model 'absent' not found; tried /nonexistent/absent.urdf, "));
  EXPECT_TRUE(hasError(result, 6, 12, "robots[0].model", "models/urdf/absent.urdf"));
}

TEST(ScenarioErrors, YamlSyntaxErrorIsLocated) {
  EXPECT_TRUE(hasError(load("name: a\nseed: [1, 2]]\n"), 2, 13, "", "illegal flow end"));
}

TEST(ScenarioErrors, DocumentMustBeAMapping) {
  EXPECT_TRUE(hasError(load("- a\n"), 1, 1, "", "expected a mapping of scenario keys"));
  EXPECT_TRUE(hasError(load(""), 0, 0, "", "expected a mapping of scenario keys"));
}

TEST(ScenarioErrors, RobotsNeedAtLeastOneGroup) {
  const auto text = kMinimal.substr(0, kMinimal.find("robots:")) + "robots: []\n";
  EXPECT_TRUE(hasError(load(text), 4, 9, "robots", "expected at least one robot group"));
}

TEST(ScenarioErrors, SeveralErrorsAreReportedTogether) {
  const auto result = load(replaced(kMinimal, "count: 3", "count: -1") + "sensor_noise: 2\n");
  EXPECT_TRUE(hasError(result, 7, 12, "robots[0].count", "[0, 100000]"));
  EXPECT_TRUE(hasError(result, 10, 15, "sensor_noise", "[0, 1]"));
}

TEST(ScenarioErrors, DiagnosticFormatIsFileLineColumnKeyPathMessage) {
  const auto result = load(kMinimal + "sensor_noise: 1.5\n");
  ASSERT_FALSE(result);
  EXPECT_EQ(result.errors()[0].format(),
            kScenarioFile + ":10:15: sensor_noise: expected a value in [0, 1], got 1.5");
}

TEST(ScenarioErrors, UnreadableFileIsAnError) {
  const auto result = loadScenario("/nonexistent/scenario.yaml", testOptions());
  ASSERT_FALSE(result);
  EXPECT_EQ(result.errors()[0].format(),
            "/nonexistent/scenario.yaml: cannot read the scenario file");
}

}  // namespace
}  // namespace swarmsim::scenario
