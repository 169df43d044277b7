#pragma once
// The state of a sweep folder: which runs finished (a valid metrics.json
// whose seed is the run's), which failed (failure.json) and which are
// missing, and the index.csv that lists them all with their key metrics.
#include <map>
#include <string>
#include <vector>

#include "common/result.h"
#include "experiment/sweep.h"

namespace swarmsim::experiment {

struct RunRecord {
  enum class Status { done, failed, missing, corrupt };
  Status status = Status::missing;
  std::string message;  // why it failed, or what is wrong with its folder
  std::map<std::string, double> metrics;  // the numbers of metrics.json
};

const char* statusName(RunRecord::Status status);

// Reads one run's folder.
RunRecord readRun(const RunSpec& run, const std::string& folder);

// The folder of `run` inside a sweep folder.
std::string runFolder(const std::string& sweep_folder, const RunSpec& run);

// index.csv: one row per run, in sweep order, written atomically. Grid
// parameters are the columns param_NAME; metrics keep metrics.json's names.
Result<bool> writeIndex(const SweepDefinition& sweep, const std::vector<RunSpec>& runs,
                        const std::vector<RunRecord>& records, const std::string& sweep_folder);

// The metrics every index row shows, in this order.
const std::vector<std::string>& indexedMetrics();

}  // namespace swarmsim::experiment
