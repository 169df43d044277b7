// A sweep run through GNU parallel as emitted jobs, on two "machines" (two
// sweep folders, half the jobs each), collected into one folder, equals a
// local `swarmsim sweep` of the same file, run by run.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tools/cli_support.h"

namespace {

using namespace cli;

const std::string kSweep = SWARMSIM_TEST_DATA "/experiment/cli_sweep.yaml";

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SweepOnGnuParallel, CollectedResultsEqualALocalSweep) {
  if (shell("parallel --version >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "GNU parallel is not installed (Debian's parallel; tools/setup installs it)";
  const fs::path dir = freshDirectory("parallel");
  fs::create_directories(dir);
  const std::string d = dir.string();
  // Two hosts' worth of jobs: each half of the runs, into its own folder.
  ASSERT_EQ(swarmsim("sweep " + kSweep + " --quiet --out " + d + "/m1 --emit-jobs " + d + "/jobs1.txt").status, 0);
  ASSERT_EQ(swarmsim("sweep " + kSweep + " --quiet --out " + d + "/m2 --emit-jobs " + d + "/jobs2.txt").status, 0);
  EXPECT_EQ(shell("wc -l < " + d + "/jobs1.txt | grep -qx 12"), 0) << "one command per run";
  ASSERT_EQ(shell("head -n 6 " + d + "/jobs1.txt | parallel --will-cite -j 2"), 0);
  ASSERT_EQ(shell("tail -n 6 " + d + "/jobs2.txt | parallel --will-cite -j 2"), 0);
  const auto partial = swarmsim("collect " + kSweep + " --out " + d + "/only_m1 " + d + "/m1");
  EXPECT_EQ(partial.status, 1);
  EXPECT_NE(partial.output.find("6 missing"), std::string::npos) << partial.output;
  const auto merged = swarmsim("collect " + kSweep + " --out " + d + "/merged " + d + "/m1 " + d + "/m2");
  ASSERT_EQ(merged.status, 0) << merged.output;
  EXPECT_NE(merged.output.find("12 of 12 runs collected"), std::string::npos) << merged.output;

  ASSERT_EQ(swarmsim("sweep " + kSweep + " --quiet --out " + d + "/local").status, 0);
  long compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "local" / "runs")) {
    if (entry.path().filename() != "metrics.json" && entry.path().filename() != "timeseries.csv")
      continue;
    const auto relative = fs::relative(entry.path(), dir / "local");
    EXPECT_TRUE(slurp(entry.path()) == slurp(dir / "merged" / relative)) << relative;
    ++compared;
  }
  EXPECT_EQ(compared, 24);
  EXPECT_TRUE(slurp(dir / "local" / "index.csv") == slurp(dir / "merged" / "index.csv"));
  fs::remove_all(dir);
}

TEST(SweepOnSlurm, TheArrayJobRunsOneCommandPerTask) {
  const fs::path dir = freshDirectory("slurm");
  const auto emitted = swarmsim("sweep " + kSweep + " --quiet --out " + (dir / "sweep").string() +
                                " --emit-slurm " + (dir / "job").string());
  ASSERT_EQ(emitted.status, 0) << emitted.output;
  const std::string script = slurp(dir / "job" / "sweep.slurm");
  EXPECT_NE(script.find("#SBATCH --array=1-12"), std::string::npos) << script;
  // Task 3 as Slurm would start it: the third run's folder appears.
  ASSERT_EQ(shell("SLURM_ARRAY_TASK_ID=3 bash " + (dir / "job" / "sweep.slurm").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "sweep" / "runs" / "narrow_nest" / "robots=6,strategy=partitioned" /
                         "rep-002" / "metrics.json"));
  fs::remove_all(dir);
}

}  // namespace
