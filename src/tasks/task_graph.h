#pragma once
// Task dependency graphs (../shared/spec/task-graphs.md, docs/tasks.md): the
// mission as atomic subtasks composed in sequence (+) and in parallel ||,
// nested to any depth. Atomic subtasks are the roles behaviours report
// (ControllerStatus::subtask); robots allocate themselves to them, the
// simulator only counts. No YAML or simulation here: the scenario reads a
// graph, this checks its shape, measures it and draws it.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"

namespace swarmsim::tasks {

enum class Kind { atomic, sequential, parallel };

// A part of a composite task: another task, maybe with cardinality (*):
// any number of instances, made as the mission unfolds.
struct Part {
  std::size_t task;  // index into TaskGraph::tasks
  bool many = false;
  SourceLocation where;
};

// A constraint on a parallel task: a ratio, each part's share of what the
// task delivers, by part (index into the task's parts), e.g. 2 : 1.
struct Constraint {
  std::vector<double> weights;
  SourceLocation where;
};

struct Task {
  std::string name;
  Kind kind = Kind::atomic;
  std::vector<Part> parts;  // none for an atomic task
  std::vector<Constraint> constraints;
  // A composite task that delivers objects: what it delivered is the
  // objects of this type stored (scenario obstacles' `type`); empty: what
  // its parts finished.
  std::string delivers;
  SourceLocation where;  // its definition; an atomic task: where it is first named
};

struct TaskGraph {
  std::vector<Task> tasks;
  std::size_t global = 0;  // the mission: the task no other is part of

  bool empty() const { return tasks.empty(); }
  const Task* find(const std::string& name) const;
  // An atomic task 0; a composite one, one more than its deepest part.
  int rank(std::size_t task) const;
  int rank() const { return rank(global); }
  // The atomic subtasks, in the order the mission reaches them.
  std::vector<std::string> subtasks() const;
  // The mission in the spec's notation, e.g.
  // "(collect_blue (+) transport_blue) || (collect_red (+) transport_red)".
  std::string expression() const;
};

// What the run has done so far: units of each atomic subtask finished, and
// objects of each type stored, by name.
struct Progress {
  std::function<double(const std::string& subtask)> finished;
  std::function<double(const std::string& type)> stored;
};

// What a task has delivered: a task that `delivers` a type the objects of
// it stored; else an atomic subtask its finished units, a sequence what its
// last part delivered, a parallel task the sum of its parts'.
double delivered(const TaskGraph& graph, std::size_t task, const Progress& progress);

// A ratio constraint against what was delivered: each part's share of the
// task's deliveries and the error, half the sum of |share - target share|
// (0: on target; 1: all of it the wrong part). None before anything is
// delivered.
struct RatioReading {
  std::vector<double> shares;  // per part; empty before any delivery
  std::optional<double> error;
};
RatioReading readRatio(const TaskGraph& graph, std::size_t task, const Constraint& ratio,
                       const Progress& progress);

// Checks what the composition itself guarantees nothing about, and fills
// `global`: no cycle, exactly one global task, every task part of one task
// at most, composites of two parts or more (one, with *, for instances made
// at run time), no part twice, constraints on parallel tasks only, ratio
// weights for the task's parts. Problems are located at their definitions.
Diagnostics validate(TaskGraph& graph);

// The graph as Graphviz DOT: a start and an end node, the atomic subtasks
// as boxes wired in sequence and in parallel between them, each composite
// task a cluster labelled with its name, rank and constraints. The
// expression and rank lead as // comments, so the whole text is DOT.
std::string dot(const TaskGraph& graph, const std::string& title);

}  // namespace swarmsim::tasks
