// Sweep files: the runs they expand to, their seeds, and every kind of bad
// input located at file, line, column and key.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "experiment/experiment_test_support.h"

namespace swarmsim::experiment {
namespace {

using testing::dataFile;
using testing::loadValid;
using testing::testCatalogue;

// What a run is, whatever order the grid lists its axes in.
using RunKey = std::tuple<std::string, std::map<std::string, std::string>, long>;

std::map<RunKey, std::uint64_t> seedsByRun(const SweepDefinition& sweep) {
  std::map<RunKey, std::uint64_t> out;
  for (const auto& run : sweep.runs()) {
    std::map<std::string, std::string> point(run.grid_point.begin(), run.grid_point.end());
    out[{run.scenario->name, point, run.repetition}] = run.seed;
  }
  return out;
}

TEST(SweepRuns, ExpandScenariosThenGridPointsLastAxisFastestThenRepetitions) {
  const auto sweep = loadValid("seeds.yaml");
  const auto runs = sweep.runs();
  ASSERT_EQ(runs.size(), 8u);  // 2 robots x 2 strategies x 2 repetitions
  EXPECT_EQ(runs[0].id, "small_nest/robots=2,strategy=partitioned/rep-000");
  EXPECT_EQ(runs[1].id, "small_nest/robots=2,strategy=partitioned/rep-001");
  EXPECT_EQ(runs[2].id, "small_nest/robots=2,strategy=non_partitioned/rep-000");
  EXPECT_EQ(runs[7].id, "small_nest/robots=3,strategy=non_partitioned/rep-001");
  EXPECT_EQ(runs[2].parameters.at("strategy"), "non_partitioned");
  EXPECT_EQ(runs[2].parameters.at("robots"), "2");
  EXPECT_EQ(runs[2].repetition, 0);
  EXPECT_EQ(sweep.scenarios.at(0).file, dataFile("small_nest.yaml"));
}

TEST(SweepRuns, ARangeAxisIncludesBothEnds) {
  const auto sweep = loadValid("range_axis.yaml");
  ASSERT_EQ(sweep.grid.size(), 2u);
  EXPECT_EQ(sweep.grid[0].values, (std::vector<std::string>{"2", "3", "4"}));
  EXPECT_EQ(sweep.grid[1].values, (std::vector<std::string>{"100", "150", "200"}));
  const auto runs = sweep.runs();
  ASSERT_EQ(runs.size(), 9u);
  EXPECT_EQ(runs[1].id, "small_nest/robots=2,control_steps=150/rep-000");
}

TEST(SweepSeeds, EveryRunHasItsOwnSeed) {
  const auto runs = loadValid("seeds.yaml").runs();
  std::set<std::uint64_t> seeds;
  std::set<std::string> ids;
  for (const auto& run : runs) {
    seeds.insert(run.seed);
    ids.insert(run.id);
    EXPECT_LT(run.seed, std::uint64_t{1} << 63) << run.id;  // a valid --seed
  }
  EXPECT_EQ(seeds.size(), runs.size());
  EXPECT_EQ(ids.size(), runs.size());
}

TEST(SweepSeeds, LoadingTheSameFileTwiceGivesTheSameRuns) {
  const auto first = loadValid("seeds.yaml"), second = loadValid("seeds.yaml");
  const auto a = first.runs(), b = second.runs();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].seed, b[i].seed) << a[i].id;
    EXPECT_EQ(a[i].parameters, b[i].parameters) << a[i].id;
  }
  EXPECT_EQ(first.hash, second.hash);
}

TEST(SweepSeeds, DependOnParameterValuesNotOnTheOrderOfGridAxes) {
  const auto straight = seedsByRun(loadValid("seeds.yaml"));
  const auto swapped = seedsByRun(loadValid("seeds_swapped.yaml"));
  ASSERT_EQ(straight.size(), 8u);
  EXPECT_EQ(straight, swapped);
  EXPECT_EQ(loadValid("seeds_swapped.yaml").runs()[0].id,
            "small_nest/strategy=partitioned,robots=2/rep-000");
}

TEST(SweepSeeds, AnotherBaseSeedChangesEveryRunsSeed) {
  const auto base7 = seedsByRun(loadValid("seeds.yaml"));
  const auto base8 = seedsByRun(loadValid("seeds_other_base.yaml"));
  ASSERT_EQ(base7.size(), base8.size());
  std::set<std::uint64_t> seeds7;
  for (const auto& [run, seed] : base7) seeds7.insert(seed);
  for (const auto& [run, seed] : base8) {
    EXPECT_NE(seed, base7.at(run));
    EXPECT_FALSE(seeds7.contains(seed));
  }
  EXPECT_NE(loadValid("seeds.yaml").hash, loadValid("seeds_other_base.yaml").hash);
}

TEST(SweepSeeds, RunSeedMixesEveryPart) {
  const std::map<std::string, std::string> values{{"robots", "2"}, {"strategy", "partitioned"}};
  const auto seed = runSeed(7, "small_nest", values, 0);
  EXPECT_EQ(seed, runSeed(7, "small_nest", values, 0));
  EXPECT_NE(seed, runSeed(8, "small_nest", values, 0));
  EXPECT_NE(seed, runSeed(7, "wide_nest", values, 0));
  EXPECT_NE(seed, runSeed(7, "small_nest", values, 1));
  EXPECT_NE(seed, runSeed(7, "small_nest", {{"robots", "3"}, {"strategy", "partitioned"}}, 0));
  // A value that moves from one parameter to another is another run.
  EXPECT_NE(runSeed(7, "s", {{"a", "1"}, {"b", "2"}}, 0), runSeed(7, "s", {{"a", "2"}, {"b", "1"}}, 0));
}

// Success when one diagnostic is at this place of tests/data/experiment/`file`
// and its message contains every one of `texts`.
::testing::AssertionResult hasError(const std::string& file, int line, int column,
                                    const std::string& key_path,
                                    std::initializer_list<std::string> texts) {
  const auto result = loadSweep(dataFile(file), &testCatalogue());
  if (result) return ::testing::AssertionFailure() << file << " loaded";
  for (const auto& d : result.errors()) {
    if (d.where.file != dataFile(file) || d.where.line != line || d.where.column != column ||
        d.where.key_path != key_path)
      continue;
    bool all = true;
    for (const auto& text : texts) all = all && d.message.find(text) != std::string::npos;
    if (all) return ::testing::AssertionSuccess();
  }
  std::string wanted;
  for (const auto& text : texts) wanted += " '" + text + "'";
  return ::testing::AssertionFailure() << "no error at " << line << ":" << column << " "
                                       << key_path << " containing" << wanted << "; got:\n"
                                       << formatAll(result.errors());
}

TEST(SweepErrors, AnUndeclaredParameterIsLocatedAtItsGridKeyAndListsTheDeclaredOnes) {
  EXPECT_TRUE(hasError("undeclared_parameter.yaml", 5, 3, "grid.speed",
                       {"parameter 'speed' is not declared by", "narrow_nest.yaml",
                        "(declared: blind, control_steps, dead, fault_at, level_of_detail, robots, strategy, weak)"}));
}

TEST(SweepErrors, AnEmptyGridIsRefused) {
  EXPECT_TRUE(hasError("empty_grid.yaml", 3, 7, "grid", {"the grid is empty"}));
}

TEST(SweepErrors, AGridAxisWithoutValuesIsRefused) {
  EXPECT_TRUE(hasError("empty_axis.yaml", 5, 13, "grid.strategy",
                       {"the grid needs at least one value here"}));
}

TEST(SweepErrors, EveryBadAxisIsReportedNotOnlyTheFirst) {
  EXPECT_TRUE(hasError("two_bad_axes.yaml", 4, 3, "grid.robts", {"parameter 'robts' is not declared"}));
  EXPECT_TRUE(hasError("two_bad_axes.yaml", 5, 13, "grid.strategy",
                       {"the grid needs at least one value here"}));
}

TEST(SweepErrors, AValueTheScenarioRefusesIsLocatedAtThatValueWithTheScenariosMessage) {
  EXPECT_TRUE(hasError("wrong_type.yaml", 4, 15, "grid.robots[1]",
                       {"robots=two is refused by", "narrow_nest.yaml",
                        "robots[0].count: expected an integer, got 'two'"}));
}

TEST(SweepErrors, EachBadValueOfAnAxisIsLocatedAtItself) {
  EXPECT_TRUE(hasError("list_in_axis.yaml", 4, 12, "grid.robots[0]",
                       {"expected a number, string or boolean, got a list"}));
  EXPECT_TRUE(hasError("list_in_axis.yaml", 4, 17, "grid.robots[1]", {"robots=two is refused by"}));
}

TEST(SweepErrors, AnUnknownKeyIsLocatedAtTheKeyAndListsTheValidOnes) {
  EXPECT_TRUE(hasError("unknown_key.yaml", 6, 1, "repetition",
                       {"unknown key 'repetition'; valid: name, description, scenarios"}));
}

TEST(SweepErrors, AScenarioThatDoesNotLoadIsLocatedAtItsItem) {
  EXPECT_TRUE(hasError("missing_scenario.yaml", 4, 5, "scenarios[1]",
                       {dataFile("no_such_scenario.yaml"), "does not load"}));
}

TEST(SweepErrors, TwoScenariosWithTheSameNameAreRefused) {
  EXPECT_TRUE(hasError("same_name.yaml", 4, 5, "scenarios[1]",
                       {"a second scenario named 'small_nest'"}));
}

TEST(SweepErrors, FixedParametersAreCheckedLikeGridValues) {
  EXPECT_TRUE(hasError("bad_fixed.yaml", 4, 11, "parameters.robots",
                       {"robots=two is refused by", "expected an integer, got 'two'"}));
  EXPECT_TRUE(hasError("bad_fixed.yaml", 5, 3, "parameters.speed",
                       {"parameter 'speed' is not declared by"}));
  EXPECT_TRUE(hasError("bad_fixed.yaml", 8, 3, "grid.strategy",
                       {"'strategy' is also fixed under 'parameters'"}));
}

TEST(SweepErrors, ARangeValueTheScenarioRefusesIsLocatedAtTheRange) {
  EXPECT_TRUE(hasError("range_axis_refused.yaml", 4, 11, "grid.robots",
                       {"robots=2.5 is refused by", "expected an integer, got '2.5'"}));
}

TEST(SweepErrors, AMissingSweepFileIsAFileError) {
  const auto result = loadSweep(dataFile("no_such_sweep.yaml"));
  ASSERT_FALSE(result);
  EXPECT_EQ(result.errors().front().where.file, dataFile("no_such_sweep.yaml"));
  EXPECT_NE(result.errors().front().message.find("cannot read"), std::string::npos);
}

TEST(SweepErrors, AControllerOnlyTheGivenRegistryHasIsFoundThere) {
  EXPECT_TRUE(loadSweep(dataFile("crash.yaml"), &testCatalogue()));
  EXPECT_FALSE(loadSweep(dataFile("crash.yaml")));  // "crasher" is not built in
}

}  // namespace
}  // namespace swarmsim::experiment
