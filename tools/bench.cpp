// swarmsim_bench: robot control steps per second on the E1 narrow-nest
// scenario, for both levels of detail, at N = 10, 40 and 1,000 (the last in
// the arena scaled to the same density). Sensors, controllers, prey handling,
// physics and metrics all included; world building excluded. One thread.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench_options.h"
#include "scenario/scenario_loader.h"
#include "simulation/prepared_scenario.h"
#include "simulation/simulation.h"

namespace {

using namespace swarmsim;

struct Case {
  const char* level_of_detail;
  long robots;
  double scale;  // arena lengths multiplied by this
  long steps;
};

void scale(world::Polygon& polygon, double factor) {
  for (auto& p : polygon.points) p *= factor;
}

// Same density at a larger N: every length in the plane grows by `factor`.
void scaleArena(scenario::ScenarioDefinition& d, double factor) {
  scale(d.world.arena.outline, factor);
  for (auto& zone : d.world.zones) scale(zone.area, factor);
  for (auto& light : d.world.lights) light.position.head<2>() *= factor;
  for (auto& group : d.groups) scale(group.placement, factor);
}

// Seconds of stepping for one run.
double timeRun(const std::string& file, const Case& c, std::uint64_t seed) {
  scenario::LoadOptions options;
  options.parameters = {{"robots", std::to_string(c.robots)},
                        {"level_of_detail", c.level_of_detail}};
  options.seed = seed;
  auto definition = scenario::loadScenario(file, options);
  if (!definition) {
    std::fputs(formatAll(definition.errors()).c_str(), stderr);
    std::exit(2);
  }
  definition->control_steps = c.steps;
  scaleArena(*definition, c.scale);
  auto prepared = simulation::prepare(std::move(*definition));
  if (!prepared) {
    std::fputs(formatAll(prepared.errors()).c_str(), stderr);
    std::exit(2);
  }
  auto simulation = simulation::Simulation::create(*prepared);
  if (!simulation) {
    std::fputs(formatAll(simulation.errors()).c_str(), stderr);
    std::exit(2);
  }
  const auto start = std::chrono::steady_clock::now();
  while (!(*simulation)->finished()) (*simulation)->step();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const auto [file, runs, quick] = bench::parseOptions(argc, argv, "swarmsim_bench");
  const long k = quick ? 10 : 1;
  const std::vector<Case> cases = {
      {"kinematic", 10, 1, 18000 / k}, {"kinematic", 40, 1, 18000 / k},
      {"kinematic", 1000, 5, 1000 / k}, {"dynamic", 10, 1, 1500 / k},
      {"dynamic", 40, 1, 500 / k},      {"dynamic", 1000, 5, 20 / k},
  };
  std::printf("%-10s %6s %8s %14s %12s %12s\n", "detail", "robots", "steps", "robot-steps/s",
              "us/robot-step", "x real time");
  for (const Case& c : cases) {
    std::vector<double> seconds;
    for (int r = 0; r < runs; ++r) seconds.push_back(timeRun(file, c, 1 + r));
    const double t = bench::median(seconds);
    const double robot_steps = static_cast<double>(c.robots) * c.steps;
    const double simulated = c.steps * 0.2;
    std::printf("%-10s %6ld %8ld %14.0f %12.2f %12.1f\n", c.level_of_detail, c.robots, c.steps,
                robot_steps / t, 1e6 * t / robot_steps, simulated / t);
    std::fflush(stdout);
  }
  std::printf("(median of %d runs each; one thread)\n", runs);
  return 0;
}
