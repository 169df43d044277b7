#pragma once
// The scenario's `tasks`: its task dependency graph (docs/tasks.md), each
// composite task by name, its parts the names of other tasks or of atomic
// subtasks, the roles the robots' controllers report.
#include "control/registry.h"
#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"
#include "tasks/task_graph.h"

namespace swarmsim::scenario {

// Reads mapping f into `graph` and validates it (tasks::validate); a task's
// `delivers` names a type of `obstacles`.
void readTasks(Reader& r, const Field& f, const std::vector<world::ObstacleDefinition>& obstacles,
               tasks::TaskGraph& graph);

// Every atomic subtask of the graph is a role one of the groups' controllers
// reports (ControllerRegistry::Type::subtasks), else an error where the
// graph names it.
void checkRoles(Reader& r, const tasks::TaskGraph& graph, const std::vector<RobotGroupDefinition>& groups,
                const ControllerRegistry& controllers);

}  // namespace swarmsim::scenario
