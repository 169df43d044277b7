// What lets a robot carry prey: passes its intent to the simulation's prey
// handling, which decides pick-ups, drops and hand-overs.
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct PreyHolderParams {};

class PreyHolder : public Actuator {
 public:
  explicit PreyHolder(const PreyHolderParams&) {}
  void apply(const Commands& commands, ActuationContext& context) const override {
    context.signals.prey_intent = commands.prey;
  }
};

}  // namespace

void registerPreyHolder(ActuatorRegistry& registry) {
  registry.add<PreyHolder, PreyHolderParams>(
      std::string(device_types::kPreyHolder), "carries one prey: Commands::prey grab/release/hold",
      ParamSchema<PreyHolderParams>());
}

}  // namespace swarmsim::robots
