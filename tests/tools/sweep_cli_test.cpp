// swarmsim sweep interrupted half-way (killed, or Ctrl-C) and run again:
// the resumed folder holds exactly what an uninterrupted sweep writes.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>

#include <chrono>
#include <map>
#include <thread>
#include <vector>

#include "tools/cli_support.h"

extern char** environ;

namespace {

using namespace cli;

// 12 runs of about a quarter of a second each.
const std::string kSweep = SWARMSIM_TEST_DATA "/experiment/cli_sweep.yaml";
constexpr int kRuns = 12;

std::string sweepCommand(const fs::path& out) {
  return "sweep " + kSweep + " --out " + out.string() + " --jobs 2 --quiet";
}

// Every finished run's metrics.json, by run folder relative to `out`.
std::map<std::string, std::string> finishedRuns(const fs::path& out) {
  std::map<std::string, std::string> found;
  std::error_code error;
  // Runs being started remove and create folders: a failed walk is tried again.
  for (int attempt = 0; attempt < 10; ++attempt) {
    found.clear();
    error.clear();
    fs::recursive_directory_iterator it(out / "runs", error), end;
    for (; !error && it != end; it.increment(error))
      if (it->path().filename() == "metrics.json")
        found[fs::relative(it->path().parent_path(), out).string()] = slurp(it->path());
    if (!error) break;
  }
  return found;
}

// The sweep started in its own process group, output into `log`.
pid_t startSweep(const fs::path& out, const fs::path& log) {
  std::vector<std::string> args{SWARMSIM_CLI, "sweep", kSweep,   "--out",
                                out.string(), "--jobs", "2",     "--quiet"};
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  return failed ? -1 : pid;
}

class SweepCli : public ::testing::Test {
 protected:
  // One uninterrupted sweep, the reference for every test.
  static void SetUpTestSuite() {
    reference_ = new fs::path(freshDirectory("sweep-reference"));
    const auto result = swarmsim(sweepCommand(*reference_));
    ASSERT_EQ(result.status, 0) << result.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*reference_);
    delete reference_;
  }

  // Starts the sweep into `out`, waits for two finished runs, sends `signal`
  // (to the process alone, or to its group as Ctrl-C does), and returns the
  // wait status; `finished_before` is how many runs had finished then.
  static int interrupt(const fs::path& out, int signal, bool group, int& finished_before) {
    fs::create_directories(out.parent_path());
    const fs::path log = out.string() + ".log";
    const pid_t pid = startSweep(out, log);
    EXPECT_GT(pid, 0);
    if (pid <= 0) return -1;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    int status = 0;
    bool ended = false;
    while (std::chrono::steady_clock::now() < deadline) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        ended = true;  // finished before it could be interrupted
        break;
      }
      if (finishedRuns(out).size() >= 2) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    finished_before = static_cast<int>(finishedRuns(out).size());
    if (!ended) {
      kill(group ? -pid : pid, signal);
      waitpid(pid, &status, 0);
    }
    if (finished_before >= kRuns)
      std::cerr << "note: the sweep finished before it was interrupted\n";
    std::cerr << slurp(log);
    fs::remove(log);
    return status;
  }

  // Resumes the sweep in `out` and compares it with the reference.
  static void resumeAndCompare(const fs::path& out) {
    const auto resumed = swarmsim(sweepCommand(out));
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    const auto expected = finishedRuns(*reference_);
    ASSERT_EQ(expected.size(), static_cast<std::size_t>(kRuns));
    const auto got = finishedRuns(out);
    ASSERT_EQ(got.size(), expected.size());
    for (const auto& [run, metrics] : expected) {
      ASSERT_TRUE(got.contains(run)) << run;
      EXPECT_EQ(got.at(run), metrics) << run;
    }
    EXPECT_EQ(slurp(out / "index.csv"), slurp(*reference_ / "index.csv"));
    for (const auto& [run, metrics] : got) EXPECT_FALSE(fs::exists(out / run / "failure.json")) << run;
  }

  static fs::path* reference_;
};

fs::path* SweepCli::reference_ = nullptr;

TEST_F(SweepCli, AKilledSweepResumesToTheResultsOfAnUninterruptedOne) {
  const fs::path out = freshDirectory("sweep-killed");
  int finished = 0;
  const int status = interrupt(out, SIGKILL, false, finished);
  if (finished < kRuns) {
    ASSERT_TRUE(WIFSIGNALED(status)) << status;
    EXPECT_EQ(WTERMSIG(status), SIGKILL);
    EXPECT_FALSE(fs::exists(out / "index.csv"));  // written when the sweep stops
  }
  resumeAndCompare(out);
  fs::remove_all(out);
}

TEST_F(SweepCli, AnInterruptedSweepExits130WithAnIndexOfWhatFinished) {
  const fs::path out = freshDirectory("sweep-interrupted");
  int finished = 0;
  const int status = interrupt(out, SIGINT, true, finished);  // Ctrl-C: the whole group
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), finished < kRuns ? 130 : 0);
  // The index lists as done exactly the runs with a metrics.json, the others
  // as missing: none failed because it was interrupted.
  const auto done = finishedRuns(out);
  std::istringstream index(slurp(out / "index.csv"));
  std::string line;
  int rows = 0, done_rows = 0;
  std::getline(index, line);
  while (std::getline(index, line)) {
    ++rows;
    const auto quote = line.find('"', 1);
    ASSERT_NE(quote, std::string::npos) << line;
    const std::string run = "runs/" + line.substr(1, quote - 1);
    const bool is_done = line.find(",done,") != std::string::npos;
    done_rows += is_done;
    EXPECT_EQ(is_done, done.contains(run)) << line;
    if (!is_done) {
      EXPECT_NE(line.find(",missing,"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(rows, kRuns);
  EXPECT_EQ(done_rows, static_cast<int>(done.size()));
  resumeAndCompare(out);
  fs::remove_all(out);
}

TEST_F(SweepCli, ABadSweepFileIsBadInputAndWritesNothing) {
  const fs::path out = freshDirectory("sweep-bad");
  const auto result =
      swarmsim("sweep " SWARMSIM_TEST_DATA "/experiment/undeclared_parameter.yaml --quiet --out " + out.string());
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("undeclared_parameter.yaml:5:3: grid.speed: parameter 'speed' is not declared"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(swarmsim("sweep").status, 2);
  EXPECT_EQ(swarmsim("sweep " + kSweep + " --jobs 0").status, 2);
}

}  // namespace
