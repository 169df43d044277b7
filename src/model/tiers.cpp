#include "model/tiers.h"

#include "model/abstract_simulation.h"
#include "model/flow_model.h"
#include "simulation/simulation.h"

namespace swarmsim::model {

namespace {

template <class Tier>
Result<std::unique_ptr<simulation::SwarmRun>> built(Result<std::unique_ptr<Tier>> run) {
  if (!run) return run.errors();
  return std::unique_ptr<simulation::SwarmRun>(std::move(run.value()));
}

}  // namespace

Result<std::shared_ptr<const simulation::PreparedScenario>> prepareRun(
    scenario::ScenarioDefinition definition, const plugins::Catalogue& catalogue) {
  std::optional<simulation::FlowBalance> balance;
  if (const auto flow = predictFlow(definition)) balance = {flow->ratio, flow->prey_per_run};
  return simulation::prepare(std::move(definition), catalogue, balance);
}

Result<std::unique_ptr<simulation::SwarmRun>> buildRun(
    std::shared_ptr<const simulation::PreparedScenario> scenario) {
  if (scenario->definition.tier == scenario::Tier::abstract)
    return built(AbstractSimulation::create(std::move(scenario)));
  return built(simulation::Simulation::create(std::move(scenario)));
}

Result<std::unique_ptr<simulation::SwarmRun>> buildRun(const std::string& file,
                                                       const scenario::LoadOptions& options) {
  auto definition = scenario::loadScenario(file, options);
  if (!definition) return definition.errors();
  auto prepared = prepareRun(std::move(definition.value()),
                             options.catalogue ? *options.catalogue : plugins::processCatalogue());
  if (!prepared) return prepared.errors();
  return buildRun(prepared.value());
}

}  // namespace swarmsim::model
