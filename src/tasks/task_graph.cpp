#include "tasks/task_graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

#include "control/params.h"

namespace swarmsim::tasks {

namespace {

std::string placeText(const SourceLocation& where) {
  return where.file + ":" + std::to_string(where.line);
}

std::string kindText(Kind kind) {
  switch (kind) {
    case Kind::atomic: return "atomic";
    case Kind::sequential: return "sequential";
    case Kind::parallel: return "parallel";
  }
  return "atomic";
}

std::string constraintText(const Constraint& c) {
  std::vector<std::string> weights;
  for (double w : c.weights) weights.push_back(formatNumber(w));
  return "ratio " + joinNames(weights, " : ");
}

// Finds a cycle through composite tasks: the tasks on it, the first
// repeated at the end, and the part that closes it.
struct Cycle {
  std::vector<std::size_t> path;
  const Part* closing = nullptr;
};

std::optional<Cycle> findCycle(const TaskGraph& graph) {
  enum class Mark { unseen, open, done };
  std::vector<Mark> marks(graph.tasks.size(), Mark::unseen);
  std::vector<std::size_t> path;
  std::optional<Cycle> found;
  std::function<void(std::size_t)> visit = [&](std::size_t t) {
    marks[t] = Mark::open;
    path.push_back(t);
    for (const Part& part : graph.tasks[t].parts) {
      if (found) break;
      if (marks[part.task] == Mark::open) {
        Cycle cycle;
        cycle.path.assign(std::find(path.begin(), path.end(), part.task), path.end());
        cycle.path.push_back(part.task);
        cycle.closing = &part;
        found = cycle;
      } else if (marks[part.task] == Mark::unseen) {
        visit(part.task);
      }
    }
    path.pop_back();
    marks[t] = Mark::done;
  };
  for (std::size_t t = 0; t < graph.tasks.size() && !found; ++t)
    if (marks[t] == Mark::unseen) visit(t);
  return found;
}

}  // namespace

const Task* TaskGraph::find(const std::string& name) const {
  for (const Task& t : tasks)
    if (t.name == name) return &t;
  return nullptr;
}

int TaskGraph::rank(std::size_t task) const {
  int deepest = -1;
  for (const Part& part : tasks[task].parts) deepest = std::max(deepest, rank(part.task));
  return deepest + 1;
}

std::vector<std::string> TaskGraph::subtasks() const {
  std::vector<std::string> out;
  std::function<void(std::size_t)> visit = [&](std::size_t t) {
    if (tasks[t].kind == Kind::atomic) out.push_back(tasks[t].name);
    for (const Part& part : tasks[t].parts) visit(part.task);
  };
  if (!empty()) visit(global);
  return out;
}

std::string TaskGraph::expression() const {
  std::function<std::string(std::size_t, bool)> write = [&](std::size_t t, bool nested) {
    const Task& task = tasks[t];
    if (task.kind == Kind::atomic) return task.name;
    std::vector<std::string> parts;
    for (const Part& part : task.parts) parts.push_back(write(part.task, true) + (part.many ? "*" : ""));
    const std::string joined =
        joinNames(parts, task.kind == Kind::sequential ? " (+) " : " || ");
    return nested && parts.size() > 1 ? "(" + joined + ")" : joined;
  };
  return empty() ? "" : write(global, false);
}

double delivered(const TaskGraph& graph, std::size_t task, const Progress& progress) {
  const Task& t = graph.tasks[task];
  if (!t.delivers.empty()) return progress.stored(t.delivers);
  if (t.kind == Kind::atomic) return progress.finished(t.name);
  if (t.kind == Kind::sequential) return delivered(graph, t.parts.back().task, progress);
  double sum = 0;
  for (const Part& part : t.parts) sum += delivered(graph, part.task, progress);
  return sum;
}

RatioReading readRatio(const TaskGraph& graph, std::size_t task, const Constraint& ratio,
                       const Progress& progress) {
  const Task& t = graph.tasks[task];
  std::vector<double> parts;
  for (const Part& part : t.parts) parts.push_back(delivered(graph, part.task, progress));
  double total = 0, weights = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    total += parts[k];
    weights += ratio.weights[k];
  }
  RatioReading reading;
  if (total <= 0) return reading;
  double error = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    reading.shares.push_back(parts[k] / total);
    error += std::abs(reading.shares.back() - ratio.weights[k] / weights);
  }
  reading.error = error / 2;
  return reading;
}

Diagnostics validate(TaskGraph& graph) {
  Diagnostics errors;
  const auto error = [&](const SourceLocation& where, std::string message) {
    errors.push_back({where, std::move(message)});
  };
  if (const auto cycle = findCycle(graph)) {
    std::vector<std::string> names;
    for (std::size_t t : cycle->path) names.push_back(graph.tasks[t].name);
    error(cycle->closing->where, "'" + names.back() + "' makes a cycle: " + joinNames(names, " -> ") +
                                     "; a task cannot be part of itself");
    return errors;  // what else is wrong follows from it
  }
  // Who each task is part of: its first reference.
  std::vector<std::optional<std::size_t>> parent(graph.tasks.size());
  for (std::size_t t = 0; t < graph.tasks.size(); ++t) {
    const Task& task = graph.tasks[t];
    if (task.kind != Kind::atomic) {
      const bool one_of_many = task.parts.size() == 1 && task.parts[0].many;
      if (task.parts.size() < 2 && !one_of_many)
        error(task.where, "a " + kindText(task.kind) + " task needs two parts or more (or one with " +
                              "*, for instances made at run time), '" + task.name + "' has " +
                              std::to_string(task.parts.size()));
    }
    for (const Part& part : task.parts) {
      const Task& other = graph.tasks[part.task];
      if (parent[part.task]) {
        const Task& first = graph.tasks[*parent[part.task]];
        error(part.where, "'" + other.name + "' is already part of '" + first.name + "' (" +
                              placeText(first.where) +
                              "): a task is part of one task only; name each one's subtasks "
                              "apart, e.g. " + other.name + "_" + task.name);
        continue;
      }
      parent[part.task] = t;
    }
    for (const Constraint& c : task.constraints)
      if (task.kind != Kind::parallel)
        error(c.where, "a ratio constrains a parallel task; '" + task.name + "' is " + kindText(task.kind));
  }
  std::vector<std::size_t> roots;
  for (std::size_t t = 0; t < graph.tasks.size(); ++t)
    if (!parent[t]) roots.push_back(t);
  if (roots.size() > 1) {
    const Task& first = graph.tasks[roots[0]];
    for (std::size_t k = 1; k < roots.size(); ++k)
      error(graph.tasks[roots[k]].where,
            "'" + graph.tasks[roots[k]].name + "' is part of no task, nor is '" + first.name + "' (" +
                placeText(first.where) + "): one task is the mission, every other is part of one");
  }
  if (!roots.empty()) graph.global = roots[0];
  return errors;
}

std::string dot(const TaskGraph& graph, const std::string& title) {
  std::ostringstream out;
  out << "// task graph of " << title << ": rank " << graph.rank() << "\n";
  out << "// " << graph.expression() << "\n";
  // Each composite task by name, the mission first.
  std::function<void(std::size_t)> define = [&](std::size_t t) {
    const Task& task = graph.tasks[t];
    if (task.kind == Kind::atomic) return;
    std::vector<std::string> parts;
    for (const Part& part : task.parts) parts.push_back(graph.tasks[part.task].name + (part.many ? "*" : ""));
    out << "//   " << task.name << " = "
        << joinNames(parts, task.kind == Kind::sequential ? " (+) " : " || ")
        << (parts.size() == 1 ? (task.kind == Kind::sequential ? " in sequence" : " in parallel") : "")
        << "  (rank " << graph.rank(t);
    for (const Constraint& c : task.constraints) out << "; " << constraintText(c);
    if (!task.delivers.empty()) out << "; delivers " << task.delivers << " objects stored";
    out << ")\n";
    for (const Part& part : task.parts) define(part.task);
  };
  if (!graph.empty()) define(graph.global);
  out << "digraph tasks {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n";
  out << "  start [shape=circle, label=\"\", width=0.2, style=filled, fillcolor=black];\n";
  out << "  end [shape=doublecircle, label=\"\", width=0.2, style=filled, fillcolor=black];\n";
  std::vector<std::string> edges;
  struct Ends {
    std::vector<std::string> entries, exits;
  };
  // Writes task t's nodes (and clusters), returns where it starts and ends.
  std::function<Ends(std::size_t, bool, int)> draw = [&](std::size_t t, bool many, int depth) {
    const Task& task = graph.tasks[t];
    const std::string indent(2 * static_cast<std::size_t>(depth), ' ');
    const std::string id = "task" + std::to_string(t);
    if (task.kind == Kind::atomic) {
      out << indent << id << " [shape=box, style=rounded, label=\"" << task.name
          << (many ? "*" : "") << "\"];\n";
      return Ends{{id}, {id}};
    }
    std::string label = task.name + (many ? "*" : "") + " (rank " + std::to_string(graph.rank(t)) + ")";
    for (const Constraint& c : task.constraints) label += "\\n" + constraintText(c);
    if (!task.delivers.empty()) label += "\\ndelivers " + task.delivers;
    out << indent << "subgraph cluster_" << id << " {\n"
        << indent << "  label=\"" << label << "\";\n";
    Ends ends;
    for (std::size_t k = 0; k < task.parts.size(); ++k) {
      const Ends part = draw(task.parts[k].task, task.parts[k].many, depth + 1);
      if (task.kind == Kind::parallel || k == 0)
        ends.entries.insert(ends.entries.end(), part.entries.begin(), part.entries.end());
      if (task.kind == Kind::sequential && k > 0)
        for (const std::string& from : ends.exits)
          for (const std::string& to : part.entries) edges.push_back(from + " -> " + to);
      if (task.kind == Kind::sequential) ends.exits.clear();
      ends.exits.insert(ends.exits.end(), part.exits.begin(), part.exits.end());
    }
    out << indent << "}\n";
    return ends;
  };
  if (!graph.empty()) {
    const Ends mission = draw(graph.global, false, 1);
    for (const std::string& to : mission.entries) edges.push_back("start -> " + to);
    for (const std::string& from : mission.exits) edges.push_back(from + " -> end");
  }
  for (const std::string& e : edges) out << "  " << e << ";\n";
  out << "}\n";
  return out.str();
}

}  // namespace swarmsim::tasks
