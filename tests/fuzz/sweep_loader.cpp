// Fuzz target: the sweep loader, and the scenario loader under it for the
// scenarios a sweep names.
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiment/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)swarmsim::experiment::loadSweepText(std::string(reinterpret_cast<const char*>(data), size),
                                            SWARMSIM_SOURCE_DIR "/scenarios/fuzz_sweep.yaml");
  return 0;
}
