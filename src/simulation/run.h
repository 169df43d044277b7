#pragma once
// A whole run: step a built simulation to the end, write the result files.
#include <functional>
#include <string>

#include "common/result.h"
#include "simulation/simulation.h"

namespace swarmsim::simulation {

struct RunOptions {
  std::string output_directory;
  // Called every `progress_every` steps with (steps done, total steps).
  std::function<void(long, long)> progress;
  long progress_every = 100;
};

Result<bool> runToEnd(Simulation& simulation, const RunOptions& options);

}  // namespace swarmsim::simulation
