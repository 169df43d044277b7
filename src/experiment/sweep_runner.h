#pragma once
// Running a sweep on this machine: one process per run, so that a crash, an
// exception or a runaway run fails that run alone. Every run writes its own
// folder atomically (metrics.json last); a folder with a valid metrics.json
// is finished and is never run again, which is what makes a sweep resumable.
#include <functional>
#include <string>
#include <vector>

#include "common/result.h"
#include "plugins/catalogue.h"
#include "experiment/run_index.h"
#include "experiment/sweep.h"
#include "simulation/run.h"

namespace swarmsim::experiment {

struct SweepProgress {
  long total = 0, done = 0, failed = 0, running = 0;
  long skipped = 0;  // finished before this invocation
  double elapsed = 0;  // s
};

struct SweepOptions {
  std::string out;     // the sweep folder
  int jobs = 0;        // parallel runs; 0 = one per core
  bool extend = false;  // accept a sweep file that differs from the folder's
  bool retry_failed = false;
  // Finished runs made with a plugin that has changed since (another hash,
  // or no longer loaded) are refused; with this, they are run again.
  bool redo_changed_plugins = false;
  // Where the runs' plugins are loaded and their controllers and observers
  // looked up; nullptr = plugins::processCatalogue().
  plugins::Catalogue* catalogue = nullptr;
  std::function<void(const SweepProgress&)> progress;  // a few times a second
};

struct SweepSummary {
  long total = 0, done = 0, failed = 0, skipped = 0;
  // Runs found with broken results (truncated or foreign metrics.json), or
  // made with a plugin that changed, and run again: "id: what was wrong".
  std::vector<std::string> redone;
  bool interrupted = false;  // by SIGINT or SIGTERM; the index holds what finished
};

// Makes `out` this sweep's folder (manifest sweep.json, a copy of the sweep
// file, runs/), or refuses a folder that holds another sweep unless `extend`.
Result<bool> claimSweepFolder(const SweepDefinition& sweep, const std::string& out, bool extend);

Result<SweepSummary> runSweep(const SweepDefinition& sweep, const SweepOptions& options);

// One run in this process, into `folder` (created; emptied first). What a
// sweep's child process does, and what `swarmsim run` does for an emitted job.
Result<bool> runOne(const RunSpec& run, const std::string& folder,
                    plugins::Catalogue* catalogue = nullptr,
                    const simulation::ResourceLimits& limits = {});

}  // namespace swarmsim::experiment
