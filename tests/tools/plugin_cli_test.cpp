// Plugins through the swarmsim program: --plugin on each command that reads
// scenarios, SWARMSIM_PLUGIN_PATH, their failures as exit statuses.
#include <gtest/gtest.h>
#include <stdlib.h>

#include "tools/cli_support.h"

namespace {

using namespace cli;

const std::string kGood = TEST_PLUGIN_GOOD, kFaulty = TEST_PLUGIN_FAULTY;

// A scenario of the test plugins' (tests/plugins/libraries) in `dir`.
std::string scenario(const fs::path& dir, const std::string& controller, const std::string& more = "") {
  fs::create_directories(dir);
  const fs::path file = dir / "run.yaml";
  std::ofstream(file) << "name: cli_plugin\nseed: 3\ncontrol_steps: 40\nphysics: {control_step: 0.1}\n"
                         "arena: {rectangle: [2, 2]}\nrobots:\n  - group: walkers\n    model: footbot_study\n"
                         "    count: 2\n    placement: {rectangle: {min: [0.3, 0.3], max: [1.7, 1.7]}}\n"
                         "    controller: " << controller << "\n" << more;
  return file.string();
}

TEST(PluginCli, ListShowsAPluginsTypesUnderTheLibraryTheyComeFrom) {
  const auto result = swarmsim("list --plugin " + kGood);
  EXPECT_EQ(result.status, 0) << result.output;
  const auto at = result.output.find("plugin " + fs::canonical(kGood).string() + " (hash ");
  ASSERT_NE(at, std::string::npos) << result.output;
  EXPECT_NE(result.output.find("built against swarmsim 0.2.1):\n  controllers:\n    test_wanderer: ", at),
            std::string::npos)
      << result.output.substr(at);
  EXPECT_NE(result.output.find("  observers:\n    test_spread: ", at), std::string::npos);
  EXPECT_NE(result.output.find("        speed (number, [0, 0.3], default 0.05): wheel speed (m/s)", at),
            std::string::npos);
}

TEST(PluginCli, RunAndValidateTakePluginsFromTheCommandLineAndThePluginPath) {
  const fs::path dir = freshDirectory("plugin-run");
  const std::string file = scenario(dir, "{name: test_wanderer}");
  const auto unknown = swarmsim("validate " + file);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.output.find("unknown controller 'test_wanderer'"), std::string::npos) << unknown.output;
  EXPECT_EQ(swarmsim("validate " + file + " --plugin " + kGood).status, 0);
  const auto run = swarmsim("run " + file + " --quiet --out " + (dir / "cli").string() + " --plugin " + kGood);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(slurp(dir / "cli/metrics.json").find("\"plugins\": [\n    {\"path\": \"" +
                                                 fs::canonical(kGood).string() + "\""),
            std::string::npos);
  setenv("SWARMSIM_PLUGIN_PATH", fs::path(kGood).parent_path().string().c_str(), 1);
  const auto folder = swarmsim("run " + file + " --quiet --out " + (dir / "env").string());
  unsetenv("SWARMSIM_PLUGIN_PATH");
  // The folder holds the bad test plugins too: each is named, status 2.
  EXPECT_EQ(folder.status, 2);
  EXPECT_NE(folder.output.find("SWARMSIM_PLUGIN_PATH: " + fs::path(kGood).parent_path().string() +
                               ": plugin '"),
            std::string::npos)
      << folder.output;
  setenv("SWARMSIM_PLUGIN_PATH", ("/nowhere:" + kGood).c_str(), 1);
  const auto file_entry = swarmsim("run " + file + " --quiet --out " + (dir / "env").string());
  unsetenv("SWARMSIM_PLUGIN_PATH");
  EXPECT_EQ(file_entry.status, 2);
  EXPECT_NE(file_entry.output.find("SWARMSIM_PLUGIN_PATH: /nowhere: plugin '/nowhere' not found"),
            std::string::npos)
      << file_entry.output;
  setenv("SWARMSIM_PLUGIN_PATH", kGood.c_str(), 1);
  const auto env = swarmsim("run " + file + " --quiet --out " + (dir / "env").string());
  unsetenv("SWARMSIM_PLUGIN_PATH");
  EXPECT_EQ(env.status, 0) << env.output;
  EXPECT_EQ(slurp(dir / "env/metrics.json"), slurp(dir / "cli/metrics.json"));
  fs::remove_all(dir);
}

TEST(PluginCli, ABadPluginIsBadInputWithNothingWritten) {
  const fs::path dir = freshDirectory("plugin-bad");
  const std::string file = scenario(dir, "{name: idle}");
  const auto result = swarmsim("run " + file + " --quiet --out " + (dir / "out").string() +
                               " --plugin " + TEST_PLUGIN_OTHER_VERSION);
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("command line: --plugin: plugin '"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(PluginCli, APluginControllerThatCrashesFailsTheRunWithStatusOne) {
  const fs::path dir = freshDirectory("plugin-crash");
  const std::string file = scenario(dir, "{name: test_crasher, params: {at_step: 3}}");
  const auto result =
      swarmsim("run " + file + " --quiet --out " + (dir / "out").string() + " --plugin " + kFaulty);
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("run failed: the controller 'test_crasher' of robot 0 (group 'walkers') "
                               "crashed (SIGSEGV, a segmentation fault) at 0.2 s simulated (control step "
                               "3); no results written"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(dir / "out/metrics.json"));
  fs::remove_all(dir);
}

}  // namespace
