// A run whose step or observer never returns escapes the wall-time limit's
// check between steps; a watchdog ends the process once the limit and its
// grace have passed, says why, and leaves no results.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "model/tiers.h"
#include "simulation/run.h"
#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScenario = SWARMSIM_SOURCE_DIR "/scenarios/interference/narrow_nest.yaml";

// Stands for a video writer blocked on a full pipe: its third look hangs.
class HangingObserver : public RunObserver {
 public:
  Result<bool> observe() override {
    if (++looks_ == 3) std::this_thread::sleep_for(std::chrono::seconds(60));
    return true;
  }
  Result<bool> finish() override { return true; }

 private:
  int looks_ = 0;
};

class HungRun : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(out_);
    fs::create_directories(out_);
  }
  void TearDown() override { fs::remove_all(out_); }
  RunOptions options(double limit) const {
    RunOptions o;
    o.output_directory = out_.string();
    o.limits.wall_seconds = limit;
    o.hung_grace = 0.3;
    o.discard_on_failure = {video().string()};
    return o;
  }
  fs::path video() const { return out_ / "video.mp4"; }
  const fs::path out_ = fs::temp_directory_path() / "swarmsim_hung_run";
};

TEST_F(HungRun, EndsTheProcessWithStatusOneOnceTheLimitAndItsGraceHavePassed) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // the watchdog is a thread
  std::ofstream(video()) << "the frames so far";
  EXPECT_EXIT(
      {
        auto run = model::buildRun(testing::prepareFile(kScenario, {}, 1, 50));
        HangingObserver hanging;
        RunOptions o = options(0.2);
        o.observers.push_back(&hanging);
        (void)runToEnd(**run, o);
        std::exit(0);
      },
      ::testing::ExitedWithCode(1),
      "narrow_nest.yaml: run stopped: the wall-time limit of 0.2 s passed 0.3 s ago inside one "
      "control step or observer that has not returned; no results written");
  EXPECT_FALSE(fs::exists(video()));
  EXPECT_FALSE(fs::exists(out_ / "metrics.json"));
}

TEST_F(HungRun, ARunWithinItsLimitFinishesAndKeepsItsFiles) {
  std::ofstream(video()) << "a whole video";
  auto run = model::buildRun(testing::prepareFile(kScenario, {}, 1, 50));
  ASSERT_TRUE(run.ok()) << formatAll(run.errors());
  const auto done = runToEnd(**run, options(600));
  ASSERT_TRUE(done.ok()) << formatAll(done.errors());
  EXPECT_TRUE(fs::exists(video()));
  EXPECT_TRUE(fs::exists(out_ / "metrics.json"));
}

}  // namespace
}  // namespace swarmsim::simulation
