#pragma once
// A run's result files (docs/outputs.md). Every file is written to a
// temporary name and renamed; metrics.json goes last, so a folder with a
// metrics.json holds a complete run.
#include <string>

#include "common/result.h"
#include "simulation/swarm_run.h"

namespace swarmsim::simulation {

// Creates `directory` and removes a previous run's metrics.json from it, so
// that an interrupted run never leaves one behind that looks complete.
Result<bool> prepareOutputDirectory(const std::string& directory);

// metrics.json, timeseries.csv, robots.csv, switches.csv,
// interference_map.csv, scenario.resolved.yaml.
Result<bool> writeRunOutputs(const SwarmRun& run, const std::string& directory);

// Writes `text` to path + ".partial" and renames it to `path`.
Result<bool> writeAtomically(const std::string& path, const std::string& text);

// The metrics.json text (deterministic: same run, same bytes).
std::string metricsJson(const SwarmRun& run);
std::string timeseriesCsv(const SwarmRun& run);
// One row per robot: its division of labour (docs/outputs.md).
std::string robotsCsv(const SwarmRun& run);
// One row per t_TSD interval, in the order they began.
std::string switchesCsv(const SwarmRun& run);
// objects.csv: each loose object's start, highest point, path, whether and
// when it was stored, and where it ended (written when the scenario has any).
std::string objectsCsv(const SwarmRun& run);

}  // namespace swarmsim::simulation
