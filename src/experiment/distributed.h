#pragma once
// Sweeps on cluster tools instead of a scheduler of our own: one shell
// command per run for GNU parallel, a Slurm array job, and collecting the
// run folders that several machines wrote back into one sweep folder.
#include <string>
#include <vector>

#include "common/result.h"
#include "experiment/sweep.h"

namespace swarmsim::experiment {

// `swarmsim run` for one run of `sweep` into its folder under
// `sweep_folder`, with the sweep's limits, runnable from any working
// directory on any host that sees the same paths; `plugins` are given to it
// as --plugin (absolute paths).
std::string runCommand(const std::string& swarmsim, const SweepDefinition& sweep, const RunSpec& run,
                       const std::string& sweep_folder, const std::vector<std::string>& plugins = {});

// One command per unfinished run, one per line (GNU parallel: `parallel <
// FILE`, or `parallel --sshloginfile HOSTS < FILE`). Claims the folder.
Result<long> emitJobs(const SweepDefinition& sweep, const std::string& sweep_folder,
                      const std::string& file, const std::string& swarmsim,
                      const std::vector<std::string>& plugins = {});

// DIR/jobs.txt and DIR/sweep.slurm, an array job running line
// $SLURM_ARRAY_TASK_ID of it. Claims the folder.
Result<long> emitSlurm(const SweepDefinition& sweep, const std::string& sweep_folder,
                       const std::string& dir, const std::string& swarmsim,
                       const std::vector<std::string>& plugins = {});

struct CollectReport {
  long total = 0, collected = 0;
  std::vector<std::string> missing;     // run ids no source finished
  std::vector<std::string> duplicated;  // finished in several sources with the same results
  std::vector<std::string> conflicting; // finished in several sources with different results
};

// Copies every finished run found in `sources` (sweep folders or copies of
// them) into `sweep_folder`, checks each against its seed and parameters,
// and writes the index.
Result<CollectReport> collect(const SweepDefinition& sweep, const std::string& sweep_folder,
                              const std::vector<std::string>& sources);

}  // namespace swarmsim::experiment
