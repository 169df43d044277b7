// swarmsim_sweep_bench: how long the full E1 sweep (scenarios/interference/
// sweep.yaml, 8,000 one-hour runs) takes on this machine, from a fixed sample
// of it: N = 1, 4, ..., 40 (mean 20.5 robots, as in the full grid), both
// strategies, both arenas, one repetition, run through the sweep runner with
// 1 and with 2 jobs. The sample's wall time times (full runs / sample runs)
// is the extrapolation, since the sample's mean N is the full sweep's.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "behaviours/builtin_controllers.h"
#include "bench_options.h"
#include "plugins/catalogue.h"
#include "experiment/sweep_runner.h"

namespace {

using namespace swarmsim;

double seconds(const experiment::SweepDefinition& sweep, int jobs, const std::string& folder) {
  std::filesystem::remove_all(folder);
  experiment::SweepOptions options;
  options.out = folder;
  options.jobs = jobs;
  const auto start = std::chrono::steady_clock::now();
  const auto summary = experiment::runSweep(sweep, options);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!summary || summary->failed > 0) {
    std::fprintf(stderr, "sweep_bench: the sample failed: %s\n",
                 summary ? "a run failed" : formatAll(summary.errors()).c_str());
    std::exit(1);
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  plugins::setProcessBuiltins(behaviours::builtinControllers());
  auto options = bench::parseOptions(argc, argv, "swarmsim_sweep_bench");
  if (options.scenario.ends_with("narrow_nest.yaml"))
    options.scenario = SWARMSIM_SOURCE_DIR "/scenarios/interference/sweep.yaml";
  auto loaded = experiment::loadSweep(options.scenario);
  if (!loaded) {
    std::fputs(formatAll(loaded.errors()).c_str(), stderr);
    return 2;
  }
  const experiment::SweepDefinition full = loaded.value();
  const long full_runs = static_cast<long>(full.runs().size());
  experiment::SweepDefinition sample = full;
  sample.repetitions = 1;
  for (auto& axis : sample.grid)
    if (axis.parameter == "robots") {
      axis.values.clear();
      for (int n = 1; n <= 40; n += options.quick ? 13 : 3) axis.values.push_back(std::to_string(n));
    }
  // --quick: a tenth of an hour, a smoke test of the benchmark itself.
  const double steps_scale = options.quick ? 10 : 1;
  if (options.quick) sample.parameters["control_steps"] = "1800";
  const long sample_runs = static_cast<long>(sample.runs().size());
  const std::string folder = (std::filesystem::temp_directory_path() /
                              ("swarmsim_sweep_bench." + std::to_string(getpid()))).string();
  std::printf("sample: %ld of the %ld runs of %s%s\n", sample_runs, full_runs, full.name.c_str(),
              options.quick ? " (each a tenth of an hour)" : "");
  std::printf("%5s %12s %16s %10s\n", "jobs", "sample (s)", "full sweep (min)", "speed-up");
  double one_job = 0;
  for (const int jobs : {1, 2}) {
    std::vector<double> times;
    for (int r = 0; r < options.runs; ++r) times.push_back(seconds(sample, jobs, folder));
    const double t = bench::median(times);
    if (jobs == 1) one_job = t;
    std::printf("%5d %12.2f %16.1f %10.2f\n", jobs, t,
                t * steps_scale * full_runs / sample_runs / 60, one_job / t);
    std::fflush(stdout);
  }
  std::printf("(median of %d runs each)\n", options.runs);
  std::filesystem::remove_all(folder);
  return 0;
}
