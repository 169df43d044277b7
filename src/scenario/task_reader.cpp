#include "scenario/task_reader.h"

#include <algorithm>
#include <map>
#include <set>

namespace swarmsim::scenario {

using tasks::Constraint;
using tasks::Kind;
using tasks::Part;
using tasks::Task;
using tasks::TaskGraph;

namespace {

// Task and subtask names: what a report's column or a DOT node can carry.
bool isName(const std::string& text) {
  if (text.empty() || !(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_'))
    return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

class TaskReader {
 public:
  TaskReader(Reader& r, const std::vector<world::ObstacleDefinition>& obstacles, TaskGraph& graph)
      : r_(r), graph_(graph) {
    for (const auto& o : obstacles)
      if (!o.type.empty() && std::find(types_.begin(), types_.end(), o.type) == types_.end())
        types_.push_back(o.type);
  }

  void read(const Field& f) {
    if (!r_.map(f)) return;
    // Names first: a part may name a task defined further down.
    const auto definitions = f.entries();
    for (const auto& [key, value] : definitions) {
      std::string name;
      if (!r_.read(key, name)) continue;
      if (!isName(name)) {
        r_.error(key, "a task's name is letters, digits and _, starting with a letter, got '" + name + "'");
        continue;
      }
      defined_[name] = graph_.tasks.size();
      graph_.tasks.push_back(Task{name, Kind::sequential, {}, {}, {}, r_.where(value)});
    }
    for (const auto& [key, value] : definitions) {
      std::string name;
      if (r_.read(key, name) && defined_.contains(name)) define(value, defined_[name]);
    }
  }

 private:
  void define(const Field& f, std::size_t t) {
    if (!r_.map(f, {"sequence", "parallel", "ratio", "delivers"}, {})) return;
    const auto kind = r_.oneOf(f, {"sequence", "parallel"});
    if (!kind) return;
    graph_.tasks[t].kind = *kind == "sequence" ? Kind::sequential : Kind::parallel;
    const Field parts = f[*kind];
    if (!r_.list(parts)) return;
    for (const Field& item : parts.items()) readPart(item, t);
    if (f["ratio"].present()) readRatio(f["ratio"], t);
    if (std::string type; r_.read(f["delivers"], type)) {
      if (std::find(types_.begin(), types_.end(), type) == types_.end())
        r_.error(f["delivers"], "no obstacle has type '" + type + "'; the scenario's types: " +
                                    (types_.empty() ? "none" : joinNames(types_, ", ")));
      else
        graph_.tasks[t].delivers = type;
    }
  }

  // NAME, or NAME* for any number of instances.
  void readPart(const Field& f, std::size_t t) {
    std::string text;
    if (!r_.read(f, text)) return;
    const bool many = !text.empty() && text.back() == '*';
    const std::string name = many ? text.substr(0, text.size() - 1) : text;
    if (!isName(name))
      return r_.error(f, "expected a task or subtask name (letters, digits and _), with * for any "
                         "number of instances, got '" + text + "'");
    std::size_t part = 0;
    if (const auto it = defined_.find(name); it != defined_.end()) {
      part = it->second;
    } else if (const auto a = atomic_.find(name); a != atomic_.end()) {
      part = a->second;
    } else {
      part = atomic_[name] = graph_.tasks.size();
      graph_.tasks.push_back(Task{name, Kind::atomic, {}, {}, {}, r_.where(f)});
    }
    graph_.tasks[t].parts.push_back(Part{part, many, r_.where(f)});
  }

  // {PART: WEIGHT, ...}: a positive weight for each part, e.g. 2 : 1.
  void readRatio(const Field& f, std::size_t t) {
    if (!r_.map(f)) return;
    Task& task = graph_.tasks[t];
    Constraint ratio{std::vector<double>(task.parts.size(), 0), r_.where(f)};
    std::vector<std::string> part_names;
    for (const Part& p : task.parts) part_names.push_back(graph_.tasks[p.task].name);
    bool ok = true;
    for (const auto& [key, value] : f.entries()) {
      std::string name;
      if (!r_.read(key, name)) continue;
      const auto at = std::find(part_names.begin(), part_names.end(), name);
      if (at == part_names.end()) {
        r_.error(key, "'" + name + "' is not a part of '" + task.name + "'; its parts: " +
                          joinNames(part_names, ", "));
        ok = false;
        continue;
      }
      ok = r_.read(value, ratio.weights[static_cast<std::size_t>(at - part_names.begin())],
                   Range::positive()) && ok;
    }
    std::vector<std::string> missing;
    for (std::size_t k = 0; k < part_names.size(); ++k)
      if (ratio.weights[k] == 0 && !f[part_names[k]].present()) missing.push_back(part_names[k]);
    if (!missing.empty()) {
      r_.error(f, "a ratio gives every part a share; missing: " + joinNames(missing, ", "));
      ok = false;
    }
    if (ok) task.constraints.push_back(ratio);
  }

  Reader& r_;
  TaskGraph& graph_;
  std::map<std::string, std::size_t> defined_, atomic_;
  std::vector<std::string> types_;  // the obstacles' types
};

}  // namespace

void readTasks(Reader& r, const Field& f, const std::vector<world::ObstacleDefinition>& obstacles,
               TaskGraph& graph) {
  if (!f.present()) return;
  TaskReader(r, obstacles, graph).read(f);
  if (r.failed()) return;
  if (graph.tasks.empty()) return r.error(f, "expected at least one task");
  for (Diagnostic& d : tasks::validate(graph)) r.report(std::move(d));
}

void checkRoles(Reader& r, const TaskGraph& graph, const std::vector<RobotGroupDefinition>& groups,
                const ControllerRegistry& controllers) {
  std::set<std::string> roles;
  std::vector<std::string> used;
  for (const RobotGroupDefinition& group : groups)
    if (const auto* type = controllers.find(group.controller.name)) {
      roles.insert(type->subtasks.begin(), type->subtasks.end());
      if (std::find(used.begin(), used.end(), type->name) == used.end()) used.push_back(type->name);
    }
  const std::vector<std::string> reported(roles.begin(), roles.end());
  for (const Task& task : graph.tasks)
    if (task.kind == Kind::atomic && !roles.contains(task.name))
      r.report({task.where, "no robot here works on '" + task.name + "': the scenario's controllers (" +
                                joinNames(used, ", ") + ") report " +
                                (reported.empty() ? "no subtasks" : joinNames(reported, ", "))});
}

}  // namespace swarmsim::scenario
