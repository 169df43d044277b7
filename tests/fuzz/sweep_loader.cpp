// Fuzz target: the sweep loader, and the scenario loader under it for the
// scenarios a sweep names.
#include <cstddef>
#include <cstdint>
#include <string>

#include "behaviours/builtin_controllers.h"
#include "experiment/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Plugins are refused: an input must not make the fuzzer load a library.
  static swarmsim::plugins::Catalogue catalogue{swarmsim::behaviours::builtinControllers()};
  catalogue.refuseLoading();
  (void)swarmsim::experiment::loadSweepText(std::string(reinterpret_cast<const char*>(data), size),
                                            SWARMSIM_SOURCE_DIR "/scenarios/fuzz_sweep.yaml", &catalogue);
  return 0;
}
