#include "simulation/outputs.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/json.h"
#include "swarmsim/version.h"

namespace swarmsim::simulation {

namespace fs = std::filesystem;

namespace {

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}


std::string interferenceCsv(const InterferenceMap& map) {
  std::ostringstream out;
  out << "column,row,x,y,count\n";
  for (long row = 0; row < map.rows; ++row)
    for (long column = 0; column < map.columns; ++column) {
      const auto count = map.counts[static_cast<std::size_t>(row * map.columns + column)];
      if (count == 0) continue;
      out << column << ',' << row << ',' << number(map.origin.x() + column * map.cell) << ','
          << number(map.origin.y() + row * map.cell) << ',' << count << '\n';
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

std::string metricsJson(const Simulation& simulation) {
  const auto& definition = simulation.scenario().definition;
  const Metrics& m = simulation.metrics();
  const auto robots = static_cast<long>(simulation.robots().size());
  const long cost = m.interferenceSteps() + m.partitionSteps();
  std::ostringstream out;
  out << "{\n";
  out << "  \"scenario\": " << jsonQuoted(definition.name) << ",\n";
  out << "  \"scenario_hash\": \"" << hexHash(definition.hash) << "\",\n";
  out << "  \"swarmsim_version\": " << jsonQuoted(kVersion) << ",\n";
  out << "  \"seed\": " << definition.seed << ",\n";
  out << "  \"parameters\": {";
  bool first = true;
  for (const auto& [key, value] : definition.parameters) {
    out << (first ? "" : ",") << "\n    " << jsonQuoted(key) << ": " << jsonQuoted(value);
    first = false;
  }
  out << (first ? "" : "\n  ") << "},\n";
  out << "  \"robots\": " << robots << ",\n";
  out << "  \"control_steps\": " << simulation.stepsDone() << ",\n";
  out << "  \"simulated_seconds\": " << number(simulation.world().time()) << ",\n";
  out << "  \"prey_delivered\": " << m.preyDelivered() << ",\n";
  out << "  \"individual_efficiency\": "
      << number(robots ? static_cast<double>(m.preyDelivered()) / robots : 0.0) << ",\n";
  out << "  \"prey_passed\": " << m.preyPassed() << ",\n";
  out << "  \"interference_steps\": " << m.interferenceSteps() << ",\n";
  out << "  \"partition_steps\": " << m.partitionSteps() << ",\n";
  out << "  \"strategy_cost\": " << cost << "\n";
  out << "}\n";
  return out.str();
}

std::string timeseriesCsv(const Simulation& simulation) {
  const Metrics& m = simulation.metrics();
  const double dt = simulation.scenario().definition.world.physics.control_step;
  std::ostringstream out;
  out << "step,time";
  for (const auto& name : m.subtasks()) out << ',' << name;
  out << ",carrying,delivered\n";
  for (const auto& row : m.timeseries()) {
    out << row.step << ',' << number(row.step * dt);
    for (long count : row.robots_per_subtask) out << ',' << count;
    out << ',' << row.carrying << ',' << row.delivered << '\n';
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

Result<bool> writeRunOutputs(const Simulation& simulation, const std::string& directory) {
  const fs::path dir(directory);
  const auto& definition = simulation.scenario().definition;
  struct File {
    const char* name;
    std::string text;
  };
  std::vector<File> files{{"scenario.resolved.yaml", definition.resolved_yaml},
                          {"timeseries.csv", timeseriesCsv(simulation)}};
  if (simulation.metrics().keepsMap())
    files.push_back({"interference_map.csv", interferenceCsv(simulation.metrics().interferenceMap())});
  files.push_back({"metrics.json", metricsJson(simulation)});
  for (const auto& file : files)
    if (auto written = writeAtomically((dir / file.name).string(), file.text); !written) return written;
  return true;
}

}  // namespace swarmsim::simulation
