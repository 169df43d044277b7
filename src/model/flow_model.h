#pragma once
// Tier 1 of the sequential-task experiments (docs/model.md): a flow balance
// of the two subtasks along the arena's x axis. Harvesters shuttle between
// the source and the exchange zone, storers between the exchange zone and the
// nest, and the two meet inside the zone; at the best allocation both deliver
// at the same rate, which fixes the storer/harvester ratio r_t and the
// delivery rate without interference or waiting.
#include <optional>
#include <string>

#include "behaviours/harvester_storer.h"
#include "common/result.h"
#include "scenario/scenario.h"

namespace swarmsim::model {

// Where along x (m) prey is picked up (the source's far edge), the exchange
// zone begins and ends, and prey is dropped (the nest's near edge).
struct Lane {
  double source_edge, exchange_near, exchange_far, nest_edge;
};
inline constexpr const char* kLaneNeeded =
    "needs a source, an exchange zone and a nest, in that order along x and apart";
// nullopt unless the scenario has one zone of each role in that order.
std::optional<Lane> laneOf(const scenario::ScenarioDefinition& scenario);

struct FlowPrediction {
  // Where along x (m) prey is picked up (the source's far edge), the exchange
  // zone begins and ends, and prey is dropped (the nest's near edge).
  double source_edge = 0, exchange_near = 0, exchange_far = 0, nest_edge = 0;
  // m, x_m: where a harvester and a storer that enter the zone together meet.
  double meeting_point = 0;
  double speed = 0;          // m/s, between zones
  double offer_speed = 0;    // m/s, an offering harvester creeping through the zone
  double seek_speed = 0;     // m/s, a seeking storer in the zone
  double harvest_leg = 0;    // m, source edge to meeting point
  double store_leg = 0;      // m, meeting point to nest edge
  double offer_time = 0;     // s, a harvester from the zone's near edge to the meeting point
  double seek_time = 0;      // s, a storer from the zone's far edge to the meeting point
  double harvest_cycle = 0;  // s, T_h: a harvester's round trip, hand-over to hand-over
  double store_cycle = 0;    // s, T_s: a storer's round trip
  double ratio = 0;          // r_t = storers / harvesters at the balance
  long robots = 0;
  double storers = 0, harvesters = 0;  // at the balance (not rounded)
  double delivery_rate = 0;  // prey per s, without interference or waiting
  double prey_per_run = 0;   // over the scenario's run length
};

// The controller parameters of the scenario's harvester_storer robots (its
// first group's); errors if a group runs another controller.
Result<behaviours::HarvesterStorerParams> harvesterStorerParams(
    const scenario::ScenarioDefinition& scenario);

// Needs one zone of each role (source, exchange, nest), in that order along x,
// and harvester_storer robots; errors name what is missing.
Result<FlowPrediction> predictFlow(const scenario::ScenarioDefinition& scenario);

}  // namespace swarmsim::model
