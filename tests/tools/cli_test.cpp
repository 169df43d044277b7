// The swarmsim program end to end: exit status, messages and files.
#include <gtest/gtest.h>

#include "tools/cli_support.h"

namespace {

using namespace cli;

TEST(Cli, AMalformedScenarioGivesALocatedErrorAndStatusTwo) {
  const auto result = swarmsim("validate " SWARMSIM_TEST_DATA "/cli/unknown_key.yaml");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("unknown_key.yaml:4:3: arena.wall_hieght:"), std::string::npos)
      << result.output;
}

TEST(Cli, ValidateTellsWhatBodyAModelMakesOrWhereItIsWrong) {
  for (const auto* model : {"rover", "round_caster", "arm5", "mesh_wheels"}) {
    const auto result = swarmsim("validate " SWARMSIM_SOURCE_DIR "/models/urdf/generic/" + std::string(model) + ".urdf");
    EXPECT_EQ(result.status, 0) << result.output;
    EXPECT_NE(result.output.find(": ok (robot " + std::string(model) + ", "), std::string::npos) << result.output;
  }
  const auto arm = swarmsim("validate " SWARMSIM_SOURCE_DIR "/models/urdf/generic/arm5.urdf");
  EXPECT_NE(arm.output.find("2.201 kg, links and joints: 6 rigid parts, 5 movable joints, fixed to the world"),
            std::string::npos)
      << arm.output;
  const auto floating = swarmsim("validate " SWARMSIM_TEST_DATA "/cli/floating_joint.urdf");
  EXPECT_EQ(floating.status, 2);
  EXPECT_NE(floating.output.find("floating_joint.urdf:5:3: joint 'free' is floating"), std::string::npos)
      << floating.output;
}

TEST(Cli, AnUndeclaredParameterIsRefusedAndNothingIsWritten) {
  const fs::path out = freshDirectory("bad-param");
  const auto result = swarmsim("run " + kNarrow + " --param robts=3 --out " + out.string());
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("robts"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, RobotsThatDoNotFitAreBadInputLocatedAtThePlacement) {
  const auto result = swarmsim("validate " + kNarrow + " --param robots=5000");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("narrow_nest.yaml:35:16: robots[0].placement: cannot place robot"),
            std::string::npos)
      << result.output;
}

// An hour of E1 in a tenth of a second: the run stops itself, says why and
// where, and leaves no metrics.json to pass for a finished run.
TEST(Cli, ARunOverItsTimeLimitStopsWithStatusOneAndNoResults) {
  const fs::path out = freshDirectory("time-limit");
  const auto result = swarmsim("run " + kNarrow + " --no-video --quiet --time-limit 0.1 --out " + out.string());
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.output.find("narrow_nest.yaml: run stopped: the wall-time limit of 0.1 s is reached at "),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
  EXPECT_EQ(swarmsim("run " + kNarrow + " --time-limit 0").status, 2);
  EXPECT_EQ(swarmsim("run " + kNarrow + " --memory-limit lots").status, 2);
}

TEST(Cli, BadCommandLinesAreRefusedWithUsage) {
  EXPECT_EQ(swarmsim("fly").status, 2);
  EXPECT_EQ(swarmsim("run").status, 2);
  EXPECT_EQ(swarmsim("run " + kNarrow + " --seed minus-one").status, 2);
  const auto help = swarmsim("run --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("--param NAME=VALUE"), std::string::npos);
}

// Each command takes its own options only; a refusal names the word and
// shows the command's usage.
TEST(Cli, ARefusedWordIsNamedWithTheCommandsUsage) {
  const auto starts = [](const Outcome& o, const std::string& text) {
    return o.status == 2 && o.output.rfind(text, 0) == 0;
  };
  EXPECT_TRUE(starts(swarmsim("fly"), "swarmsim: unknown command 'fly'\n\nusage: swarmsim COMMAND [ARGS]\n"));
  const auto bogus = swarmsim("run " + kNarrow + " --bogus");
  EXPECT_TRUE(starts(bogus, "swarmsim: unexpected argument '--bogus'\n\nusage: swarmsim run SCENARIO")) << bogus.output;
  EXPECT_TRUE(starts(swarmsim("report results --jobs 3"), "swarmsim: unexpected argument '--jobs'\n\nusage: swarmsim report DIR"));
  EXPECT_TRUE(starts(swarmsim("run " + kNarrow + " --seed minus-one"),
                     "swarmsim: --seed expects a non-negative integer, got 'minus-one'\n"));
  EXPECT_TRUE(starts(swarmsim("run " + kNarrow + " --out"), "swarmsim: --out needs a value\n"));
  EXPECT_TRUE(starts(swarmsim("run " + kNarrow + " --trace 1"), "swarmsim: --trace needs a value\n"));
  EXPECT_TRUE(starts(swarmsim("validate " + kNarrow + " --param robots"),
                     "swarmsim: --param expects NAME=VALUE, got 'robots'\n"));
  EXPECT_TRUE(starts(swarmsim("list extra"), "swarmsim: unexpected argument 'extra'\n"));
  EXPECT_TRUE(starts(swarmsim("collect sweep.yaml a b"),
                     "swarmsim: collect needs the sweep file, --out DIR and at least one source folder\n"));
}

TEST(Cli, TheOverviewListsEveryCommandWithWhatItDoes) {
  const auto help = swarmsim("help");
  EXPECT_EQ(help.status, 0);
  for (const char* line :
       {"usage: swarmsim COMMAND [ARGS]\n\ncommands:\n  run SCENARIO       run a scenario headless",
        "\n  sweep SWEEP        run a sweep file's runs in parallel (resumable), or emit\n"
        "                     them as jobs for GNU parallel or Slurm\n",
        "\n  collect SWEEP DIR...  merge sweep folders from several machines\n",
        "\n  list               robot models, sensors, actuators, controllers and observers\n",
        "\n  host               run one controller with no world",
        "\n  help [COMMAND]     this text, or a command's\n\nswarmsim COMMAND --help gives"})
    EXPECT_NE(help.output.find(line), std::string::npos) << line << "\n" << help.output;
  EXPECT_EQ(swarmsim("help render").output, swarmsim("render --help").output);
  EXPECT_EQ(swarmsim("--help fly").output, help.output);
}

TEST(Cli, GraphPrintsTheTaskGraphAsDotWithItsRank) {
  const auto result = swarmsim("graph " + kNarrow);
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_EQ(result.output.rfind("// task graph of narrow_nest: rank 1\n// harvest (+) store\n", 0), 0u)
      << result.output;
  EXPECT_NE(result.output.find("digraph tasks {"), std::string::npos) << result.output;
  const auto none = swarmsim("graph " SWARMSIM_SOURCE_DIR "/scenarios/robots/eyebot_ceiling.yaml");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.output.find("declares no task graph"), std::string::npos) << none.output;
}

TEST(Cli, ListShowsModelsDevicesAndControllersWithParameters) {
  const auto result = swarmsim("list");
  EXPECT_EQ(result.status, 0);
  for (const char* item : {"sbot", "footbot_study", "proximity_ring", "omnidirectional_camera",
                           "differential_drive", "harvester_storer", "theta_max"})
    EXPECT_NE(result.output.find(item), std::string::npos) << item;
}

TEST(Cli, TheSameRunTwiceWritesIdenticalResults) {
  const fs::path a = freshDirectory("a"), b = freshDirectory("b"), c = freshDirectory("c");
  const std::string run = "run " + kNarrow + " --param robots=20 --quiet --no-video --seed ";
  ASSERT_EQ(swarmsim(run + "3 --out " + a.string()).status, 0);
  ASSERT_EQ(swarmsim(run + "3 --out " + b.string()).status, 0);
  ASSERT_EQ(swarmsim(run + "4 --out " + c.string()).status, 0);
  for (const char* file : {"metrics.json", "timeseries.csv", "interference_map.csv",
                           "scenario.resolved.yaml"}) {
    ASSERT_TRUE(fs::exists(a / file)) << file;
    EXPECT_EQ(slurp(a / file), slurp(b / file)) << file;
  }
  EXPECT_NE(slurp(a / "metrics.json"), slurp(c / "metrics.json"));
  EXPECT_NE(slurp(a / "metrics.json").find("\"robots\": 20"), std::string::npos);
  EXPECT_EQ(slurp(a / "metrics.json").find("\"prey_delivered\": 0,"), std::string::npos);
  for (const auto& dir : {a, b, c}) fs::remove_all(dir);
}

TEST(Cli, TheResolvedScenarioRepeatsTheRun) {
  const fs::path a = freshDirectory("first"), b = freshDirectory("again");
  ASSERT_EQ(swarmsim("run " + kNarrow + " --param robots=5 --param strategy=non_partitioned --seed 9 --quiet --no-video --out " + a.string()).status, 0);
  ASSERT_EQ(swarmsim("run " + (a / "scenario.resolved.yaml").string() + " --quiet --no-video --out " + b.string()).status, 0);
  EXPECT_EQ(slurp(a / "timeseries.csv"), slurp(b / "timeseries.csv"));
  EXPECT_NE(slurp(a / "metrics.json").find("\"strategy\": \"non_partitioned\""), std::string::npos);
  for (const auto& dir : {a, b}) fs::remove_all(dir);
}

}  // namespace
