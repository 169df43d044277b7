#pragma once
// A whole run: build, step to the end, write the result files.
#include <functional>
#include <memory>
#include <string>

#include "common/result.h"
#include "simulation/prepared_scenario.h"

namespace swarmsim::simulation {

struct RunOptions {
  std::string output_directory;
  // Called every `progress_every` steps with (steps done, total steps).
  std::function<void(long, long)> progress;
  long progress_every = 100;
};

Result<bool> runScenario(std::shared_ptr<const PreparedScenario> scenario, const RunOptions& options);

}  // namespace swarmsim::simulation
