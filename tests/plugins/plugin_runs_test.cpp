// Runs with plugin controllers and observers: named in the scenario, their
// results in the run's files, and their failures ending the run, named.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "common/json.h"
#include "experiment/sweep.h"
#include "experiment/sweep_runner.h"
#include "plugins/plugin_test_support.h"
#include "scenario/scenario_loader.h"
#include "simulation/run.h"

namespace swarmsim::plugins {
namespace {

using testing::footbots;
using testing::TempFolder;
namespace fs = std::filesystem;

// The plugin copied next to the scenario, which names it relative to itself.
std::string besideScenario(const TempFolder& folder, const char* plugin) {
  fs::create_directories(folder.path() / "lib");
  fs::copy_file(plugin, folder.path() / "lib" / fs::path(plugin).filename(),
                fs::copy_options::overwrite_existing);
  return "lib/" + fs::path(plugin).filename().string();
}

Result<std::unique_ptr<simulation::SwarmRun>> build(Catalogue& catalogue, const std::string& file) {
  scenario::LoadOptions options;
  options.catalogue = &catalogue;
  return model::buildRun(file, options);
}

// Builds `file` and runs it into FOLDER/out, which it expects to succeed.
std::unique_ptr<simulation::SwarmRun> runOrFail(Catalogue& catalogue, const std::string& file,
                                               const TempFolder& folder) {
  auto run = build(catalogue, file);
  EXPECT_TRUE(run.ok()) << formatAll(run.errors());
  if (!run) return nullptr;
  simulation::RunOptions options;
  options.output_directory = (folder.path() / "out").string();
  const auto done = simulation::runToEnd(**run, options);
  EXPECT_TRUE(done.ok()) << formatAll(done.errors());
  return std::move(*run);
}

// FOLDER/out/metrics.json, parsed.
Json metricsOf(const TempFolder& folder) {
  const auto parsed = parseJson(readFile((folder.path() / "out/metrics.json").string()).value_or(""));
  EXPECT_TRUE(parsed.value) << parsed.error;
  return parsed.value.value_or(Json{});
}

const std::string kSpread = "observers:\n  - {type: test_spread, name: spread, params: {x: 1, y: 1}}\n";

TEST(PluginRuns, AScenarioLoadsItsPluginRelativeToItselfAndRecordsIt) {
  const TempFolder folder("relative");
  const std::string plugin = besideScenario(folder, TEST_PLUGIN_GOOD);
  const std::string file = folder.write(
      "scenario/run.yaml", footbots("../" + plugin, "{name: test_wanderer, params: {speed: 0.1}}", kSpread));
  Catalogue catalogue{behaviours::builtinControllers()};
  ASSERT_TRUE(runOrFail(catalogue, file, folder));
  ASSERT_EQ(catalogue.plugins().size(), 1u);
  const LoadedPlugin& loaded = catalogue.plugins().front();
  EXPECT_EQ(loaded.path, fs::canonical(folder.path() / plugin).string());
  const Json metrics = metricsOf(folder);
  const Json* plugins = metrics.find("plugins");
  ASSERT_NE(plugins, nullptr);
  ASSERT_EQ(plugins->items.size(), 1u);
  EXPECT_EQ(plugins->items[0].find("path")->text, loaded.path);
  EXPECT_EQ(plugins->items[0].find("hash")->text, hexHash(loaded.hash));
  EXPECT_EQ(plugins->items[0].find("built_against")->text, loaded.built_against);
  // The resolved scenario names the plugin absolutely: it runs again from
  // the run's folder.
  const auto resolved = *readFile((folder.path() / "out/scenario.resolved.yaml").string());
  EXPECT_NE(resolved.find(loaded.path), std::string::npos) << resolved;
  Catalogue again{behaviours::builtinControllers()};
  EXPECT_TRUE(build(again, (folder.path() / "out/scenario.resolved.yaml").string()).ok());
}

TEST(PluginRuns, AnObserversColumnsAndMetricsAreItsOwnUnderItsName) {
  const TempFolder folder("observer");
  const std::string file =
      folder.write("run.yaml", footbots(TEST_PLUGIN_GOOD, "{name: test_wanderer}", kSpread, 50));
  Catalogue catalogue{behaviours::builtinControllers()};
  ASSERT_TRUE(runOrFail(catalogue, file, folder));
  const Json metrics = metricsOf(folder);
  const Json* mean = metrics.find("spread.mean_distance");
  const Json* last = metrics.find("spread.final_distance");
  ASSERT_NE(mean, nullptr);
  ASSERT_NE(last, nullptr);
  // Three robots placed inside [0.3, 1.7]^2: each within 1 m of the centre.
  EXPECT_GT(mean->number, 0.05);
  EXPECT_LT(mean->number, 1.0);
  EXPECT_EQ(metrics.find("ended_early"), nullptr);

  const auto csv = *readFile((folder.path() / "out/timeseries.csv").string());
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",spread.mean_distance,spread.working"), std::string::npos) << header;
  // The last row's columns: the final distance, and the three working robots.
  const std::string last_row = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_EQ(last_row.rfind("50,", 0), 0u) << last_row;
  EXPECT_NE(last_row.find("," + jsonNumber(last->number) + ",3\n"), std::string::npos) << last_row;
}

TEST(PluginRuns, AnObserverMayEndTheRunEarlyWithAReason) {
  const TempFolder folder("early");
  const std::string file = folder.write(
      "run.yaml", footbots(TEST_PLUGIN_GOOD, "{name: test_wanderer, params: {speed: 0.2}}",
                           "observers:\n  - {type: test_spread, params: {x: 1, y: 1, stop_change: 0.02}}\n",
                           1000));
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto run = runOrFail(catalogue, file, folder);
  ASSERT_TRUE(run && run->endedEarly());
  const long steps = run->stepsDone();
  EXPECT_GT(steps, 0);
  EXPECT_LT(steps, 1000);
  const Json metrics = metricsOf(folder);
  EXPECT_EQ(metrics.find("control_steps")->number, static_cast<double>(steps));
  const Json* early = metrics.find("ended_early");
  ASSERT_NE(early, nullptr);
  EXPECT_EQ(early->find("observer")->text, "test_spread");  // its default name: the type
  EXPECT_EQ(early->find("reason")->text, "the robots moved");
  EXPECT_NEAR(early->find("time")->number, 0.1 * static_cast<double>(steps), 1e-9);
}

// The run's own results do not change when it is observed: the observer's
// columns and keys are added, nothing else moves (an object that starts
// stored in a nest keeps its first_store_time).
TEST(PluginRuns, ObservingARunChangesNothingButWhatTheObserverAdds) {
  const std::string world =
      "zones:\n  - {name: nest, role: nest, ground: 0.3, rectangle: {min: [0, 0], max: [1, 1]}}\n"
      "obstacles:\n  - {name: cube, size: [0.06, 0.06, 0.06], position: [0.5, 0.5], mass: 0.2, type: blue}\n";
  std::string without, with;
  for (const bool observed : {false, true}) {
    const TempFolder folder(observed ? "observed" : "unobserved");
    std::string text = footbots(TEST_PLUGIN_GOOD, "{name: test_wanderer}", world + (observed ? kSpread : ""), 100);
    text.replace(text.find("    controller:"), 0, "    level_of_detail: dynamic\n");
    const std::string file = folder.write("run.yaml", text);
    Catalogue catalogue{behaviours::builtinControllers()};
    ASSERT_TRUE(runOrFail(catalogue, file, folder));
    std::string metrics = *readFile((folder.path() / "out/metrics.json").string());
    std::string series = *readFile((folder.path() / "out/timeseries.csv").string());
    EXPECT_NE(metrics.find("\"first_store_time\": 0.10000000000000001"), std::string::npos) << metrics;
    if (observed) {  // take out what the observer adds
      for (const char* key : {"  \"spread.mean_distance\"", "  \"spread.final_distance\""}) {
        const auto at = metrics.find(key);
        ASSERT_NE(at, std::string::npos);
        metrics.erase(at, metrics.find('\n', at) + 1 - at);
      }
      std::string kept;
      std::istringstream lines(series);
      for (std::string line; std::getline(lines, line);) {
        for (int k = 0; k < 2; ++k) line.erase(line.rfind(','));
        kept += line + "\n";
      }
      series = kept;
    }
    const auto hash = metrics.find("  \"scenario_hash\"");  // the scenarios differ in their observers
    metrics.erase(hash, metrics.find('\n', hash) + 1 - hash);
    (observed ? with : without) = metrics + series;
  }
  EXPECT_EQ(with, without);
}

TEST(PluginRuns, AScenarioMustNameThePluginsItUses) {
  const TempFolder folder("unnamed");
  const std::string naming = folder.write("naming.yaml", footbots(TEST_PLUGIN_GOOD, "{name: test_wanderer}"));
  const std::string unnamed = folder.write("unnamed.yaml", footbots("", "{name: test_wanderer}"));
  Catalogue catalogue{behaviours::builtinControllers()};
  ASSERT_TRUE(build(catalogue, naming).ok());  // loads the plugin...
  const auto run = build(catalogue, unnamed);  // ...which this one does not name
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.errors().front().format(),
            unnamed + ":12:24: robots[0].controller.name: controller 'test_wanderer' comes from plugin " +
                fs::canonical(TEST_PLUGIN_GOOD).string() +
                ", which this scenario does not name: add it to the scenario's plugins, or load it with "
                "--plugin");
  Catalogue with_plugin{behaviours::builtinControllers()};  // loaded for every scenario, as --plugin does
  ASSERT_TRUE(with_plugin.loadForEveryScenario({TEST_PLUGIN_GOOD}).ok());
  EXPECT_TRUE(build(with_plugin, unnamed).ok());
}

TEST(PluginRuns, RunsWithPluginsRepeatBitForBit) {
  const TempFolder folder("repeat");
  const std::string file =
      folder.write("run.yaml", footbots(TEST_PLUGIN_GOOD, "{name: test_wanderer}", kSpread, 200));
  std::string first;
  for (int k = 0; k < 2; ++k) {
    Catalogue catalogue{behaviours::builtinControllers()};
    ASSERT_TRUE(runOrFail(catalogue, file, folder));
    const std::string both = *readFile((folder.path() / "out/metrics.json").string()) +
                             *readFile((folder.path() / "out/timeseries.csv").string());
    if (k == 0) first = both;
    else EXPECT_EQ(both, first);
  }
}

TEST(PluginRuns, ABadPluginInAScenarioIsLocatedAtItsEntry) {
  const TempFolder folder("bad");
  const std::string file = folder.write("run.yaml", footbots("lib/missing.so", "{name: test_wanderer}"));
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto run = build(catalogue, file);
  ASSERT_FALSE(run.ok());
  // One error: the plugin's controller is not reported unknown as well.
  ASSERT_EQ(run.errors().size(), 1u) << formatAll(run.errors());
  EXPECT_EQ(run.errors().front().format(),
            file + ":5:11: plugins[0]: plugin '" + (folder.path() / "lib/missing.so").string() +
                "' not found (looked for " + (folder.path() / "lib/missing.so").string() +
                "); build it first, or correct the path (relative to the scenario file)");
}

TEST(PluginRuns, AnUnknownObserverListsTheValidOnes) {
  const TempFolder folder("unknown-observer");
  const std::string file = folder.write(
      "run.yaml", footbots(TEST_PLUGIN_GOOD, "{name: test_wanderer}", "observers:\n  - {type: spreed}\n"));
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto run = build(catalogue, file);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.errors().front().format(),
            file + ":14:12: observers[0].type: unknown observer 'spreed'; valid: test_spread");
}

// A run whose controller or observer throws fails, naming which, the robot,
// its group and the time, and leaves no metrics.json.
void expectFailure(const std::string& controller, const std::string& more, const std::string& message) {
  const TempFolder folder("throws");
  const std::string file = folder.write("run.yaml", footbots(TEST_PLUGIN_FAULTY, controller, more));
  Catalogue catalogue{behaviours::builtinControllers()};
  auto run = build(catalogue, file);
  ASSERT_TRUE(run.ok()) << formatAll(run.errors());
  simulation::RunOptions options;
  options.output_directory = (folder.path() / "out").string();
  const auto result = simulation::runToEnd(**run, options);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.errors().front().format(), file + ": " + message);
  EXPECT_FALSE(fs::exists(folder.path() / "out/metrics.json"));
}

TEST(PluginRuns, AControllerThatThrowsEndsTheRunNamingIt) {
  expectFailure("{name: test_thrower, params: {at_step: 5}}", "",
                "run failed: the controller 'test_thrower' of robot 0 (group 'walkers') threw at 0.4 s "
                "simulated (control step 5): the test controller gives up; no results written");
}

TEST(PluginRuns, AnObserverThatThrowsEndsTheRunNamingIt) {
  expectFailure("{name: idle}", "observers:\n  - {type: test_throwing_observer, name: fussy, params: {at_step: 3}}\n",
                "run failed: the observer 'fussy' (test_throwing_observer of plugin " +
                    fs::canonical(TEST_PLUGIN_FAULTY).string() +
                    ") threw after control step 3 (0.3 s simulated): the test observer gives up; no "
                    "results written");
}

// Builds and runs `file` into FOLDER/out with `options`, in a death test's
// child: exit status 3 if it does not build, 4 if the run returns.
[[noreturn]] void runInChild(const std::string& file, const TempFolder& folder, simulation::RunOptions options) {
  Catalogue catalogue{behaviours::builtinControllers()};
  auto run = build(catalogue, file);
  if (!run) std::_Exit(3);
  options.output_directory = (folder.path() / "out").string();
  (void)simulation::runToEnd(**run, options);
  std::_Exit(4);
}

TEST(PluginRunsDeathTest, AControllerThatCrashesEndsTheRunWithStatusOneNamingIt) {
  const TempFolder folder("crash");
  const std::string file =
      folder.write("run.yaml", footbots(TEST_PLUGIN_FAULTY, "{name: test_crasher, params: {at_step: 5}}"));
  const std::string video = folder.write("out/video.mp4", "frames");
  simulation::RunOptions options;
  options.discard_on_failure = {video};
  EXPECT_EXIT(runInChild(file, folder, options), ::testing::ExitedWithCode(1),
      "run failed: the controller 'test_crasher' of robot 0 \\(group 'walkers'\\) crashed \\(SIGSEGV, a "
      "segmentation fault\\) at 0.4 s simulated \\(control step 5\\); no results written");
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(folder.path() / "out/metrics.json"));
}

TEST(PluginRuns, AControllerWhoseConstructorThrowsIsRefusedBeforeTheRun) {
  const TempFolder folder("make-throws");
  const std::string file =
      folder.write("run.yaml", footbots(TEST_PLUGIN_FAULTY, "{name: test_thrower, params: {at_step: 0}}"));
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto run = build(catalogue, file);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.errors().front().format(),
            file + ":12:24: robots[0].controller.name: the controller 'test_thrower' of robot 0 (group "
                   "'walkers') could not be made: the test controller gives up");
}

TEST(PluginRunsDeathTest, AControllerWhoseConstructorCrashesIsNamed) {
  const TempFolder folder("make-crashes");
  const std::string file =
      folder.write("run.yaml", footbots(TEST_PLUGIN_FAULTY, "{name: test_crasher, params: {at_step: 0}}"));
  EXPECT_EXIT(runInChild(file, folder, {}), ::testing::ExitedWithCode(1),
      "run failed: the controller 'test_crasher' of robot 0 \\(group 'walkers'\\) crashed \\(SIGSEGV");
}

TEST(PluginRunsDeathTest, AControllerThatHangsIsNamedWhenTheWallTimeLimitEndsTheRun) {
  const TempFolder folder("hang");
  const std::string file =
      folder.write("run.yaml", footbots(TEST_PLUGIN_FAULTY, "{name: test_hanger, params: {at_step: 2}}"));
  simulation::RunOptions options;
  options.limits.wall_seconds = 0.2;
  options.hung_grace = 0.1;
  EXPECT_EXIT(runInChild(file, folder, options), ::testing::ExitedWithCode(1),
      "inside one control step or observer that has not returned; no results written\nit is inside the "
      "controller 'test_hanger' of robot 0 \\(group 'walkers'\\)");
}

TEST(PluginSweepsOfFaults, ARunWhoseControllerThrowsFailsAloneInASweep) {
  const TempFolder folder("sweep-throws");
  folder.write("run.yaml",
               footbots(TEST_PLUGIN_FAULTY, "{name: test_thrower, params: {at_step: \"${at}\"}}", "", 20)
                   .replace(0, 0, "parameters: {at: 5}\n"));
  folder.write("sweep.yaml", "name: throws\nscenarios: [run.yaml]\ngrid: {at: [5, 1000]}\nrepetitions: 1\n");
  Catalogue catalogue{behaviours::builtinControllers()};
  auto sweep = experiment::loadSweep((folder.path() / "sweep.yaml").string(), &catalogue);
  ASSERT_TRUE(sweep.ok()) << formatAll(sweep.errors());
  experiment::SweepOptions options;
  options.out = (folder.path() / "out").string();
  options.catalogue = &catalogue;
  const auto summary = experiment::runSweep(*sweep, options);
  ASSERT_TRUE(summary.ok()) << formatAll(summary.errors());
  EXPECT_EQ(summary->done, 1);
  EXPECT_EQ(summary->failed, 1);
  const std::string index = readFile((folder.path() / "out/index.csv").string()).value_or("");
  EXPECT_NE(index.find("exit status 1: " + (folder.path() / "run.yaml").string() +
                       ": run failed: the controller 'test_thrower' of robot 0 (group 'walkers') threw at "
                       "0.4 s simulated (control step 5): the test controller gives up; no results written"),
            std::string::npos)
      << index;
}

}  // namespace
}  // namespace swarmsim::plugins
