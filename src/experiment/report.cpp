#include "experiment/report.h"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

#include "common/files.h"
#include "common/json.h"
#include "experiment/run_index.h"
#include "experiment/statistics.h"
#include "scenario/scenario_loader.h"
#include "simulation/outputs.h"

extern char** environ;

namespace swarmsim::experiment {

namespace fs = std::filesystem;

namespace {

using Row = std::vector<std::string>;

std::string number(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

// One of a summary's statistics; empty without values.
std::string statistic(const Summary& s, double value) { return s.count ? number(value) : ""; }

// A field's number; nullopt when it is empty (no value) or not a number.
std::optional<double> parseNumber(std::string_view field) {
  double value = 0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || error != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

// A line's comma-separated fields, for files of numbers without quotes
// (timeseries.csv), which can be long: `fields` is reused, not reallocated.
void splitLine(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

std::map<std::string, std::size_t> columnsOf(const Row& header) {
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  return column;
}

using Key = std::vector<std::string>;  // a combination: scenario, then grid values
using Named = std::vector<std::pair<std::string, std::string>>;

// The grid values of `key` by parameter name; `key` holds no value of `except`.
Named gridValues(const std::vector<std::string>& parameters, const Key& key, const std::string& except = "") {
  Named named;
  std::size_t k = 1;
  for (const auto& p : parameters)
    if (p != except) named.emplace_back(p.substr(std::string("param_").size()), key[k++]);
  return named;
}

// A file name part from parameter values: "strategy=partitioned,robots=18".
std::string label(const Named& values) {
  std::string out;
  for (const auto& [name, value] : values) {
    if (!out.empty()) out += ",";
    out += name + "=";
    for (const char c : value) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  }
  return out.empty() ? "all" : out;
}

// The columns of a sequential task's timeseries.csv (docs/outputs.md) that
// the report averages over repetitions.
const std::vector<std::string>& allocationSeries() {
  static const std::vector<std::string> names{"ratio", "storer_share", "gathered_share"};
  return names;
}

// When robots left, broke down or joined in `run` (its metrics.json's later
// convergence segments), as "1800;2400"; the same in every run of a
// combination, since events come from the scenario.
std::string populationChanges(const fs::path& folder, const std::string& run) {
  const auto text = readFile((folder / "runs" / run / "metrics.json").string());
  if (!text) return "";
  const JsonParse parsed = parseJson(*text);
  const Json* segments = parsed.value ? parsed.value->find("convergence") : nullptr;
  std::string times;
  if (!segments) return times;
  for (const Json& segment : segments->items)
    if (const Json* from = segment.find("from"); from && from->number > 0)
      times += (times.empty() ? "" : ";") + from->text;
  return times;
}

// The allocation columns of the runs' timeseries.csv per row (rows matched
// by step): mean and Student-t 95 % interval on the mean over the runs with
// a value (a ratio field is empty while there is no harvester). "" when no
// run's timeseries.csv has a ratio column.
std::string allocationTimeseries(const fs::path& folder, const std::vector<std::string>& runs) {
  const auto& series = allocationSeries();
  struct Sample {
    std::string time;
    std::vector<std::vector<double>> values;  // per series, one per run with a value
  };
  std::map<long, Sample> samples;  // by step
  std::vector<std::string_view> fields;
  for (const auto& run : runs) {
    const std::string text = readFile((folder / "runs" / run / "timeseries.csv").string()).value_or("");
    std::string_view rest = text;
    const auto nextLine = [&] {
      const std::size_t end = rest.find('\n');
      splitLine(rest.substr(0, end), fields);
      rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);
    };
    nextLine();
    const auto position = [&](std::string_view name) {
      return static_cast<std::size_t>(std::find(fields.begin(), fields.end(), name) - fields.begin());
    };
    const std::size_t width = fields.size(), step_at = position("step"), time_at = position("time");
    std::vector<std::size_t> series_at;
    for (const auto& name : series) series_at.push_back(position(name));
    // Without a ratio column the run is not of a sequential task.
    if (series_at[0] == width || step_at == width || time_at == width) continue;
    while (!rest.empty()) {
      nextLine();
      const auto step = fields.size() == width ? parseNumber(fields[step_at]) : std::nullopt;
      if (!step) continue;
      Sample& sample = samples[static_cast<long>(*step)];
      if (sample.time.empty()) sample.time = fields[time_at];
      sample.values.resize(series.size());
      for (std::size_t k = 0; k < series.size(); ++k)
        if (const auto value = series_at[k] < width ? parseNumber(fields[series_at[k]]) : std::nullopt)
          sample.values[k].push_back(*value);
    }
  }
  if (samples.empty()) return "";
  std::ostringstream csv;
  csv << "step,time";
  for (const auto& m : series) csv << "," << m << "_mean," << m << "_ci_low," << m << "_ci_high," << m << "_n";
  csv << "\n";
  for (const auto& [step, sample] : samples) {
    csv << step << "," << sample.time;
    for (const auto& values : sample.values) {
      const Summary s = summarise(values);
      csv << "," << statistic(s, s.mean) << "," << statistic(s, s.mean - s.ci95) << ","
          << statistic(s, s.mean + s.ci95) << "," << s.count;
    }
    csv << "\n";
  }
  return csv.str();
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
  const auto column = columnsOf(header);
  for (const char* needed : {"run", "scenario", "status"})
    if (!column.contains(needed))
      return fileError(index_file.string(), std::string("not a sweep index: no column '") + needed + "'");
  std::vector<std::string> parameters, metrics;
  bool after_status = false;
  for (const auto& name : header) {
    if (name.starts_with("param_")) parameters.push_back(name);
    if (name == "message") after_status = false;
    if (after_status && name != "plugins") metrics.push_back(name);
    if (name == "status") after_status = true;
  }

  // Group the finished runs by scenario and parameter values.
  struct Group {
    std::vector<std::string> runs;
    std::map<std::string, std::vector<double>> values;  // per metric, of the runs that have it
  };
  std::map<Key, Group> groups;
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
    if (row[column.at("status")] != "done") continue;
    const std::string& run = row[column.at("run")];
    Key key{row[column.at("scenario")]};
    for (const auto& p : parameters) key.push_back(row[column.at(p)]);
    Group& group = groups[key];
    group.runs.push_back(run);
    ++outcome.runs;
    for (const auto& m : metrics)
      if (const auto value = parseNumber(row[column.at(m)])) group.values[m].push_back(*value);
    outline_run.emplace(key[0], run);
    if (column.contains(map_column) && row[column.at(map_column)] == options.map_value) {
      Key map_key{key[0]};
      for (const auto& p : parameters)
        if (p != map_column) map_key.push_back(row[column.at(p)]);
      map_runs[map_key].push_back(run);
    }
  }

  // The report's folders hold this report's files only: an earlier report's
  // maps, series and figures (another --map value, fewer runs) would be
  // taken for this one's.
  const fs::path out = folder / "report";
  for (const char* own : {"maps", "outlines", "timeseries", "figures"})
    if (fs::remove_all(out / own, error); error)
      return fileError((out / own).string(), "cannot remove an earlier report's files: " + error.message());
  fs::create_directories(out / "maps", error);
  if (!error) fs::create_directories(out / "outlines", error);
  if (error) return fileError(out.string(), "cannot create the report folder: " + error.message());

  // Allocation over time, per combination of a sequential task.
  std::map<Key, std::string> timeseries_file;  // relative to the report folder
  std::map<Key, std::string> population_changes;  // "1800;2400": s, from a run's metrics.json
  if (static_cast<long>(groups.size()) > options.timeseries_limit)
    outcome.timeseries_note = "allocation over time skipped: " + std::to_string(groups.size()) +
                              " combinations, more than --timeseries " +
                              std::to_string(options.timeseries_limit);
  for (const auto& [key, group] : groups) {
    if (!outcome.timeseries_note.empty()) break;
    const std::string csv = allocationTimeseries(folder, group.runs);
    if (csv.empty()) continue;
    const std::string name = "timeseries/" + key[0] + "__" + label(gridValues(parameters, key)) + ".csv";
    fs::create_directories(out / "timeseries", error);
    if (error) return fileError((out / "timeseries").string(), "cannot create it: " + error.message());
    if (auto written = simulation::writeAtomically((out / name).string(), csv); !written)
      return written.errors();
    timeseries_file[key] = name;
    population_changes[key] = populationChanges(folder, group.runs.front());
  }

  // Allocation and division-of-labour metrics may be null (a run that
  // never settled has no convergence_time, one without a switch-over no
  // tsd_mean): their statistics say over how many runs.
  const auto counted = [](const std::string& m) {
    const auto& allocation = allocationMetrics();
    const auto& labour = divisionOfLabourMetrics();
    return std::find(allocation.begin(), allocation.end(), m) != allocation.end() ||
           std::find(labour.begin(), labour.end(), m) != labour.end() || isScenarioMetric(m);
  };
  std::ostringstream summary;
  summary << "scenario";
  for (const auto& p : parameters) summary << "," << csvField(p);
  summary << ",runs";
  for (const auto& m : metrics) {
    summary << "," << m << "_mean," << m << "_sd," << m << "_ci95," << m << "_ci_low," << m << "_ci_high";
    if (counted(m)) summary << "," << m << "_n";
  }
  if (!timeseries_file.empty()) summary << ",timeseries,population_changes";
  summary << "\n";
  for (const auto& [key, group] : groups) {
    for (std::size_t i = 0; i < key.size(); ++i) summary << (i ? "," : "") << csvField(key[i]);
    summary << "," << group.runs.size();
    for (const auto& m : metrics) {
      const auto found = group.values.find(m);
      const Summary s = summarise(found == group.values.end() ? std::vector<double>{} : found->second);
      summary << "," << statistic(s, s.mean) << "," << statistic(s, s.sd) << ","
              << statistic(s, s.ci95) << "," << statistic(s, s.mean - s.ci95) << ","
              << statistic(s, s.mean + s.ci95);
      if (counted(m)) summary << "," << s.count;
    }
    if (!timeseries_file.empty()) {
      const auto file = timeseries_file.find(key);
      summary << "," << (file == timeseries_file.end() ? "" : csvField(file->second)) << ","
              << population_changes[key];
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
    Named named = gridValues(parameters, key, map_column);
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
