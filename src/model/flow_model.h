#pragma once
// Tier 1 of the sequential-task experiments (docs/model.md): a flow balance
// of the two subtasks along the arena's x axis. Harvesters shuttle between
// the source and the exchange zone, storers between the exchange zone and the
// nest; at the best allocation both deliver at the same rate, which fixes
// the storer/harvester ratio r_t and the delivery rate without interference.
#include <string>

#include "common/result.h"
#include "scenario/scenario.h"

namespace swarmsim::model {

struct FlowPrediction {
  double harvest_leg = 0;   // m, source edge to exchange zone middle
  double store_leg = 0;     // m, exchange zone middle to nest edge
  double speed = 0;         // m/s, the controller's travel speed
  double harvest_cycle = 0; // s, a harvester's round trip
  double store_cycle = 0;   // s, a storer's round trip
  double ratio = 0;         // r_t = storers / harvesters at the balance
  long robots = 0;
  double storers = 0, harvesters = 0;  // at the balance (not rounded)
  double delivery_rate = 0; // prey per s, without interference or hand-over delays
  double prey_per_run = 0;  // over the scenario's run length
};

// Needs one zone of each role (source, exchange, nest) and a harvester_storer
// group; errors name what is missing.
Result<FlowPrediction> predictFlow(const scenario::ScenarioDefinition& scenario);

}  // namespace swarmsim::model
