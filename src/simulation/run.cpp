#include "simulation/run.h"

#include "simulation/outputs.h"
#include "simulation/simulation.h"

namespace swarmsim::simulation {

Result<bool> runScenario(std::shared_ptr<const PreparedScenario> scenario, const RunOptions& options) {
  auto simulation = Simulation::create(std::move(scenario));
  if (!simulation) return simulation.errors();
  if (auto ready = prepareOutputDirectory(options.output_directory); !ready) return ready;
  Simulation& run = **simulation;
  const long total = run.scenario().definition.control_steps;
  while (!run.finished()) {
    run.step();
    if (options.progress && run.stepsDone() % options.progress_every == 0)
      options.progress(run.stepsDone(), total);
  }
  return writeRunOutputs(run, options.output_directory);
}

}  // namespace swarmsim::simulation
