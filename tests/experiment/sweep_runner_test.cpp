// runSweep: every run in its own process, into a resumable folder with an
// index; crashes, time limits, corrupt folders and other sweeps' folders.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <vector>

#include "experiment/experiment_test_support.h"
#include "experiment/distributed.h"
#include "experiment/run_index.h"
#include "experiment/sweep_runner.h"

namespace swarmsim::experiment {
namespace {

namespace fs = std::filesystem;
using testing::loadValid;
using testing::slurp;
using testing::TempFolder;
using testing::testCatalogue;

// One CSV line into fields (quoted fields may hold commas and quotes).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// index.csv as one map per row, by column name.
std::vector<std::map<std::string, std::string>> readIndex(const fs::path& folder) {
  std::istringstream in(slurp(folder / "index.csv"));
  std::string line;
  std::getline(in, line);
  const auto header = csvFields(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto fields = csvFields(line);
    EXPECT_EQ(fields.size(), header.size()) << line;
    auto& row = rows.emplace_back();
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
  }
  return rows;
}

SweepOptions optionsFor(const TempFolder& folder) {
  SweepOptions options;
  options.out = folder.str();
  options.jobs = 2;
  options.catalogue = &testCatalogue();
  return options;
}

// Every file of every run folder, by path relative to the sweep folder.
std::map<std::string, std::string> runFiles(const fs::path& folder) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(folder / "runs"))
    if (entry.is_regular_file()) out[fs::relative(entry.path(), folder).string()] = slurp(entry.path());
  return out;
}

TEST(SweepRunner, RunsEveryRunAndIndexesEachWithItsSeedStatusAndMetrics) {
  const auto sweep = loadValid("small.yaml");
  const TempFolder out("index");
  auto options = optionsFor(out);
  options.catalogue = nullptr;  // the built-in ones
  const auto summary = runSweep(sweep, options);
  ASSERT_TRUE(summary) << formatAll(summary.errors());
  EXPECT_EQ(summary->total, 4);
  EXPECT_EQ(summary->done, 4);
  EXPECT_EQ(summary->failed, 0);
  EXPECT_EQ(summary->skipped, 0);
  EXPECT_FALSE(summary->interrupted);

  const std::string index = slurp(out.path() / "index.csv");
  EXPECT_EQ(index.substr(0, index.find('\n')),
            "run,scenario,param_robots,param_strategy,repetition,seed,status,robots,prey_delivered,"
            "individual_efficiency,prey_passed,interference_steps,partition_steps,strategy_cost,"
            "optimal_ratio,prey_bound,ratio,ratio_error,storer_share,convergence_time,energy_used,physics_faults,"
            "message");
  const auto rows = readIndex(out.path());
  const auto runs = sweep.runs();
  ASSERT_EQ(rows.size(), runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& row = rows[i];
    const auto& run = runs[i];
    EXPECT_EQ(row.at("run"), run.id);
    EXPECT_EQ(row.at("scenario"), "small_nest");
    EXPECT_EQ(row.at("param_robots"), run.parameters.at("robots"));
    EXPECT_EQ(row.at("param_strategy"), run.parameters.at("strategy"));
    EXPECT_EQ(row.at("repetition"), "0");
    EXPECT_EQ(row.at("seed"), std::to_string(run.seed));
    EXPECT_EQ(row.at("status"), "done") << row.at("message");
    EXPECT_EQ(row.at("robots"), run.parameters.at("robots"));
    EXPECT_FALSE(row.at("prey_delivered").empty());
    EXPECT_EQ(row.at("message"), "");
    const std::string metrics = slurp(fs::path(runFolder(out.str(), run)) / "metrics.json");
    EXPECT_NE(metrics.find("\"seed\": " + std::to_string(run.seed) + ","), std::string::npos);
    EXPECT_NE(metrics.find("\"control_steps\": \"300\""), std::string::npos);
  }
  EXPECT_EQ(slurp(out.path() / "sweep.yaml"), sweep.text);
  EXPECT_NE(slurp(out.path() / "sweep.json").find("\"runs\": 4"), std::string::npos);
}

TEST(SweepRunner, RunningAgainSkipsEveryFinishedRunAndChangesNothing) {
  const auto sweep = loadValid("small.yaml");
  const TempFolder out("again");
  ASSERT_TRUE(runSweep(sweep, optionsFor(out)));
  const auto files = runFiles(out.path());
  const std::string index = slurp(out.path() / "index.csv");
  std::map<std::string, fs::file_time_type> written;
  for (const auto& run : sweep.runs()) {
    const fs::path metrics = fs::path(runFolder(out.str(), run)) / "metrics.json";
    ASSERT_TRUE(fs::exists(metrics)) << run.id;
    written[run.id] = fs::last_write_time(metrics);
  }

  const auto again = runSweep(sweep, optionsFor(out));
  ASSERT_TRUE(again) << formatAll(again.errors());
  EXPECT_EQ(again->skipped, 4);
  EXPECT_EQ(again->done, 4);
  EXPECT_EQ(runFiles(out.path()), files);
  EXPECT_EQ(slurp(out.path() / "index.csv"), index);
  for (const auto& run : sweep.runs())
    EXPECT_EQ(fs::last_write_time(fs::path(runFolder(out.str(), run)) / "metrics.json"),
              written[run.id])
        << run.id << " ran again";

  // The same sweep into another folder: the same results, byte for byte.
  const TempFolder other("again-elsewhere");
  ASSERT_TRUE(runSweep(sweep, optionsFor(other)));
  EXPECT_EQ(slurp(other.path() / "index.csv"), index);
  for (const auto& run : sweep.runs())
    EXPECT_EQ(slurp(fs::path(runFolder(other.str(), run)) / "metrics.json"),
              slurp(fs::path(runFolder(out.str(), run)) / "metrics.json"))
        << run.id;
}

// Restores crashes after a test that turned them off.
struct CrashesOff {
  CrashesOff() { testing::crashes_enabled = false; }
  ~CrashesOff() { testing::crashes_enabled = true; }
};

TEST(SweepRunner, ACrashingRunFailsAloneAndStaysFailedUnlessRetried) {
  const auto sweep = loadValid("crash.yaml");
  const TempFolder out("crash");
  const auto summary = runSweep(sweep, optionsFor(out));
  ASSERT_TRUE(summary) << formatAll(summary.errors());
  EXPECT_EQ(summary->done, 3);
  EXPECT_EQ(summary->failed, 3);

  const auto runs = sweep.runs();
  auto rows = readIndex(out.path());
  ASSERT_EQ(rows.size(), 6u);
  std::map<std::string, std::string> failures;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const bool crashes = runs[i].parameters.at("crash") == "true";
    const fs::path folder = runFolder(out.str(), runs[i]);
    EXPECT_EQ(rows[i].at("param_crash"), runs[i].parameters.at("crash"));
    if (crashes) {
      EXPECT_EQ(rows[i].at("status"), "failed") << runs[i].id;
      // The run's own crash guard names the controller; the sweep its exit.
      EXPECT_EQ(rows[i].at("message").rfind("exit status 1: run failed: the controller 'crasher' of "
                                            "robot 0 (group 'bots') crashed (SIGABRT, it aborted) at ",
                                            0),
                0u)
          << rows[i].at("message");
      EXPECT_EQ(rows[i].at("prey_delivered"), "");
      EXPECT_FALSE(fs::exists(folder / "metrics.json"));
      failures[runs[i].id] = slurp(folder / "failure.json");
      EXPECT_NE(failures[runs[i].id].find("crashed (SIGABRT"), std::string::npos);
      EXPECT_EQ(readRun(runs[i], folder).status, RunRecord::Status::failed);
    } else {
      EXPECT_EQ(rows[i].at("status"), "done") << rows[i].at("message");
      EXPECT_EQ(rows[i].at("robots"), "2");
    }
  }

  // Failed runs are kept as they are...
  const auto kept = runSweep(sweep, optionsFor(out));
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->skipped, 6);
  EXPECT_EQ(kept->failed, 3);
  for (const auto& [id, failure] : failures)
    EXPECT_EQ(slurp(out.path() / "runs" / id / "failure.json"), failure);

  // ...unless retried: they run again (and crash again)...
  auto retry = optionsFor(out);
  retry.retry_failed = true;
  const auto retried = runSweep(sweep, retry);
  ASSERT_TRUE(retried);
  EXPECT_EQ(retried->skipped, 3);
  EXPECT_EQ(retried->failed, 3);
  EXPECT_EQ(retried->done, 3);

  // ...and once the cause is gone, they finish; finished runs are not rerun.
  const CrashesOff off;
  const auto fixed = runSweep(sweep, retry);
  ASSERT_TRUE(fixed);
  EXPECT_EQ(fixed->skipped, 3);
  EXPECT_EQ(fixed->done, 6);
  EXPECT_EQ(fixed->failed, 0);
  rows = readIndex(out.path());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(rows[i].at("status"), "done") << runs[i].id;
    EXPECT_EQ(rows[i].at("message"), "") << runs[i].id;
    EXPECT_FALSE(fs::exists(fs::path(runFolder(out.str(), runs[i])) / "failure.json"));
  }
}

TEST(SweepRunner, ARunOverItsTimeLimitIsStoppedAndFailed) {
  const auto sweep = loadValid("time_limit.yaml");
  const TempFolder out("time-limit");
  const auto start = std::chrono::steady_clock::now();
  const auto summary = runSweep(sweep, optionsFor(out));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(summary) << formatAll(summary.errors());
  EXPECT_EQ(summary->failed, 2);
  EXPECT_EQ(summary->done, 0);
  EXPECT_LT(took, 5.0);  // each run alone would take tens of seconds
  // Each run stops itself at its limit, writing no results.
  for (const auto& row : readIndex(out.path())) {
    EXPECT_EQ(row.at("status"), "failed");
    EXPECT_NE(row.at("message").find("run stopped: the wall-time limit of 0.2 s is reached at "),
              std::string::npos)
        << row.at("message");
  }
  for (const auto& run : sweep.runs())
    EXPECT_FALSE(fs::exists(fs::path(runFolder(out.str(), run)) / "metrics.json"));
}

// Jobs for GNU parallel or Slurm carry the limits to each run.
TEST(SweepRunner, EmittedRunsHaveTheSweepsLimits) {
  const auto timed = loadValid("time_limit.yaml");
  const std::string command = runCommand("swarmsim", timed, timed.runs()[0], "/tmp/out");
  EXPECT_NE(command.find(" --no-video --quiet --time-limit 0.2"), std::string::npos) << command;
  EXPECT_EQ(command.find("--memory-limit"), std::string::npos) << command;
  const auto capped = loadValid("memory_limit.yaml");
  EXPECT_NE(runCommand("swarmsim", capped, capped.runs()[0], "/tmp/out").find(" --memory-limit 1"),
            std::string::npos);
}

TEST(SweepRunner, ARunOverItsMemoryLimitIsStoppedAndFailed) {
  const auto sweep = loadValid("memory_limit.yaml");
  ASSERT_EQ(sweep.memory_limit, 1);
  const TempFolder out("memory-limit");
  const auto summary = runSweep(sweep, optionsFor(out));
  ASSERT_TRUE(summary) << formatAll(summary.errors());
  EXPECT_EQ(summary->failed, 1);
  for (const auto& row : readIndex(out.path()))
    EXPECT_NE(row.at("message").find("run stopped: the memory limit of 1 MB is exceeded ("),
              std::string::npos)
        << row.at("message");
}

TEST(SweepRunner, AFolderOfAnotherSweepIsRefusedUnlessExtended) {
  const auto small = loadValid("small.yaml");
  const TempFolder out("extend");
  ASSERT_TRUE(runSweep(small, optionsFor(out)));
  const std::string manifest = slurp(out.path() / "sweep.json");
  const auto files = runFiles(out.path());

  for (const char* file : {"small_other.yaml", "small_more.yaml"}) {
    const auto refused = runSweep(loadValid(file), optionsFor(out));
    ASSERT_FALSE(refused) << file;
    EXPECT_NE(refused.errors().front().message.find("holds the results of a different sweep (" +
                                                    small.file + ")"),
              std::string::npos)
        << refused.errors().front().message;
    EXPECT_EQ(slurp(out.path() / "sweep.json"), manifest);
    EXPECT_EQ(runFiles(out.path()), files);
  }

  // small_more = small + robots=4: extending runs the two new runs only.
  auto extend = optionsFor(out);
  extend.extend = true;
  const auto more = loadValid("small_more.yaml");
  const auto extended = runSweep(more, extend);
  ASSERT_TRUE(extended) << formatAll(extended.errors());
  EXPECT_EQ(extended->skipped, 4);
  EXPECT_EQ(extended->done, 6);
  EXPECT_EQ(readIndex(out.path()).size(), 6u);
  for (const auto& [path, text] : files) EXPECT_EQ(slurp(out.path() / path), text) << path;
  // The folder now holds small_more: running it again needs no --extend.
  EXPECT_TRUE(runSweep(more, optionsFor(out)));
}

TEST(SweepRunner, ExtendingWithOtherFixedParametersRunsAgainWhatWasRunWithTheOldOnes) {
  const TempFolder out("extend-longer");
  ASSERT_TRUE(runSweep(loadValid("small.yaml"), optionsFor(out)));
  // The same run ids and seeds, but 400 control steps instead of 300: no
  // result of the folder is one of this sweep's runs.
  const auto longer = loadValid("small_longer.yaml");
  auto extend = optionsFor(out);
  extend.extend = true;
  const auto extended = runSweep(longer, extend);
  ASSERT_TRUE(extended) << formatAll(extended.errors());
  EXPECT_EQ(extended->skipped, 0);
  EXPECT_EQ(extended->done, 4);
  for (const auto& run : longer.runs()) {
    const std::string metrics = slurp(fs::path(runFolder(out.str(), run)) / "metrics.json");
    EXPECT_NE(metrics.find("\"control_steps\": 400,"), std::string::npos) << run.id;
  }
}

TEST(SweepRunner, AFolderThatIsNotASweepsIsRefused) {
  const TempFolder out("not-a-sweep");
  fs::create_directories(out.path());
  std::ofstream(out.path() / "notes.txt") << "mine\n";
  const auto refused = runSweep(loadValid("small.yaml"), optionsFor(out));
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.errors().front().message.find("holds no sweep"), std::string::npos);
  EXPECT_FALSE(fs::exists(out.path() / "runs"));
}

TEST(SweepRunner, ACorruptRunFolderIsReportedAndRunAgain) {
  const auto sweep = loadValid("small.yaml");
  const auto runs = sweep.runs();
  const TempFolder out("corrupt");
  ASSERT_TRUE(runSweep(sweep, optionsFor(out)));
  const fs::path truncated = fs::path(runFolder(out.str(), runs[1])) / "metrics.json";
  const fs::path foreign = fs::path(runFolder(out.str(), runs[2])) / "metrics.json";
  const std::string truncated_text = slurp(truncated), foreign_text = slurp(foreign);
  std::ofstream(truncated, std::ios::binary | std::ios::trunc)
      << truncated_text.substr(0, truncated_text.size() / 2);
  // Another run's complete metrics.json, as a copied folder would leave it.
  fs::copy_file(fs::path(runFolder(out.str(), runs[0])) / "metrics.json", foreign,
                fs::copy_options::overwrite_existing);

  const auto record = readRun(runs[1], fs::path(truncated).parent_path().string());
  EXPECT_EQ(record.status, RunRecord::Status::corrupt);
  EXPECT_NE(record.message.find("metrics.json is not valid JSON"), std::string::npos) << record.message;
  const auto other = readRun(runs[2], fs::path(foreign).parent_path().string());
  EXPECT_EQ(other.status, RunRecord::Status::corrupt);
  EXPECT_NE(other.message.find("of another run"), std::string::npos) << other.message;
  EXPECT_EQ(readRun(runs[0], runFolder(out.str(), runs[0])).status, RunRecord::Status::done);
  EXPECT_EQ(readRun(runs[3], out.str() + "/nowhere").status, RunRecord::Status::missing);

  const auto again = runSweep(sweep, optionsFor(out));
  ASSERT_TRUE(again) << formatAll(again.errors());
  EXPECT_EQ(again->skipped, 2);
  EXPECT_EQ(again->done, 4);
  // Exactly the two broken runs are named as redone.
  ASSERT_EQ(again->redone.size(), 2u);
  EXPECT_EQ(again->redone[0].rfind(runs[1].id + ": metrics.json is not valid JSON", 0), 0u) << again->redone[0];
  EXPECT_EQ(again->redone[1].rfind(runs[2].id + ": metrics.json is of another run", 0), 0u) << again->redone[1];
  EXPECT_EQ(slurp(truncated), truncated_text);
  EXPECT_EQ(slurp(foreign), foreign_text);
  for (const auto& row : readIndex(out.path())) EXPECT_EQ(row.at("status"), "done");
}

// Named after a scenario's tasks and object types, so indexed only when a
// run has them.
TEST(RunIndex, TaskAndObjectMetricsAreTheScenariosOwn) {
  for (const char* name : {"task_rank", "task_finished_collect_blue", "objects_stored",
                           "objects_stored_red", "first_store_time"})
    EXPECT_TRUE(isScenarioMetric(name)) << name;
  for (const char* name : {"prey_delivered", "objects", "individual_efficiency", "tsd_mean"})
    EXPECT_FALSE(isScenarioMetric(name)) << name;
}

}  // namespace
}  // namespace swarmsim::experiment
