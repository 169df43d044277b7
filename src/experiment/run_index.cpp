#include "experiment/run_index.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "common/files.h"
#include "common/json.h"
#include "simulation/outputs.h"

namespace swarmsim::experiment {

namespace fs = std::filesystem;

namespace {

// The first of the run's parameters whose value in metrics.json is another
// one, as "name=value, expected value"; empty when all agree.
std::string otherParameter(const Json& metrics, const RunSpec& run) {
  const Json* given = metrics.find("parameters");
  for (const auto& [name, value] : run.parameters) {
    const Json* found = given ? given->find(name) : nullptr;
    if (!found || found->type != Json::Type::string || found->text != value)
      return name + "=" + (found ? found->text : "missing") + ", expected " + value;
  }
  return "";
}

}  // namespace

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::vector<std::string>> readCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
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

const char* statusName(RunRecord::Status status) {
  switch (status) {
    case RunRecord::Status::done: return "done";
    case RunRecord::Status::failed: return "failed";
    case RunRecord::Status::missing: return "missing";
    case RunRecord::Status::corrupt: return "corrupt";
  }
  return "?";
}

const std::vector<std::string>& indexedMetrics() {
  static const std::vector<std::string> names{"robots",          "prey_delivered",
                                              "individual_efficiency", "prey_passed",
                                              "interference_steps", "partition_steps",
                                              "strategy_cost"};
  return names;
}

const std::vector<std::string>& allocationMetrics() {
  static const std::vector<std::string> names{"optimal_ratio", "prey_bound",    "ratio",
                                              "ratio_error",   "storer_share", "convergence_time"};
  return names;
}

const std::vector<std::string>& divisionOfLabourMetrics() {
  static const std::vector<std::string> names{
      "subtask_switches", "specialisation_mean", "division_of_labour_index", "assembled_share",
      "assembled_seconds", "grips_made", "grips_broken", "tsd_count", "tsd_open", "tsd_mean",
      "tsd_median", "tsd_max"};
  return names;
}

bool isScenarioMetric(std::string_view name) {
  return name.find('.') != std::string_view::npos  // an observer's
         || name.starts_with("task_") || name.starts_with("objects_stored") || name == "first_store_time" ||
         name.starts_with("energy_") || name == "physics_faults";
}

std::string runFolder(const std::string& sweep_folder, const RunSpec& run) {
  return (fs::path(sweep_folder) / "runs" / run.id).string();
}

RunRecord readRun(const RunSpec& run, const std::string& folder) {
  RunRecord record;
  if (const auto metrics = readFile((fs::path(folder) / "metrics.json").string())) {
    const auto parsed = parseJson(*metrics);
    const Json* seed = parsed.value ? parsed.value->find("seed") : nullptr;
    if (!parsed.value) {
      record.status = RunRecord::Status::corrupt;
      record.message = "metrics.json is not valid JSON (" + parsed.error + ")";
    } else if (!seed || seed->text != std::to_string(run.seed)) {
      record.status = RunRecord::Status::corrupt;
      record.message = "metrics.json is of another run (seed " + (seed ? seed->text : "missing") +
                       ", expected " + std::to_string(run.seed) + ")";
    } else if (const auto other = otherParameter(*parsed.value, run); !other.empty()) {
      // Same id and seed (they do not depend on the fixed parameters), but not this run.
      record.status = RunRecord::Status::corrupt;
      record.message = "metrics.json is of another run (" + other + ")";
    } else {
      record.status = RunRecord::Status::done;
      for (const auto& [name, value] : parsed.value->members) {
        if (value.type == Json::Type::number) record.metrics[name] = value.number;
        if (value.type == Json::Type::null) record.metrics[name] = std::nullopt;
      }
      if (const Json* plugins = parsed.value->find("plugins"))
        for (const Json& plugin : plugins->items) {
          const Json* path = plugin.find("path");
          const Json* hash = plugin.find("hash");
          record.plugins.emplace_back(path ? path->text : "", hash ? hash->text : "");
        }
    }
    return record;
  }
  if (const auto failure = readFile((fs::path(folder) / "failure.json").string())) {
    const auto parsed = parseJson(*failure);
    const Json* reason = parsed.value ? parsed.value->find("reason") : nullptr;
    record.status = RunRecord::Status::failed;
    record.message = reason ? reason->text : "failure.json unreadable";
  }
  return record;
}

Result<bool> writeIndex(const SweepDefinition& sweep, const std::vector<RunSpec>& runs,
                        const std::vector<RunRecord>& records, const std::string& sweep_folder) {
  std::vector<std::string> metrics = indexedMetrics();
  std::vector<std::string> optional = allocationMetrics();
  optional.insert(optional.end(), divisionOfLabourMetrics().begin(), divisionOfLabourMetrics().end());
  for (const auto& m : optional)
    if (std::any_of(records.begin(), records.end(),
                    [&](const RunRecord& r) { return r.metrics.contains(m); }))
      metrics.push_back(m);
  std::set<std::string> task_metrics;  // named after the scenario's tasks and object types
  for (const RunRecord& r : records)
    for (const auto& [name, value] : r.metrics)
      if (isScenarioMetric(name)) task_metrics.insert(name);
  metrics.insert(metrics.end(), task_metrics.begin(), task_metrics.end());
  std::ostringstream csv;
  csv << "run,scenario";
  for (const auto& axis : sweep.grid) csv << "," << csvField("param_" + axis.parameter);
  const bool plugins = std::any_of(records.begin(), records.end(),
                                   [](const RunRecord& r) { return !r.plugins.empty(); });
  csv << ",repetition,seed,status";
  for (const auto& m : metrics) csv << "," << m;
  csv << (plugins ? ",plugins" : "") << ",message\n";
  csv.precision(17);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& run = runs[i];
    const auto& record = records[i];
    csv << csvField(run.id) << "," << csvField(run.scenario->name);
    for (const auto& [name, value] : run.grid_point) csv << "," << csvField(value);
    csv << "," << run.repetition << "," << run.seed << "," << statusName(record.status);
    for (const auto& m : metrics) {
      csv << ",";
      if (const auto found = record.metrics.find(m); found != record.metrics.end() && found->second)
        csv << *found->second;
    }
    if (plugins) {
      std::string used;
      for (const auto& [path, hash] : record.plugins) used += (used.empty() ? "" : ";") + path + "@" + hash;
      csv << "," << csvField(used);
    }
    csv << "," << csvField(record.message) << "\n";
  }
  return simulation::writeAtomically((fs::path(sweep_folder) / "index.csv").string(), csv.str());
}

}  // namespace swarmsim::experiment
