#include "simulation/swarm_run.h"

#include "simulation/abstract_simulation.h"
#include "simulation/simulation.h"

namespace swarmsim::simulation {

namespace {

template <class Tier>
Result<std::unique_ptr<SwarmRun>> built(Result<std::unique_ptr<Tier>> run) {
  if (!run) return run.errors();
  return std::unique_ptr<SwarmRun>(std::move(run.value()));
}

}  // namespace

Result<std::unique_ptr<SwarmRun>> buildRun(std::shared_ptr<const PreparedScenario> scenario) {
  if (scenario->definition.tier == scenario::Tier::abstract)
    return built(AbstractSimulation::create(std::move(scenario)));
  return built(Simulation::create(std::move(scenario)));
}

Result<std::unique_ptr<SwarmRun>> buildRun(const std::string& file,
                                           const scenario::LoadOptions& options) {
  auto definition = scenario::loadScenario(file, options);
  if (!definition) return definition.errors();
  auto prepared = prepare(std::move(definition.value()),
                          options.catalogue ? *options.catalogue : plugins::processCatalogue());
  if (!prepared) return prepared.errors();
  return buildRun(prepared.value());
}

}  // namespace swarmsim::simulation
