#include "simulation/run.h"

#include "simulation/outputs.h"

namespace swarmsim::simulation {

Result<bool> runToEnd(Simulation& simulation, const RunOptions& options) {
  if (auto ready = prepareOutputDirectory(options.output_directory); !ready) return ready;
  const long total = simulation.scenario().definition.control_steps;
  while (!simulation.finished()) {
    simulation.step();
    if (options.progress && simulation.stepsDone() % options.progress_every == 0)
      options.progress(simulation.stepsDone(), total);
  }
  return writeRunOutputs(simulation, options.output_directory);
}

}  // namespace swarmsim::simulation
