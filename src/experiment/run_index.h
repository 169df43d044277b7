#pragma once
// The state of a sweep folder: which runs finished (a valid metrics.json
// whose seed is the run's), which failed (failure.json) and which are
// missing, and the index.csv that lists them all with their key metrics.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "experiment/sweep.h"

namespace swarmsim::experiment {

struct RunRecord {
  enum class Status { done, failed, missing, corrupt };
  Status status = Status::missing;
  std::string message;  // why it failed, or what is wrong with its folder
  // The numbers of metrics.json; nullopt for a null, such as the
  // convergence_time of a run whose allocation never settled.
  std::map<std::string, std::optional<double>> metrics;
  // The plugins it used (metrics.json's plugins): path and content hash.
  std::vector<std::pair<std::string, std::string>> plugins;
};

const char* statusName(RunRecord::Status status);

// A CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text);
// CSV text as rows of fields; quoted fields may hold commas, doubled quotes
// and line breaks.
std::vector<std::vector<std::string>> readCsv(const std::string& text);

// Reads one run's folder.
RunRecord readRun(const RunSpec& run, const std::string& folder);

// The folder of `run` inside a sweep folder.
std::string runFolder(const std::string& sweep_folder, const RunSpec& run);

// index.csv: one row per run, in sweep order, written atomically. Grid
// parameters are the columns param_NAME; metrics keep metrics.json's names;
// a null is an empty field; `plugins` (when a run used any) lists each
// plugin as PATH@HASH, separated by ';'.
Result<bool> writeIndex(const SweepDefinition& sweep, const std::vector<RunSpec>& runs,
                        const std::vector<RunRecord>& records, const std::string& sweep_folder);

// The metrics every index row shows, in this order.
const std::vector<std::string>& indexedMetrics();
// The allocation metrics of a sequential task (E2), indexed after those:
// each a column only when some run has it (a number or null), so that
// sweeps whose runs lack them get no empty columns.
const std::vector<std::string>& allocationMetrics();
// The division-of-labour metrics (E3, E4; a scenario's
// outputs.division_of_labour), indexed after those in the same way.
const std::vector<std::string>& divisionOfLabourMetrics();
// The metrics named after what a scenario declares: its task graph's
// (task_rank, task_finished_SUBTASK, ...) and its loose objects'
// (objects_stored, objects_stored_TYPE, first_store_time, and the energy
// keys; docs/outputs.md), the watchdog's physics_faults, and observers'
// metrics (OBSERVER.metric), indexed when some run has them.
bool isScenarioMetric(std::string_view name);

}  // namespace swarmsim::experiment
