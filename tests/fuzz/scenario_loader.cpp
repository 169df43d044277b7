// Fuzz target: the scenario loader must answer any text with a scenario or
// located errors, never a crash, a hang or an exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "behaviours/builtin_controllers.h"
#include "scenario/scenario_loader.h"

// Plugins are refused: an input must not make the fuzzer load a library.
swarmsim::plugins::Catalogue& noPlugins() {
  static swarmsim::plugins::Catalogue catalogue{swarmsim::behaviours::builtinControllers()};
  catalogue.refuseLoading();
  return catalogue;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const swarmsim::scenario::LoadOptions options{
      .parameters = {}, .seed = {}, .model_path = {SWARMSIM_SOURCE_DIR "/models/urdf"},
      .catalogue = &noPlugins()};
  // Placed among the scenarios, so that the inputs' relative paths resolve.
  (void)swarmsim::scenario::loadScenarioText(std::string(reinterpret_cast<const char*>(data), size),
                                             SWARMSIM_SOURCE_DIR "/scenarios/fuzz.yaml", options);
  return 0;
}
