#pragma once
// A scenario ready to run: its definition plus everything resolved from it
// once (robot models, their sensors and actuators, controller types). Shared
// read-only by every run; each run builds its own Simulation from it.
#include <memory>
#include <optional>
#include <vector>

#include "common/result.h"
#include "control/controller.h"
#include "control/observer.h"
#include "control/registry.h"
#include "plugins/catalogue.h"
#include "robots/device.h"
#include "robots/robot_model.h"
#include "scenario/scenario.h"

namespace swarmsim::simulation {

// The hardware of one robot model: built once, used by all its robots.
struct RobotHardware {
  std::shared_ptr<const robots::RobotModel> model;
  std::vector<std::unique_ptr<robots::Sensor>> sensors;
  std::vector<double> sensor_noise;  // each sensor's own; NaN: the scenario's
  std::vector<std::optional<robots::SensorMount>> sensor_mounts;  // each sensor's link, if on one
  std::vector<std::unique_ptr<robots::Actuator>> actuators;
  double sensing_reach = 0;  // m from the centre: radius + the longest body reach
};

struct PreparedGroup {
  const scenario::RobotGroupDefinition* definition;
  std::shared_ptr<const RobotHardware> hardware;
  const ControllerRegistry::Type* controller;
  world::BodySpec body;  // the model's body at the group's level of detail
};

struct PreparedObserver {
  const scenario::ObserverDefinition* definition;
  const ObserverRegistry::Type* type;
};

// Tier 1's prediction for a sequential task (model/flow_model.h): the
// storer/harvester ratio r_t at the flow balance and the prey that bounds
// the run to; metrics.json's optimal_ratio and prey_bound.
struct FlowBalance {
  double ratio = 0;
  double prey_bound = 0;
};

struct PreparedScenario {
  PreparedScenario() = default;
  PreparedScenario(const PreparedScenario&) = delete;  // groups point into definition
  PreparedScenario& operator=(const PreparedScenario&) = delete;

  scenario::ScenarioDefinition definition;
  std::vector<PreparedGroup> groups;
  std::vector<PreparedObserver> observers;
  // The plugins whose controllers or observers the run uses, as they were
  // when loaded (metrics.json records them), in the order first used.
  std::vector<plugins::LoadedPlugin> plugins;
  // Given by the tier above (model::prepareRun), for the scenarios tier 1
  // describes; without it metrics.json leaves its keys out.
  std::optional<FlowBalance> flow_balance;
};

// Loads every group's model and resolves its controller, and each observer,
// in `catalogue` (the one the scenario was loaded with); errors point at the
// scenario keys that named them.
Result<std::shared_ptr<const PreparedScenario>> prepare(
    scenario::ScenarioDefinition definition,
    const plugins::Catalogue& catalogue = plugins::processCatalogue(),
    std::optional<FlowBalance> flow_balance = std::nullopt);

}  // namespace swarmsim::simulation
