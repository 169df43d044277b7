#pragma once
// A whole run: step a built simulation to the end, write the result files.
#include <functional>
#include <string>
#include <vector>

#include "common/result.h"
#include "simulation/swarm_run.h"

namespace swarmsim::simulation {

// Sees the run before its first step and after every step (videos,
// recordings); an error stops the run. Each observer knows its run.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual Result<bool> observe() = 0;
  // After the last step, before the result files are written.
  virtual Result<bool> finish() = 0;
};

// What one run may use before it is stopped (0: no limit). A run stopped
// writes no result files; its error says which limit and where it was.
struct ResourceLimits {
  double wall_seconds = 0;  // s of wall-clock time
  long memory_mb = 0;       // MB resident
};

struct RunOptions {
  std::string output_directory;
  ResourceLimits limits;
  // A step or an observer that never returns escapes the check between
  // steps: this long after the wall-time limit the process prints why and
  // exits with status 1, as a sweep would kill it.
  double hung_grace = 5;  // s
  // Files a failed run must not leave to pass for a finished run's (videos).
  std::vector<std::string> discard_on_failure;
  std::vector<RunObserver*> observers;
  // Called every `progress_every` steps with (steps done, total steps).
  std::function<void(long, long)> progress;
  long progress_every = 100;
};

// Steps `run` to its end and writes its result files; an event that cannot
// be carried out fails the run, without result files.
Result<bool> runToEnd(SwarmRun& run, const RunOptions& options);

}  // namespace swarmsim::simulation
