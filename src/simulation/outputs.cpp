#include "simulation/outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/json.h"
#include "control/sequential_task.h"
#include "simulation/allocation.h"
#include "swarmsim/version.h"

namespace swarmsim::simulation {

namespace fs = std::filesystem;

namespace {

std::string numberOrNull(const std::optional<double>& v) { return v ? jsonNumber(*v) : "null"; }
std::string numberOrEmpty(const std::optional<double>& v) { return v ? jsonNumber(*v) : ""; }

// Units finished of each subtask and objects stored of each type, as of
// timeseries row `row`, by name.
tasks::Progress progressAt(const Metrics& m, const TimeseriesRow& row) {
  // The count in `counts` of `name`'s place in `names`; 0 if not there.
  const auto lookup = [](const std::vector<std::string>& names, const std::vector<long>& counts,
                         const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? 0.0 : static_cast<double>(counts[static_cast<std::size_t>(it - names.begin())]);
  };
  return {[&m, &row, lookup](const std::string& name) { return lookup(m.subtasks(), row.finished_per_subtask, name); },
          [&m, &row, lookup](const std::string& type) { return lookup(m.objectTypes(), row.stored_per_type, type); }};
}

// The task graph's ratio constraints, each on its parallel task.
struct RatioConstraint {
  std::size_t task;
  const tasks::Constraint* ratio;
};
std::vector<RatioConstraint> ratioConstraints(const tasks::TaskGraph& graph) {
  std::vector<RatioConstraint> out;
  for (std::size_t t = 0; t < graph.tasks.size(); ++t)
    for (const tasks::Constraint& c : graph.tasks[t].constraints) out.push_back({t, &c});
  return out;
}

// The column, or metrics.json key, of objects of `type` stored.
std::string storedKey(const std::string& prefix, const std::string& type) {
  return type.empty() ? prefix : prefix + "_" + type;
}

// metrics.json's object keys: how many were stored, of each type, and when
// the first was (docs/outputs.md, "Objects").
std::string objectsJson(const Metrics& m) {
  std::ostringstream out;
  std::optional<double> first;
  std::map<std::string, long> stored;
  for (const std::string& type : m.objectTypes()) stored[type] = 0;
  long total = 0;
  for (const ObjectTrack& o : m.objects()) {
    if (o.stored_at) first = std::min(first.value_or(*o.stored_at), *o.stored_at);
    if (!o.stored) continue;
    ++stored[o.type];
    ++total;
  }
  out << "  \"objects\": " << m.objects().size() << ",\n";
  out << "  \"objects_stored\": " << total << ",\n";
  for (const std::string& type : m.objectTypes())
    if (!type.empty()) out << "  " << jsonQuoted(storedKey("objects_stored", type)) << ": " << stored[type] << ",\n";
  out << "  \"first_store_time\": " << numberOrNull(first) << ",\n";
  const std::optional<double> energy = m.energy();
  out << "  \"energy_per_object\": "
      << numberOrNull(energy && total > 0 ? std::optional(*energy / static_cast<double>(total)) : std::nullopt)
      << ",\n";
  return out.str();
}

// metrics.json's task keys (docs/outputs.md, "Task graph"): per atomic
// subtask its units finished, throughput and settled allocation; per ratio
// its parts' shares and error at the end.
std::string taskGraphJson(const SwarmRun& run) {
  const tasks::TaskGraph& graph = run.scenario().definition.tasks;
  const Metrics& m = run.metrics();
  const auto& rows = m.timeseries();
  if (graph.empty() || rows.empty()) return "";
  std::ostringstream out;
  out << "  \"task_rank\": " << graph.rank() << ",\n";
  const tasks::Progress progress = progressAt(m, rows.back());
  const double hours = run.time() / 3600;
  const auto& names = m.subtasks();
  for (const std::string& subtask : graph.subtasks()) {
    // Robots on it, averaged over the rows of the run's second half.
    const auto it = std::find(names.begin(), names.end(), subtask);
    double robots = 0;
    long counted = 0;
    for (const TimeseriesRow& row : rows)
      if (2 * row.step >= rows.back().step) {
        robots += it == names.end() ? 0.0 : static_cast<double>(row.robots_per_subtask[static_cast<std::size_t>(it - names.begin())]);
        ++counted;
      }
    const double units = progress.finished(subtask);
    out << "  \"task_finished_" << subtask << "\": " << jsonNumber(units) << ",\n";
    out << "  \"task_throughput_" << subtask << "\": "
        << numberOrNull(hours > 0 ? std::optional<double>(units / hours) : std::nullopt) << ",\n";
    out << "  \"task_allocation_" << subtask << "\": " << jsonNumber(robots / static_cast<double>(counted))
        << ",\n";
  }
  for (const RatioConstraint& c : ratioConstraints(graph)) {
    const tasks::Task& task = graph.tasks[c.task];
    const tasks::RatioReading reading = tasks::readRatio(graph, c.task, *c.ratio, progress);
    for (std::size_t k = 0; k < task.parts.size(); ++k)
      out << "  \"task_share_" << graph.tasks[task.parts[k].task].name << "\": "
          << numberOrNull(reading.shares.empty() ? std::nullopt : std::optional<double>(reading.shares[k]))
          << ",\n";
    out << "  \"task_ratio_error_" << task.name << "\": " << numberOrNull(reading.error) << ",\n";
  }
  return out.str();
}

// The split between harvesters and storers over the run, in scenarios whose
// robots report those subtasks (docs/outputs.md, "Allocation").
struct Allocation {
  bool reported = false;
  std::vector<double> times, storers, harvesters;  // one per timeseries row
  SettledAllocation settled;
};

Allocation allocationOf(const SwarmRun& run) {
  const Metrics& m = run.metrics();
  const auto& names = m.subtasks();
  const auto column = [&](std::string_view name) -> std::optional<std::size_t> {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names.begin());
  };
  const auto harvest = column(sequential_task::kHarvest), store = column(sequential_task::kStore);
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
  a.settled = settleAllocation(a.times, a.storers, a.harvesters, m.populationChanges(),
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

// RFC 4180: quoted when it holds a comma, a quote or a line break.
std::string csvText(std::string_view text) {
  if (text.find_first_of(",\"\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string subtaskName(const Metrics& m, std::size_t k) {
  return k < m.subtasks().size() ? m.subtasks()[k] : "";
}

DivisionOfLabour divisionOfLabourOf(const SwarmRun& run) {
  return divisionOfLabour(run.metrics().ledger(), run.metrics().subtasks().size(), run.stepsDone(),
                          run.scenario().definition.world.physics.control_step,
                          run.scenario().groups.size());
}

// The run- and group-level division-of-labour keys of metrics.json, each
// line ending in a comma.
std::string divisionOfLabourJson(const SwarmRun& run) {
  const DivisionOfLabour d = divisionOfLabourOf(run);
  const Metrics& m = run.metrics();
  const double dt = run.scenario().definition.world.physics.control_step;
  const auto count = [&](long n) { return d.bodies ? std::to_string(n) : std::string("null"); };
  const auto measured = [&](const std::optional<double>& v) {
    return d.bodies ? numberOrNull(v) : std::string("null");
  };
  std::ostringstream out;
  out << "  \"subtask_switches\": " << d.switches << ",\n";
  out << "  \"specialisation_mean\": " << numberOrNull(d.specialisation_mean) << ",\n";
  out << "  \"division_of_labour_index\": " << numberOrNull(d.division_of_labour_index) << ",\n";
  out << "  \"assembled_share\": " << measured(d.assembled_share) << ",\n";
  out << "  \"assembled_seconds\": "
      << measured(static_cast<double>(d.assembled_steps) * dt) << ",\n";
  out << "  \"grips_made\": " << count(d.grips_made) << ",\n";
  out << "  \"grips_broken\": " << count(d.grips_broken) << ",\n";
  out << "  \"tsd_count\": " << count(d.tsd_count) << ",\n";
  out << "  \"tsd_open\": " << count(d.tsd_open) << ",\n";
  out << "  \"tsd_mean\": " << measured(d.tsd_mean) << ",\n";
  out << "  \"tsd_median\": " << measured(d.tsd_median) << ",\n";
  out << "  \"tsd_max\": " << measured(d.tsd_max) << ",\n";
  out << "  \"groups\": [";
  const auto& groups = run.scenario().groups;
  for (std::size_t g = 0; g < d.groups.size(); ++g) {
    const GroupResult& r = d.groups[g];
    out << (g ? "," : "") << "\n    {\"group\": " << jsonQuoted(groups[g].definition->name)
        << ", \"robots\": " << r.robots
        << ", \"robot_seconds\": " << jsonNumber(static_cast<double>(r.robot_steps) * dt)
        << ", \"subtask_share\": {";
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
      const std::optional<double> part =
          r.robot_steps > 0 ? std::optional<double>(static_cast<double>(r.steps[k]) /
                                                    static_cast<double>(r.robot_steps))
                            : std::nullopt;
      out << (k ? ", " : "") << jsonQuoted(subtaskName(m, k)) << ": " << numberOrNull(part);
    }
    out << "}, \"subtask_switches\": " << r.switches
        << ", \"specialisation_mean\": " << numberOrNull(r.specialisation_mean)
        << ", \"division_of_labour_index\": " << numberOrNull(r.division_of_labour_index)
        << ", \"assembled_share\": " << measured(r.assembled_share)
        << ", \"tsd_count\": " << count(r.tsd_count) << ", \"tsd_mean\": " << measured(r.tsd_mean)
        << "}";
  }
  out << (d.groups.empty() ? "" : "\n  ") << "],\n";
  return out.str();
}

}  // namespace

std::string robotsCsv(const SwarmRun& run) {
  const DivisionOfLabour d = divisionOfLabourOf(run);
  const Metrics& m = run.metrics();
  const double dt = run.scenario().definition.world.physics.control_step;
  const auto& groups = run.scenario().groups;
  const auto seconds = [&](long steps) { return jsonNumber(static_cast<double>(steps) * dt); };
  std::ostringstream out;
  out << "robot,group,model,state,working_steps,working_seconds";
  for (const auto& name : m.subtasks()) out << ',' << csvText("steps_" + name);
  for (const auto& name : m.subtasks()) out << ',' << csvText("seconds_" + name);
  out << ",switches,specialisation,assembled_seconds,grips_made,grips_broken,tsd_count,tsd_mean\n";
  for (std::size_t id = 0; id < d.robots.size(); ++id) {
    const RobotResult& r = d.robots[id];
    const PreparedGroup& group = groups[r.group];
    out << id << ',' << csvText(group.definition->name) << ',' << csvText(group.hardware->model->name)
        << ',' << fateName(r.fate) << ',' << r.working_steps << ',' << seconds(r.working_steps);
    for (long steps : r.steps) out << ',' << steps;
    for (long steps : r.steps) out << ',' << seconds(steps);
    out << ',' << r.switches << ',' << numberOrEmpty(r.specialisation) << ',';
    // The abstract tier has no bodies and no controller statuses: empty.
    if (r.bodies)
      out << seconds(r.assembled_steps) << ',' << r.grips_made << ',' << r.grips_broken << ','
          << r.tsd_count << ',' << numberOrEmpty(r.tsd_mean);
    else
      out << ",,,,";
    out << '\n';
  }
  return out.str();
}

std::string switchesCsv(const SwarmRun& run) {
  const DivisionOfLabour d = divisionOfLabourOf(run);
  const Metrics& m = run.metrics();
  const double dt = run.scenario().definition.world.physics.control_step;
  const auto& groups = run.scenario().groups;
  std::ostringstream out;
  out << "robot,group,start_time,end_time,duration,from,to,complete\n";
  for (const SwitchOver& s : d.switch_overs) {
    const RobotResult& r = d.robots[static_cast<std::size_t>(s.robot)];
    out << s.robot << ',' << csvText(groups[r.group].definition->name) << ','
        << jsonNumber(static_cast<double>(s.start) * dt) << ','
        << jsonNumber(static_cast<double>(s.end) * dt) << ','
        << jsonNumber(static_cast<double>(s.end - s.start) * dt) << ','
        << csvText(subtaskName(m, s.from)) << ',' << csvText(subtaskName(m, s.to)) << ','
        << (s.complete ? 1 : 0) << '\n';
  }
  return out.str();
}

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
    const auto& flow = run.scenario().flow_balance;
    std::optional<double> error;
    if (flow) {
      out << "  \"optimal_ratio\": " << jsonNumber(flow->ratio) << ",\n";
      out << "  \"prey_bound\": " << jsonNumber(flow->prey_bound) << ",\n";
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
  if (definition.outputs.division_of_labour) out << divisionOfLabourJson(run);
  if (const auto& plugins = run.scenario().plugins; !plugins.empty()) {
    out << "  \"plugins\": [";
    for (std::size_t k = 0; k < plugins.size(); ++k)
      out << (k ? "," : "") << "\n    {\"path\": " << jsonQuoted(plugins[k].path) << ", \"hash\": \""
          << hexHash(plugins[k].hash) << "\", \"built_against\": " << jsonQuoted(plugins[k].built_against)
          << "}";
    out << "\n  ],\n";
  }
  if (const auto& early = run.endedEarly())
    out << "  \"ended_early\": {\"observer\": " << jsonQuoted(early->observer)
        << ", \"reason\": " << jsonQuoted(early->reason) << ", \"time\": "
        << jsonNumber(static_cast<double>(early->step) * run.scenario().definition.world.physics.control_step)
        << "},\n";
  for (const ObservedMetric& metric : m.observedMetrics())
    out << "  " << jsonQuoted(metric.name) << ": "
        << (std::isfinite(metric.value) ? jsonNumber(metric.value) : std::string("null")) << ",\n";
  out << "  \"energy_used\": " << numberOrNull(m.energy()) << ",\n";
  out << "  \"physics_faults\": " << m.physicsFaults().size() << ",\n";
  out << taskGraphJson(run);
  if (!m.objects().empty()) out << objectsJson(m);
  out << "  \"strategy_cost\": " << cost << "\n";
  out << "}\n";
  return out.str();
}

std::string physicsFaultsCsv(const Metrics& m) {
  std::ostringstream out;
  out << "step,time,robot,group,cause\n";
  for (const PhysicsFault& f : m.physicsFaults())
    out << f.step << ',' << jsonNumber(f.time) << ',' << f.robot << ',' << csvText(f.group) << ','
        << csvText(f.cause) << '\n';
  return out.str();
}

std::string objectsCsv(const SwarmRun& run) {
  std::ostringstream out;
  out << "object,type,start_x,start_y,start_z,highest_z,path,stored,stored_at,end_x,end_y,end_z\n";
  for (const ObjectTrack& o : run.metrics().objects())
    out << csvText(o.name) << ',' << csvText(o.type) << ',' << jsonNumber(o.start.x()) << ','
        << jsonNumber(o.start.y()) << ',' << jsonNumber(o.start.z()) << ',' << jsonNumber(o.highest)
        << ',' << jsonNumber(o.path) << ',' << (o.stored ? "true" : "false") << ','
        << numberOrEmpty(o.stored_at) << ',' << jsonNumber(o.now.x()) << ',' << jsonNumber(o.now.y())
        << ',' << jsonNumber(o.now.z()) << '\n';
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
  for (const auto& name : m.subtasks()) out << ",finished_" << name;
  const tasks::TaskGraph& graph = run.scenario().definition.tasks;
  const auto ratios = ratioConstraints(graph);
  for (const RatioConstraint& c : ratios) {
    for (const tasks::Part& part : graph.tasks[c.task].parts) out << ",share_" << graph.tasks[part.task].name;
    out << ",ratio_error_" << graph.tasks[c.task].name;
  }
  for (const std::string& type : m.objectTypes()) out << ',' << csvText(storedKey("stored", type));
  for (const std::string& column : m.observedColumns()) out << ',' << csvText(column);
  out << '\n';
  const auto& rows = m.timeseries();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    out << row.step << ',' << jsonNumber(static_cast<double>(row.step) * dt);
    for (long count : row.robots_per_subtask) out << ',' << count;
    out << ',' << row.carrying << ',' << row.delivered;
    if (a.reported) {
      out << ',' << numberOrEmpty(storerHarvesterRatio(a.storers[i], a.harvesters[i])) << ','
          << numberOrEmpty(storerShare(a.storers[i], a.harvesters[i])) << ','
          << (final_delivered > 0 ? jsonNumber(static_cast<double>(row.delivered) / final_delivered) : "");
    }
    for (long units : row.finished_per_subtask) out << ',' << units;
    for (const RatioConstraint& c : ratios) {
      const tasks::RatioReading reading = tasks::readRatio(graph, c.task, *c.ratio, progressAt(m, row));
      for (std::size_t k = 0; k < graph.tasks[c.task].parts.size(); ++k)
        out << ',' << (reading.shares.empty() ? "" : jsonNumber(reading.shares[k]));
      out << ',' << numberOrEmpty(reading.error);
    }
    for (long stored : row.stored_per_type) out << ',' << stored;
    for (double value : row.observed) out << ',' << (std::isfinite(value) ? jsonNumber(value) : "");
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
                          {"timeseries.csv", timeseriesCsv(run)},
                          {"robots.csv", robotsCsv(run)},
                          {"switches.csv", switchesCsv(run)}};
  if (run.metrics().keepsMap())
    files.push_back({"interference_map.csv", interferenceCsv(run.metrics().interferenceMap())});
  if (!run.metrics().objects().empty()) files.push_back({"objects.csv", objectsCsv(run)});
  if (!run.metrics().physicsFaults().empty())
    files.push_back({"physics_faults.csv", physicsFaultsCsv(run.metrics())});
  files.push_back({"metrics.json", metricsJson(run)});
  for (const auto& file : files)
    if (auto written = writeAtomically((dir / file.name).string(), file.text); !written) return written;
  return true;
}

}  // namespace swarmsim::simulation
