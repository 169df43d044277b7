#include "experiment/report.h"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "common/files.h"
#include "experiment/statistics.h"
#include "scenario/scenario_loader.h"
#include "simulation/outputs.h"

extern char** environ;

namespace swarmsim::experiment {

namespace fs = std::filesystem;

namespace {

using Row = std::vector<std::string>;

// RFC 4180 fields: quoted ones may hold commas, doubled quotes and newlines.
std::vector<Row> readCsv(const std::string& text) {
  std::vector<Row> rows;
  Row row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    any = true;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      row.push_back(std::move(field));
      field.clear();
      rows.push_back(std::move(row));
      row.clear();
      any = false;
    } else if (c != '\r') {
      field += c;
    }
  }
  if (any) {
    row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}


std::string number(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

// A file name part from parameter values: "strategy=partitioned,robots=18".
std::string label(const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  for (const auto& [name, value] : values) {
    if (!out.empty()) out += ",";
    out += name + "=";
    for (const char c : value) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  }
  return out.empty() ? "all" : out;
}

// Runs the plotting script; "" when it drew the figures, else why not.
std::string drawFigures(const std::string& report_directory) {
  const std::string script = SWARMSIM_SOURCE_DIR "/tools/plot_report.py";
  // Debian's python3-matplotlib belongs to Debian's interpreter.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::vector<std::string> args{python, script, report_directory};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    return "figures skipped: python3 not found (apt-get install python3-matplotlib)";
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3)
    return "figures skipped: matplotlib or numpy missing (apt-get install python3-matplotlib python3-numpy; tools/setup does)";
  return "figures failed: " + script + " ended with status " +
         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

}  // namespace

Result<ReportOutcome> writeReport(const ReportOptions& options) {
  const fs::path folder(options.folder);
  const fs::path index_file = folder / "index.csv";
  std::error_code error;
  if (!fs::exists(index_file, error))
    return fileError(index_file.string(), "no index: is " + options.folder + " a sweep folder? (swarmsim sweep writes it)");
  const auto rows = readCsv(readFile(index_file.string()).value_or(""));
  if (rows.empty()) return fileError(index_file.string(), "empty index");
  const Row& header = rows.front();
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* needed : {"run", "scenario", "status"})
    if (!column.contains(needed))
      return fileError(index_file.string(), std::string("not a sweep index: no column '") + needed + "'");
  std::vector<std::string> parameters, metrics;
  bool after_status = false;
  for (const auto& name : header) {
    if (name.starts_with("param_")) parameters.push_back(name);
    if (name == "message") after_status = false;
    if (after_status) metrics.push_back(name);
    if (name == "status") after_status = true;
  }

  // Group the finished runs by scenario and parameter values.
  using Key = std::vector<std::string>;  // scenario, then parameters
  std::map<Key, std::map<std::string, std::vector<double>>> groups;
  std::map<Key, long> group_runs;
  std::map<Key, std::vector<std::string>> map_runs;  // runs whose interference maps are summed
  std::map<std::string, std::string> outline_run;    // scenario -> a run to read its arena from
  ReportOutcome outcome;
  const std::string map_column = "param_" + options.map_parameter;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const Row& row = rows[r];
    if (row.size() != header.size())
      return fileError(index_file.string(), "row " + std::to_string(r + 1) + " has " +
                                                std::to_string(row.size()) + " fields, the header " +
                                                std::to_string(header.size()));
    if (row[column["status"]] != "done") continue;
    Key key{row[column["scenario"]]};
    for (const auto& p : parameters) key.push_back(row[column[p]]);
    ++group_runs[key];
    ++outcome.runs;
    for (const auto& m : metrics)
      if (!row[column[m]].empty()) groups[key][m].push_back(std::stod(row[column[m]]));
    outline_run.emplace(key[0], row[column["run"]]);
    if (column.contains(map_column) && row[column[map_column]] == options.map_value) {
      Key map_key{key[0]};
      for (const auto& p : parameters)
        if (p != map_column) map_key.push_back(row[column[p]]);
      map_runs[map_key].push_back(row[column["run"]]);
    }
  }

  const fs::path out = folder / "report";
  fs::create_directories(out / "maps", error);
  fs::create_directories(out / "outlines", error);
  if (error) return fileError(out.string(), "cannot create the report folder: " + error.message());

  std::ostringstream summary;
  summary << "scenario";
  for (const auto& p : parameters) summary << "," << p;
  summary << ",runs";
  for (const auto& m : metrics) summary << "," << m << "_mean," << m << "_sd," << m << "_ci95," << m << "_ci_low," << m << "_ci_high";
  summary << "\n";
  for (const auto& [key, values] : groups) {
    for (std::size_t i = 0; i < key.size(); ++i) summary << (i ? "," : "") << key[i];
    summary << "," << group_runs[key];
    for (const auto& m : metrics) {
      const auto found = values.find(m);
      const Summary s = summarise(found == values.end() ? std::vector<double>{} : found->second);
      summary << "," << number(s.mean) << "," << number(s.sd) << "," << number(s.ci95) << ","
              << number(s.mean - s.ci95) << "," << number(s.mean + s.ci95);
    }
    summary << "\n";
  }
  outcome.combinations = static_cast<long>(groups.size());
  if (auto written = simulation::writeAtomically((out / "summary.csv").string(), summary.str()); !written)
    return written.errors();

  // Interference maps summed over the repetitions (and runs) at the chosen value.
  for (const auto& [key, runs] : map_runs) {
    std::map<std::pair<long, long>, std::pair<std::pair<double, double>, long>> cells;
    for (const auto& run : runs) {
      const auto map = readCsv(readFile((folder / "runs" / run / "interference_map.csv").string()).value_or(""));
      for (std::size_t i = 1; i < map.size(); ++i) {
        if (map[i].size() != 5) continue;
        auto& cell = cells[{std::stol(map[i][0]), std::stol(map[i][1])}];
        cell.first = {std::stod(map[i][2]), std::stod(map[i][3])};
        cell.second += std::stol(map[i][4]);
      }
    }
    std::ostringstream csv;
    csv << "column,row,x,y,count\n";
    for (const auto& [at, cell] : cells)
      csv << at.first << "," << at.second << "," << number(cell.first.first) << ","
          << number(cell.first.second) << "," << cell.second << "\n";
    std::vector<std::pair<std::string, std::string>> named;
    std::size_t k = 1;
    for (const auto& p : parameters)
      if (p != map_column) named.emplace_back(p.substr(6), key[k++]);
    named.emplace_back(options.map_parameter, options.map_value);
    const std::string name = key[0] + "__" + label(named) + "__runs=" + std::to_string(runs.size()) + ".csv";
    if (auto written = simulation::writeAtomically((out / "maps" / name).string(), csv.str()); !written)
      return written.errors();
    ++outcome.maps;
  }
  // Arena outlines for the maps, from each scenario's resolved file.
  for (const auto& [scenario_name, run] : outline_run) {
    const fs::path resolved = folder / "runs" / run / "scenario.resolved.yaml";
    auto definition = scenario::loadScenario(resolved.string(), {});
    if (!definition) continue;
    std::ostringstream csv;
    csv << "x,y\n";
    for (const auto& p : definition->world.arena.outline.points) csv << number(p.x()) << "," << number(p.y()) << "\n";
    if (auto written = simulation::writeAtomically((out / "outlines" / (scenario_name + ".csv")).string(), csv.str()); !written)
      return written.errors();
  }
  outcome.directory = out.string();
  if (options.figures) {
    outcome.figures_note = drawFigures(out.string());
    outcome.figures_drawn = outcome.figures_note.empty();
  } else {
    outcome.figures_note = "figures not asked for";
  }
  return outcome;
}

}  // namespace swarmsim::experiment
