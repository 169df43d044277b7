// Statistics and `swarmsim report` on hand-made sweep folders (E1's
// metrics; E2's allocation metrics and time series), checked against values
// computed by hand.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "experiment/report.h"
#include "experiment/run_index.h"
#include "experiment/statistics.h"
#include "experiment_test_support.h"

namespace swarmsim::experiment {
namespace {

namespace fs = std::filesystem;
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
  // Two degrees of freedom have a closed form: (2p - 1) / sqrt(2 p (1 - p)).
  EXPECT_NEAR(studentQuantile(0.975, 2), 4.302652729749463852, 4e-15);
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
void writeE1Index(const fs::path& folder) {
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
  writeE1Index(folder.path());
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
  // No allocation metrics, no time series.
  EXPECT_EQ(summary.find("_n,"), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(folder.path() / "report" / "timeseries"));
}

TEST(Report, DrawsFiguresWhenMatplotlibIsThere) {
  TempFolder folder("report-figures");
  writeE1Index(folder.path());
  ReportOptions options;
  options.folder = folder.path().string();
  const auto outcome = writeReport(options);
  ASSERT_TRUE(outcome.ok()) << formatAll(outcome.errors());
  if (!outcome->figures_drawn) GTEST_SKIP() << outcome->figures_note;
  for (const char* ext : {".png", ".svg"})
    EXPECT_TRUE(std::filesystem::exists(folder.path() / "report" / "figures" /
                                        (std::string("prey_delivered_arena") + ext)));
}

// A run of an E2 sweep as its metrics.json and timeseries.csv would have it.
struct AllocationRun {
  const char* settled;      // metrics.json's ratio, ratio_error and storer_share
  const char* convergence;  // its convergence_time: s, or null
  const char* rows;         // timeseries.csv without its header
};

// E2's symmetric arena over a = 10, 30 (c = 5), three repetitions each:
// every run's folder (metrics.json, timeseries.csv with rows at 0, 60 and
// 120 s) and index.csv, written as the sweep writes it. In a = 10, rep-001
// never settles (convergence_time null) and rep-002 ends without harvesters
// (an empty ratio field).
void writeAllocationSweep(const fs::path& folder) {
  SweepDefinition sweep;
  sweep.name = "allocation";
  sweep.scenarios = {{"/nowhere/symmetric.yaml", "symmetric"}};
  sweep.grid = {{"a", {"10", "30"}, {}}, {"c", {"5"}, {}}};
  sweep.repetitions = 3;
  const std::vector<AllocationRun> hand{
      {R"("ratio": 1, "ratio_error": 0, "storer_share": 0.5)", "30",
       "0,0,4,0,0,0,0,0,0\n300,60,2,2,1,5,1,0.5,0.5\n600,120,2,2,0,10,1,0.5,1\n"},
      {R"("ratio": 0.75, "ratio_error": 0.25, "storer_share": 0.375)", "null",
       "0,0,4,0,0,0,0,0,0\n300,60,3,1,1,4,0.333333333333,0.25,0.4\n600,120,1,3,1,10,3,0.75,1\n"},
      {R"("ratio": 1.25, "ratio_error": 0.25, "storer_share": 0.625)", "50",
       "0,0,4,0,0,0,0,0,0\n300,60,2,2,1,6,1,0.5,0.6\n600,120,0,4,0,10,,1,1\n"},
      {R"("ratio": 1, "ratio_error": 0, "storer_share": 0.5)", "20",
       "0,0,4,0,0,0,0,0,0\n300,60,2,2,1,5,1,0.5,0.5\n600,120,2,2,0,10,1,0.5,1\n"},
      {R"("ratio": 1, "ratio_error": 0, "storer_share": 0.5)", "25",
       "0,0,4,0,0,0,0,0,0\n300,60,1,3,1,5,3,0.75,0.5\n600,120,2,2,0,10,1,0.5,1\n"},
      {R"("ratio": 1, "ratio_error": 0, "storer_share": 0.5)", "30",
       "0,0,4,0,0,0,0,0,0\n300,60,2,2,1,5,1,0.5,0.5\n600,120,2,2,0,10,1,0.5,1\n"},
  };
  const auto runs = sweep.runs();
  std::vector<RunRecord> records;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const fs::path run = folder / "runs" / runs[i].id;
    fs::create_directories(run);
    std::ofstream(run / "metrics.json")
        << R"({"scenario": "symmetric", "seed": )" << runs[i].seed << R"(, "parameters": {"a": ")"
        << runs[i].parameters.at("a") << R"(", "c": "5"}, "tier": "physics", "robots": 4, )"
        << R"("prey_delivered": 10, "optimal_ratio": 1, "prey_bound": 40, )" << hand[i].settled
        << R"(, "convergence_time": )" << hand[i].convergence << R"(, "convergence": [{"from": 0, "time": )"
        << hand[i].convergence << R"(}, {"from": 150, "time": null}]})";
    std::ofstream(run / "timeseries.csv")
        << "step,time,harvest,store,carrying,delivered,ratio,storer_share,gathered_share\n" << hand[i].rows;
    records.push_back(readRun(runs[i], run.string()));
  }
  const auto written = writeIndex(sweep, runs, records, folder.string());
  EXPECT_TRUE(written.ok()) << formatAll(written.errors());
}

// A CSV file as one map per row, by column name.
std::vector<std::map<std::string, std::string>> table(const fs::path& file) {
  const auto rows = readCsv(slurp(file));
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r].size(), rows[0].size()) << file << ", row " << r + 1;
    auto& row = out.emplace_back();
    for (std::size_t i = 0; i < rows[0].size() && i < rows[r].size(); ++i) row[rows[0][i]] = rows[r][i];
  }
  return out;
}

ReportOptions reportOf(const TempFolder& folder, bool figures) {
  ReportOptions options;
  options.folder = folder.str();
  options.figures = figures;
  return options;
}

TEST(Report, IndexShowsAllocationMetricsWithNullsEmpty) {
  TempFolder folder("report-allocation-index");
  writeAllocationSweep(folder.path());
  const std::string index = slurp(folder.path() / "index.csv");
  EXPECT_EQ(index.substr(0, index.find('\n')),
            "run,scenario,param_a,param_c,repetition,seed,status,robots,prey_delivered,"
            "individual_efficiency,prey_passed,interference_steps,partition_steps,strategy_cost,"
            "optimal_ratio,prey_bound,ratio,ratio_error,storer_share,convergence_time,message");
  // a = 10, rep-001: the metrics it lacks and its null convergence_time are empty.
  EXPECT_NE(index.find(",done,4,10,,,,,,1,40,0.75,0.25,0.375,,\n"), std::string::npos) << index;
}

TEST(Report, IndexHasNoColumnsForAllocationMetricsNoRunHas) {
  TempFolder folder("report-e1-index");
  fs::create_directories(folder.path());
  SweepDefinition sweep;
  sweep.scenarios = {{"/nowhere/narrow_nest.yaml", "narrow_nest"}};
  sweep.grid = {{"robots", {"18"}, {}}};
  const auto runs = sweep.runs();
  RunRecord e1;
  e1.status = RunRecord::Status::done;
  e1.metrics = {{"robots", 18}, {"prey_delivered", 410}};
  ASSERT_TRUE(writeIndex(sweep, runs, {e1}, folder.str()).ok());
  const std::string index = slurp(folder.path() / "index.csv");
  EXPECT_EQ(index.substr(0, index.find('\n')),
            "run,scenario,param_robots,repetition,seed,status,robots,prey_delivered,individual_efficiency,"
            "prey_passed,interference_steps,partition_steps,strategy_cost,message");
}

TEST(Report, SummaryOfAllocationMetricsCountsTheRunsWithAValue) {
  TempFolder folder("report-allocation-summary");
  writeAllocationSweep(folder.path());
  const auto outcome = writeReport(reportOf(folder, false));
  ASSERT_TRUE(outcome.ok()) << formatAll(outcome.errors());
  EXPECT_EQ(outcome->runs, 6);
  EXPECT_EQ(outcome->combinations, 2);
  const auto summary = table(folder.path() / "report" / "summary.csv");
  ASSERT_EQ(summary.size(), 2u);
  const auto& a10 = summary[0];
  const auto& a30 = summary[1];
  EXPECT_EQ(a10.at("param_a"), "10");
  EXPECT_EQ(a10.at("runs"), "3");
  // 30 and 50 of the runs that settled: mean 40, sd sqrt(200), half-width t(0.975, 1) * 10.
  EXPECT_EQ(a10.at("convergence_time_n"), "2");
  EXPECT_DOUBLE_EQ(std::stod(a10.at("convergence_time_mean")), 40);
  EXPECT_NEAR(std::stod(a10.at("convergence_time_ci95")), 127.062, 1e-3);
  EXPECT_EQ(a30.at("convergence_time_n"), "3");
  EXPECT_DOUBLE_EQ(std::stod(a30.at("convergence_time_mean")), 25);
  // 1, 0.75, 1.25: mean 1, sd 0.25.
  EXPECT_EQ(a10.at("ratio_n"), "3");
  EXPECT_DOUBLE_EQ(std::stod(a10.at("ratio_mean")), 1);
  EXPECT_NEAR(std::stod(a10.at("ratio_sd")), 0.25, 1e-12);
  EXPECT_NEAR(std::stod(a10.at("ratio_error_mean")), 1.0 / 6, 1e-12);
  EXPECT_DOUBLE_EQ(std::stod(a10.at("optimal_ratio_mean")), 1);
  EXPECT_DOUBLE_EQ(std::stod(a10.at("prey_bound_mean")), 40);
  // A metric no run has: no statistics.
  EXPECT_EQ(a10.at("strategy_cost_mean"), "");
  EXPECT_EQ(a10.at("strategy_cost_ci_high"), "");
  EXPECT_EQ(a10.at("timeseries"), "timeseries/symmetric__a=10,c=5.csv");
  EXPECT_EQ(a10.at("population_changes"), "150");  // for the figures' event lines
  EXPECT_EQ(a30.at("timeseries"), "timeseries/symmetric__a=30,c=5.csv");
}

TEST(Report, AllocationTimeseriesHaveMeanAndBandPerRow) {
  TempFolder folder("report-allocation-series");
  writeAllocationSweep(folder.path());
  ASSERT_TRUE(writeReport(reportOf(folder, false)).ok());
  const auto a10 = table(folder.path() / "report" / "timeseries" / "symmetric__a=10,c=5.csv");
  ASSERT_EQ(a10.size(), 3u);
  EXPECT_EQ(a10[1].at("step"), "300");
  EXPECT_EQ(a10[1].at("time"), "60");
  // 0.5, 0.4, 0.6: mean 0.5, half-width 4.302653 * 0.1 / sqrt(3) = 0.248414.
  EXPECT_DOUBLE_EQ(std::stod(a10[1].at("gathered_share_mean")), 0.5);
  EXPECT_NEAR(std::stod(a10[1].at("gathered_share_ci_low")), 0.5 - 0.248414, 1e-6);
  EXPECT_NEAR(std::stod(a10[1].at("gathered_share_ci_high")), 0.5 + 0.248414, 1e-6);
  EXPECT_EQ(a10[1].at("gathered_share_n"), "3");
  // At 120 s rep-002 has no harvester: the ratio of 1 and 3, mean 2,
  // half-width t(0.975, 1) * sqrt(2) / sqrt(2) = 12.7062.
  EXPECT_EQ(a10[2].at("ratio_n"), "2");
  EXPECT_DOUBLE_EQ(std::stod(a10[2].at("ratio_mean")), 2);
  EXPECT_NEAR(std::stod(a10[2].at("ratio_ci_low")), 2 - 12.7062, 1e-4);
  EXPECT_NEAR(std::stod(a10[2].at("ratio_ci_high")), 2 + 12.7062, 1e-4);
  EXPECT_DOUBLE_EQ(std::stod(a10[2].at("storer_share_mean")), 0.75);
  EXPECT_EQ(a10[2].at("storer_share_n"), "3");
  // The same ratio at 0 s in every run: a band of no width.
  EXPECT_EQ(a10[0].at("ratio_ci_low"), "0");
  EXPECT_EQ(a10[0].at("ratio_ci_high"), "0");
  const auto a30 = table(folder.path() / "report" / "timeseries" / "symmetric__a=30,c=5.csv");
  ASSERT_EQ(a30.size(), 3u);
  EXPECT_NEAR(std::stod(a30[1].at("ratio_mean")), 5.0 / 3, 1e-11);
  const Summary three = summarise({1, 3, 1});
  EXPECT_NEAR(std::stod(a30[1].at("ratio_ci_high")), three.mean + three.ci95, 1e-9);
}

TEST(Report, RemovesAnEarlierReportsFiles) {
  TempFolder folder("report-stale");
  writeAllocationSweep(folder.path());
  const fs::path report = folder.path() / "report";
  for (const char* stale : {"maps/old__robots=18__runs=2.csv", "timeseries/old.csv", "figures/old.png"}) {
    fs::create_directories((report / stale).parent_path());
    std::ofstream(report / stale) << "stale\n";
  }
  ASSERT_TRUE(writeReport(reportOf(folder, false)).ok());
  EXPECT_FALSE(fs::exists(report / "maps" / "old__robots=18__runs=2.csv"));
  EXPECT_FALSE(fs::exists(report / "timeseries" / "old.csv"));
  EXPECT_FALSE(fs::exists(report / "figures" / "old.png"));
  EXPECT_TRUE(fs::exists(report / "timeseries" / "symmetric__a=10,c=5.csv"));
}

TEST(Report, DrawsAllocationFiguresWhenMatplotlibIsThere) {
  TempFolder folder("report-allocation-figures");
  writeAllocationSweep(folder.path());
  const auto outcome = writeReport(reportOf(folder, true));
  ASSERT_TRUE(outcome.ok()) << formatAll(outcome.errors());
  if (!outcome->figures_drawn) GTEST_SKIP() << outcome->figures_note;
  for (const char* name :
       {"allocation_symmetric__a-10_c-5", "allocation_symmetric__a-30_c-5", "allocation_symmetric"})
    for (const char* ext : {".png", ".svg"})
      EXPECT_TRUE(fs::exists(folder.path() / "report" / "figures" / (std::string(name) + ext))) << name << ext;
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
