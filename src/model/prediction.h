#pragma once
// Tier 1 as `swarmsim model` reports it (docs/model.md): the flow balance of
// a sequential-task scenario, and the allocation dynamics its switching rule
// leads to from the start.
#include <optional>
#include <string>

#include "behaviours/harvester_storer.h"
#include "common/result.h"
#include "model/dynamics.h"
#include "model/flow_model.h"
#include "scenario/scenario.h"

namespace swarmsim::model {

struct ModelPrediction {
  behaviours::HarvesterStorerParams controller;  // as the scenario sets them
  FlowPrediction flow;
  // Empty when the dynamics do not cover the scenario's switching rule;
  // dynamics_missing then says why.
  std::optional<AllocationDynamics> dynamics;
  std::string dynamics_missing;
};

// Errors when the flow balance does not apply (see predictFlow).
Result<ModelPrediction> predict(const scenario::ScenarioDefinition& scenario);

// The human-readable report: legs, cycles, meeting point, r_t, rate and prey
// at the balance, then the dynamics' settled allocation, P and convergence.
std::string describe(const ModelPrediction& prediction,
                     const scenario::ScenarioDefinition& scenario);

// The dynamics' samples, one row each, with a header:
// step,time,harvest,store,delivered,ratio,storer_share (ratio empty without
// harvesters). Only the header without dynamics.
std::string dynamicsCsv(const ModelPrediction& prediction);

// The numbers a comparison of tiers needs, as one JSON object: r_t, the
// prey bound, and (with dynamics) the settled ratio and share, P and the
// convergence time (null when it never settles).
std::string predictionJson(const ModelPrediction& prediction,
                           const scenario::ScenarioDefinition& scenario);

}  // namespace swarmsim::model
