// Fuzz target: the robot model loader (urdfdom, TinyXML, our <swarmsim>
// block, meshes through assimp) on any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "robots/device.h"
#include "robots/model_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const swarmsim::robots::DeviceRegistries devices = swarmsim::robots::builtinDevices();
  // Placed among the models, so that their mesh paths resolve.
  (void)swarmsim::robots::loadRobotModelText(std::string(reinterpret_cast<const char*>(data), size),
                                             SWARMSIM_SOURCE_DIR "/models/urdf/fuzz.urdf", devices);
  return 0;
}
