#include "simulation/outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "behaviours/harvester_storer.h"
#include "common/json.h"
#include "model/allocation.h"
#include "model/flow_model.h"
#include "swarmsim/version.h"

namespace swarmsim::simulation {

namespace fs = std::filesystem;

namespace {

std::string numberOrNull(const std::optional<double>& v) { return v ? jsonNumber(*v) : "null"; }
std::string numberOrEmpty(const std::optional<double>& v) { return v ? jsonNumber(*v) : ""; }

// The split between harvesters and storers over the run, in scenarios whose
// robots report those subtasks (docs/outputs.md, "Allocation").
struct Allocation {
  bool reported = false;
  std::vector<double> times, storers, harvesters;  // one per timeseries row
  model::SettledAllocation settled;
};

Allocation allocationOf(const SwarmRun& run) {
  const Metrics& m = run.metrics();
  const auto& names = m.subtasks();
  const auto column = [&](std::string_view name) -> std::optional<std::size_t> {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names.begin());
  };
  const auto harvest = column(behaviours::kHarvest), store = column(behaviours::kStore);
  Allocation a;
  if (!harvest && !store) return a;
  a.reported = true;
  const double dt = run.scenario().definition.world.physics.control_step;
  for (const auto& row : m.timeseries()) {
    const auto count = [&](const std::optional<std::size_t>& k) {
      return k ? static_cast<double>(row.robots_per_subtask[*k]) : 0.0;
    };
    a.times.push_back(static_cast<double>(row.step) * dt);
    a.storers.push_back(count(store));
    a.harvesters.push_back(count(harvest));
  }
  a.settled = model::settleAllocation(a.times, a.storers, a.harvesters, m.populationChanges(),
                                      run.time(), run.scenario().definition.outputs.convergence);
  return a;
}

std::string interferenceCsv(const InterferenceMap& map) {
  std::ostringstream out;
  out << "column,row,x,y,count\n";
  for (long row = 0; row < map.rows; ++row)
    for (long column = 0; column < map.columns; ++column) {
      const auto count = map.counts[static_cast<std::size_t>(row * map.columns + column)];
      if (count == 0) continue;
      out << column << ',' << row << ',' << jsonNumber(map.origin.x() + column * map.cell) << ','
          << jsonNumber(map.origin.y() + row * map.cell) << ',' << count << '\n';
    }
  return out.str();
}

}  // namespace

Result<bool> writeAtomically(const std::string& path, const std::string& text) {
  const fs::path temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) return fileError(path, "cannot write file");
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) return fileError(path, "cannot rename into place: " + error.message());
  return true;
}

std::string metricsJson(const SwarmRun& run) {
  const auto& definition = run.scenario().definition;
  const Metrics& m = run.metrics();
  const long robots = definition.robotCount();
  const long cost = m.interferenceSteps() + m.partitionSteps();
  std::ostringstream out;
  out << "{\n";
  out << "  \"scenario\": " << jsonQuoted(definition.name) << ",\n";
  out << "  \"scenario_hash\": \"" << hexHash(definition.hash) << "\",\n";
  out << "  \"swarmsim_version\": " << jsonQuoted(kVersion) << ",\n";
  out << "  \"tier\": \"" << (definition.tier == scenario::Tier::abstract ? "abstract" : "physics")
      << "\",\n";
  out << "  \"seed\": " << definition.seed << ",\n";
  out << "  \"parameters\": {";
  bool first = true;
  for (const auto& [key, value] : definition.parameters) {
    out << (first ? "" : ",") << "\n    " << jsonQuoted(key) << ": " << jsonQuoted(value);
    first = false;
  }
  out << (first ? "" : "\n  ") << "},\n";
  out << "  \"robots\": " << robots << ",\n";
  out << "  \"robots_working_at_end\": " << run.workingRobots() << ",\n";
  out << "  \"control_steps\": " << run.stepsDone() << ",\n";
  out << "  \"simulated_seconds\": " << jsonNumber(run.time()) << ",\n";
  out << "  \"prey_delivered\": " << m.preyDelivered() << ",\n";
  out << "  \"individual_efficiency\": "
      << jsonNumber(robots ? static_cast<double>(m.preyDelivered()) / static_cast<double>(robots) : 0.0)
      << ",\n";
  out << "  \"prey_passed\": " << m.preyPassed() << ",\n";
  out << "  \"interference_steps\": " << m.interferenceSteps() << ",\n";
  out << "  \"partition_steps\": " << m.partitionSteps() << ",\n";
  if (const Allocation a = allocationOf(run); a.reported) {
    const auto flow = model::predictFlow(definition);
    std::optional<double> error;
    if (flow) {
      out << "  \"optimal_ratio\": " << jsonNumber(flow->ratio) << ",\n";
      out << "  \"prey_bound\": " << jsonNumber(flow->prey_per_run) << ",\n";
      if (a.settled.ratio) error = std::abs(*a.settled.ratio - flow->ratio);
    }
    out << "  \"ratio\": " << numberOrNull(a.settled.ratio) << ",\n";
    out << "  \"ratio_error\": " << numberOrNull(error) << ",\n";
    out << "  \"storer_share\": " << numberOrNull(a.settled.share) << ",\n";
    out << "  \"convergence_time\": " << numberOrNull(a.settled.segments.front().convergence_time) << ",\n";
    out << "  \"convergence\": [";
    for (std::size_t k = 0; k < a.settled.segments.size(); ++k)
      out << (k ? ", " : "") << "{\"from\": " << jsonNumber(a.settled.segments[k].from)
          << ", \"time\": " << numberOrNull(a.settled.segments[k].convergence_time) << "}";
    out << "],\n";
  }
  out << "  \"strategy_cost\": " << cost << "\n";
  out << "}\n";
  return out.str();
}

std::string timeseriesCsv(const SwarmRun& run) {
  const Metrics& m = run.metrics();
  const double dt = run.scenario().definition.world.physics.control_step;
  const Allocation a = allocationOf(run);
  const double final_delivered = static_cast<double>(m.preyDelivered());
  std::ostringstream out;
  out << "step,time";
  for (const auto& name : m.subtasks()) out << ',' << name;
  out << ",carrying,delivered";
  if (a.reported) out << ",ratio,storer_share,gathered_share";
  out << '\n';
  const auto& rows = m.timeseries();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    out << row.step << ',' << jsonNumber(static_cast<double>(row.step) * dt);
    for (long count : row.robots_per_subtask) out << ',' << count;
    out << ',' << row.carrying << ',' << row.delivered;
    if (a.reported) {
      out << ',' << numberOrEmpty(model::storerHarvesterRatio(a.storers[i], a.harvesters[i])) << ','
          << numberOrEmpty(model::storerShare(a.storers[i], a.harvesters[i])) << ','
          << (final_delivered > 0 ? jsonNumber(static_cast<double>(row.delivered) / final_delivered) : "");
    }
    out << '\n';
  }
  return out.str();
}

Result<bool> prepareOutputDirectory(const std::string& directory) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) return fileError(directory, "cannot create output folder: " + error.message());
  fs::remove(fs::path(directory) / "metrics.json", error);
  if (error) return fileError(directory, "cannot remove an old metrics.json: " + error.message());
  return true;
}

Result<bool> writeRunOutputs(const SwarmRun& run, const std::string& directory) {
  const fs::path dir(directory);
  const auto& definition = run.scenario().definition;
  struct File {
    const char* name;
    std::string text;
  };
  std::vector<File> files{{"scenario.resolved.yaml", definition.resolved_yaml},
                          {"timeseries.csv", timeseriesCsv(run)}};
  if (run.metrics().keepsMap())
    files.push_back({"interference_map.csv", interferenceCsv(run.metrics().interferenceMap())});
  files.push_back({"metrics.json", metricsJson(run)});
  for (const auto& file : files)
    if (auto written = writeAtomically((dir / file.name).string(), file.text); !written) return written;
  return true;
}

}  // namespace swarmsim::simulation
