#pragma once
// A scenario's run at the tier of detail it asks for (docs/tiers.md): the
// physics Simulation (tier 3) or the AbstractSimulation (tier 2), with tier
// 1's prediction in its results. Here rather than in the simulation
// library, because tiers 1 and 2 are models of harvester_storer.
#include <memory>
#include <string>

#include "common/result.h"
#include "plugins/catalogue.h"
#include "scenario/scenario_loader.h"
#include "simulation/prepared_scenario.h"
#include "simulation/swarm_run.h"

namespace swarmsim::model {

// simulation::prepare, with the flow balance of a scenario the flow model
// describes (metrics.json's optimal_ratio and prey_bound).
Result<std::shared_ptr<const simulation::PreparedScenario>> prepareRun(
    scenario::ScenarioDefinition definition,
    const plugins::Catalogue& catalogue = plugins::processCatalogue());

// The scenario's run at its tier.
Result<std::unique_ptr<simulation::SwarmRun>> buildRun(
    std::shared_ptr<const simulation::PreparedScenario> scenario);
// Loads, checks and prepares `file`, then builds its run: everything that
// can fail because of the input.
Result<std::unique_ptr<simulation::SwarmRun>> buildRun(const std::string& file,
                                                       const scenario::LoadOptions& options);

}  // namespace swarmsim::model
