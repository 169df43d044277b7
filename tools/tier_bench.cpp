// swarmsim_tier_bench: what the cheaper tiers of the E2 experiments cost.
// The abstract agent tier runs one simulated hour of the asymmetric arena
// at N = 10, 1,000 and 10,000 (target: 10,000 agents in under a second on
// one core); the model tier answers for the same scenario (target:
// milliseconds). Loading the scenario is excluded, building the run is not.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "behaviours/builtin_controllers.h"
#include "bench_options.h"
#include "plugins/catalogue.h"
#include "model/prediction.h"
#include "scenario/scenario_loader.h"
#include "simulation/prepared_scenario.h"
#include "model/tiers.h"

namespace {

using namespace swarmsim;
using bench::Clock;
using bench::orExit;
using bench::since;

scenario::ScenarioDefinition e2(const std::string& file, long robots, long steps,
                                std::uint64_t seed) {
  scenario::LoadOptions options;
  options.parameters = {{"robots", std::to_string(robots)}, {"tier", "abstract"},
                        {"control_steps", std::to_string(steps)}};
  options.seed = seed;
  return orExit(scenario::loadScenario(file, options));
}

double timeAbstractRun(const std::string& file, long robots, long steps, std::uint64_t seed) {
  auto prepared = orExit(model::prepareRun(e2(file, robots, steps, seed)));
  const auto start = Clock::now();
  auto run = orExit(model::buildRun(prepared));
  while (!run->finished()) run->step();
  return since(start);
}

double timeModel(const std::string& file, long robots, long steps) {
  const auto definition = e2(file, robots, steps, 1);
  const auto start = Clock::now();
  orExit(model::predict(definition));
  return since(start);
}

}  // namespace

int main(int argc, char** argv) {
  plugins::setProcessBuiltins(behaviours::builtinControllers());
  auto options = bench::parseOptions(argc, argv, "swarmsim_tier_bench");
  if (options.scenario.find("interference") != std::string::npos)
    options.scenario = SWARMSIM_SOURCE_DIR "/scenarios/abstract/asymmetric.yaml";
  const long steps = options.quick ? 1800 : 18000;
  std::printf("%-9s %7s %8s %12s %16s\n", "tier", "robots", "steps", "seconds", "agent-steps/s");
  for (long robots : {10L, 1000L, 10000L}) {
    std::vector<double> seconds;
    for (int r = 0; r < options.runs; ++r)
      seconds.push_back(timeAbstractRun(options.scenario, robots, steps, 1 + r));
    const double t = bench::median(seconds);
    std::printf("%-9s %7ld %8ld %12.4f %16.3g\n", "abstract", robots, steps, t,
                static_cast<double>(robots) * steps / t);
    std::fflush(stdout);
  }
  for (long robots : {10L, 10000L}) {
    std::vector<double> seconds;
    for (int r = 0; r < options.runs; ++r) seconds.push_back(timeModel(options.scenario, robots, steps));
    std::printf("%-9s %7ld %8ld %12.4f\n", "model", robots, steps, bench::median(seconds));
  }
  std::printf("(median of %d runs each; one thread; %s)\n", options.runs, options.scenario.c_str());
  return 0;
}
