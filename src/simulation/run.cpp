#include "simulation/run.h"

#include "simulation/outputs.h"

namespace swarmsim::simulation {

Result<bool> runToEnd(Simulation& simulation, const RunOptions& options) {
  if (auto ready = prepareOutputDirectory(options.output_directory); !ready) return ready;
  const long total = simulation.scenario().definition.control_steps;
  const auto observe = [&]() -> Result<bool> {
    for (auto* observer : options.observers)
      if (auto seen = observer->observe(simulation); !seen) return seen;
    return true;
  };
  if (auto seen = observe(); !seen) return seen;
  while (!simulation.finished()) {
    simulation.step();
    if (auto seen = observe(); !seen) return seen;
    if (options.progress && simulation.stepsDone() % options.progress_every == 0)
      options.progress(simulation.stepsDone(), total);
  }
  for (auto* observer : options.observers)
    if (auto finished = observer->finish(); !finished) return finished;
  return writeRunOutputs(simulation, options.output_directory);
}

}  // namespace swarmsim::simulation
