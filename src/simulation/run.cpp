#include "simulation/run.h"

#include "simulation/outputs.h"

namespace swarmsim::simulation {

Result<bool> runToEnd(SwarmRun& run, const RunOptions& options) {
  if (auto ready = prepareOutputDirectory(options.output_directory); !ready) return ready;
  const long total = run.scenario().definition.control_steps;
  const auto observe = [&]() -> Result<bool> {
    for (auto* observer : options.observers)
      if (auto seen = observer->observe(); !seen) return seen;
    return true;
  };
  if (auto seen = observe(); !seen) return seen;
  while (!run.finished()) {
    run.step();
    if (run.failure()) return *run.failure();
    if (auto seen = observe(); !seen) return seen;
    if (options.progress && run.stepsDone() % options.progress_every == 0)
      options.progress(run.stepsDone(), total);
  }
  for (auto* observer : options.observers)
    if (auto finished = observer->finish(); !finished) return finished;
  return writeRunOutputs(run, options.output_directory);
}

}  // namespace swarmsim::simulation
