// The tiers and scenario events through the swarmsim program: `run` at the
// abstract tier, `model` (tier 1), and `validate` of events.
#include <gtest/gtest.h>

#include <cmath>

#include "common/json.h"
#include "tools/cli_support.h"

namespace {

using cli::freshDirectory;
using cli::slurp;
namespace fs = std::filesystem;

const std::string kSymmetric = SWARMSIM_SOURCE_DIR "/scenarios/abstract/symmetric.yaml";
const std::string kAsymmetric = SWARMSIM_SOURCE_DIR "/scenarios/abstract/asymmetric.yaml";

swarmsim::Json parsed(const std::string& text) {
  const auto json = swarmsim::parseJson(text);
  EXPECT_TRUE(json.value) << json.error << "\n" << text;
  return json.value.value_or(swarmsim::Json{});
}

double number(const swarmsim::Json& json, const char* key) {
  const auto* value = json.find(key);
  EXPECT_TRUE(value && value->type == swarmsim::Json::Type::number) << key;
  return value && value->type == swarmsim::Json::Type::number ? value->number : NAN;
}

TEST(TiersCli, TheAbstractTierRunsTheE2ScenarioAndSaysSoInMetricsJson) {
  const fs::path out = freshDirectory("abstract-run");
  const auto result = cli::swarmsim("run " + kAsymmetric + " --param tier=abstract --quiet --out " +
                               out.string());
  ASSERT_EQ(result.status, 0) << result.output;
  const auto metrics = parsed(slurp(out / "metrics.json"));
  ASSERT_TRUE(metrics.find("tier"));
  EXPECT_EQ(metrics.find("tier")->text, "abstract");
  EXPECT_EQ(number(metrics, "robots"), 10);
  EXPECT_EQ(number(metrics, "robots_working_at_end"), 10);
  EXPECT_EQ(number(metrics, "control_steps"), 18000);
  EXPECT_GT(number(metrics, "prey_delivered"), 100);  // measured: 400 (seed 1)
  EXPECT_NEAR(number(metrics, "optimal_ratio"), 0.461, 0.001);
  for (const char* file : {"timeseries.csv", "scenario.resolved.yaml"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  // No bodies, no interference map.
  EXPECT_FALSE(fs::exists(out / "interference_map.csv"));
  EXPECT_EQ(slurp(out / "timeseries.csv")
                .rfind("step,time,harvest,store,carrying,delivered,ratio,storer_share,gathered_share,"
                     "finished_harvest,finished_store\n", 0),
            0u);
  EXPECT_NE(slurp(out / "scenario.resolved.yaml").find("tier: abstract"), std::string::npos);
  fs::remove_all(out);
}

TEST(TiersCli, TheAbstractTierHasNoBodiesToFilm) {
  const fs::path out = freshDirectory("abstract-video");
  const fs::path video = out.string() + "-x.mp4";
  const auto result = cli::swarmsim("run " + kAsymmetric + " --param tier=abstract --quiet --video " +
                               video.string() + " --out " + out.string());
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("command line: --video: the abstract tier has no bodies to film"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
  fs::remove_all(out);
}

TEST(TiersCli, AScenarioVideoBlockIsSkippedWithANoteAtTheAbstractTier) {
  const fs::path out = freshDirectory("abstract-video-block");
  const auto result = cli::swarmsim("run " SWARMSIM_TEST_DATA "/cli/abstract_video.yaml --out " +
                               out.string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("note: no video: the abstract tier has no bodies to film"),
            std::string::npos)
      << result.output;
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_FALSE(fs::exists(out / "clip.mp4"));
  fs::remove_all(out);
}

TEST(TiersCli, AnArenaWithoutExchangeZoneIsRefusedAtTheTierKey) {
  const auto result = cli::swarmsim("validate " SWARMSIM_TEST_DATA "/cli/abstract_without_exchange.yaml");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("abstract_without_exchange.yaml:5:7: tier: the abstract tier needs a "
                               "source, an exchange zone and a nest"),
            std::string::npos)
      << result.output;
}

TEST(TiersCli, ModelPrintsTierOnesNumbersAsJson) {
  const auto result = cli::swarmsim("model " + kSymmetric + " --json");
  ASSERT_EQ(result.status, 0) << result.output;
  const auto json = parsed(result.output);
  EXPECT_EQ(number(json, "optimal_ratio"), 1);
  EXPECT_EQ(number(json, "robots"), 10);
  ASSERT_TRUE(json.find("tier"));
  EXPECT_EQ(json.find("tier")->text, "model");
  // Symmetric arena: half the robots store.
  EXPECT_NEAR(number(json, "storer_share"), 0.5, 0.01);
  const auto asymmetric = parsed(cli::swarmsim("model " + kAsymmetric + " --json").output);
  EXPECT_NEAR(number(asymmetric, "optimal_ratio"), 0.461, 0.001);
}

TEST(TiersCli, ModelWritesTheDynamicsAsCsv) {
  const fs::path dir = freshDirectory("model-timeseries");
  fs::create_directories(dir);
  const fs::path csv = dir / "dynamics.csv";
  const auto result = cli::swarmsim("model " + kSymmetric + " --timeseries " + csv.string());
  ASSERT_EQ(result.status, 0) << result.output;
  const std::string text = slurp(csv);
  ASSERT_EQ(text.rfind("step,time,harvest,store,delivered,ratio,storer_share\n", 0), 0u)
      << text.substr(0, 200);
  // A row a sample (every 5 steps, as the scenario's timeseries), up to the hour.
  long rows = 0;
  for (char c : text) rows += c == '\n';
  EXPECT_GT(rows, 100);
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_EQ(last.rfind("18000,3600,", 0), 0u) << last;
  EXPECT_FALSE(fs::exists(csv.string() + ".partial"));
  fs::remove_all(dir);
}

TEST(TiersCli, ValidateRefusesAnEventAfterTheEndOfTheRun) {
  const auto result =
      cli::swarmsim("validate " + kSymmetric + " --param removed=2 --param change_at=4000");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("symmetric.yaml:48:10: events[0].at: must come before the run ends at 3600 s"),
            std::string::npos)
      << result.output;
  // A shorter run moves the end.
  const auto shorter = cli::swarmsim("validate " + kSymmetric +
                                " --param removed=2 --param control_steps=1000");
  EXPECT_EQ(shorter.status, 2);
  EXPECT_NE(shorter.output.find("events[0].at: must come before the run ends at 200 s"), std::string::npos)
      << shorter.output;
  // No robots removed: no event, wherever it would be.
  EXPECT_EQ(cli::swarmsim("validate " + kSymmetric + " --param change_at=4000").status, 0);
}

TEST(TiersCli, ValidateRefusesRemovingMoreRobotsThanThereAre) {
  const auto result = cli::swarmsim("validate " + kSymmetric + " --param removed=20");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("symmetric.yaml:48:34: events[0].remove: cannot remove 20 robots: "
                               "group 'footbots' has 10 working at 1800 s"),
            std::string::npos)
      << result.output;
}

TEST(TiersCli, AnEventAtTheAbstractTierReachesTheResults) {
  const fs::path out = freshDirectory("abstract-event");
  const auto result = cli::swarmsim("run " + kSymmetric +
                               " --param tier=abstract --param removed=4 --quiet --out " + out.string());
  ASSERT_EQ(result.status, 0) << result.output;
  const auto metrics = parsed(slurp(out / "metrics.json"));
  EXPECT_EQ(number(metrics, "robots"), 10);
  EXPECT_EQ(number(metrics, "robots_working_at_end"), 6);
  const auto* convergence = metrics.find("convergence");
  ASSERT_TRUE(convergence && convergence->items.size() == 2) << slurp(out / "metrics.json");
  EXPECT_EQ(number(convergence->items[1], "from"), 1800);
  fs::remove_all(out);
}

}  // namespace
