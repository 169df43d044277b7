// Statistics and `swarmsim report` on a hand-made sweep folder, checked
// against values computed by hand.
#include <gtest/gtest.h>

#include "experiment/report.h"
#include "experiment/statistics.h"
#include "experiment_test_support.h"

namespace swarmsim::experiment {
namespace {

using testing::slurp;
using testing::TempFolder;

TEST(StudentQuantile, MatchesTables) {
  // Two-sided 95 % critical values from any statistics table.
  EXPECT_NEAR(studentQuantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(studentQuantile(0.975, 2), 4.3027, 1e-4);
  EXPECT_NEAR(studentQuantile(0.975, 9), 2.2622, 1e-4);
  EXPECT_NEAR(studentQuantile(0.975, 49), 2.0096, 1e-4);
  EXPECT_NEAR(studentQuantile(0.025, 9), -2.2622, 1e-4);
  EXPECT_NEAR(studentQuantile(0.95, 4), 2.1318, 1e-4);
}

TEST(Summarise, MeanSdAndConfidenceInterval) {
  // 10, 12, 14: mean 12, sd 2, half-width 4.302653 * 2 / sqrt(3) = 4.968275.
  const Summary s = summarise({10, 12, 14});
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(s.mean, 12);
  EXPECT_NEAR(s.sd, 2, 1e-12);
  EXPECT_NEAR(s.ci95, 4.9683, 1e-4);
  const Summary one = summarise({7});
  EXPECT_DOUBLE_EQ(one.mean, 7);
  EXPECT_EQ(one.sd, 0);
  EXPECT_EQ(one.ci95, 0);
  EXPECT_EQ(summarise({}).count, 0);
}

// An index of two combinations with three finished runs each, one failed
// run that the summary must leave out.
void writeIndex(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "index.csv")
      << "run,scenario,param_robots,param_strategy,repetition,seed,status,prey_delivered,message\n"
         "\"a/robots=2,strategy=p/rep-000\",arena,2,p,0,1,done,10,\n"
         "\"a/robots=2,strategy=p/rep-001\",arena,2,p,1,2,done,12,\n"
         "\"a/robots=2,strategy=p/rep-002\",arena,2,p,2,3,done,14,\n"
         "\"a/robots=2,strategy=p/rep-003\",arena,2,p,3,4,failed,,\"crashed: signal 6, twice\"\n"
         "\"a/robots=4,strategy=p/rep-000\",arena,4,p,0,5,done,20,\n"
         "\"a/robots=4,strategy=p/rep-001\",arena,4,p,1,6,done,20,\n"
         "\"a/robots=4,strategy=p/rep-002\",arena,4,p,2,7,done,26,\n";
}

TEST(Report, SummaryHasTheStatisticsOfEachCombination) {
  TempFolder folder("report");
  writeIndex(folder.path());
  ReportOptions options;
  options.folder = folder.path().string();
  options.figures = false;
  const auto outcome = writeReport(options);
  ASSERT_TRUE(outcome.ok()) << formatAll(outcome.errors());
  EXPECT_EQ(outcome->runs, 6);
  EXPECT_EQ(outcome->combinations, 2);
  const std::string summary = slurp(folder.path() / "report" / "summary.csv");
  EXPECT_EQ(summary.substr(0, summary.find('\n')),
            "scenario,param_robots,param_strategy,runs,prey_delivered_mean,prey_delivered_sd,"
            "prey_delivered_ci95,prey_delivered_ci_low,prey_delivered_ci_high");
  EXPECT_NE(summary.find("arena,2,p,3,12,2,4.968275"), std::string::npos) << summary;
  // 20, 20, 26: mean 22, sd sqrt(12) = 3.4641, half-width 4.302653 * 3.464102 / sqrt(3) = 8.605305.
  EXPECT_NE(summary.find("arena,4,p,3,22,3.46410161514,8.605305"), std::string::npos) << summary;
}

TEST(Report, DrawsFiguresWhenMatplotlibIsThere) {
  TempFolder folder("report-figures");
  writeIndex(folder.path());
  ReportOptions options;
  options.folder = folder.path().string();
  const auto outcome = writeReport(options);
  ASSERT_TRUE(outcome.ok()) << formatAll(outcome.errors());
  if (!outcome->figures_drawn) GTEST_SKIP() << outcome->figures_note;
  for (const char* ext : {".png", ".svg"})
    EXPECT_TRUE(std::filesystem::exists(folder.path() / "report" / "figures" /
                                        (std::string("prey_delivered_arena") + ext)));
}

TEST(Report, AFolderWithoutAnIndexIsAClearError) {
  TempFolder folder("report-empty");
  std::filesystem::create_directories(folder.path());
  ReportOptions options;
  options.folder = folder.path().string();
  const auto outcome = writeReport(options);
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(formatAll(outcome.errors()).find("no index"), std::string::npos);
}

}  // namespace
}  // namespace swarmsim::experiment
