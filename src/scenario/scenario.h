#pragma once
// A scenario as its YAML file describes it, after parameter substitution and
// validation. Immutable: every run of the scenario builds its own world from
// it.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "control/params.h"
#include "world/world.h"
#include "world/world_definition.h"

namespace swarmsim::scenario {

struct ControllerDefinition {
  std::string name;
  SourceLocation where;                // of the `name` key
  std::vector<ParamEntry> params;      // as written, after ${} substitution
  std::vector<SourceLocation> params_where;  // one per entry
};

struct RobotGroupDefinition {
  std::string name;
  std::string model;         // absolute path of the URDF file
  SourceLocation model_where;
  long count = 0;
  world::Polygon placement;  // where robots start, uniformly at random, non-overlapping
  SourceLocation placement_where;
  world::LevelOfDetail level_of_detail = world::LevelOfDetail::kinematic;
  ControllerDefinition controller;
};

struct OutputsDefinition {
  long timeseries_every = 1;    // control steps between two timeseries rows
  bool interference_map = true;
  double interference_cell = 0.01;  // m
};

struct ScenarioDefinition {
  std::string name;
  std::string description;
  std::string file;  // absolute path of the YAML file
  std::uint64_t seed = 1;
  long control_steps = 18000;
  double sensor_noise = 0.1;     // relative, uniform
  double handover_distance = 0.02;  // m, max gap between two bodies passing prey
  world::WorldDefinition world;
  std::vector<RobotGroupDefinition> groups;
  OutputsDefinition outputs;
  std::map<std::string, std::string> parameters;  // final values, after --param
  std::string resolved_yaml;  // the file with every ${name} substituted
  std::uint64_t hash = 0;     // of resolved_yaml and the seed (FNV-1a 64)

  long robotCount() const;
};

}  // namespace swarmsim::scenario
