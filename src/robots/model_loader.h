#pragma once
#include <string>

#include "common/result.h"
#include "robots/device.h"
#include "robots/robot_model.h"

namespace swarmsim::robots {

// Reads a URDF file with urdfdom, resolves and loads its meshes with assimp
// (relative to the URDF, or package:// and file:// URIs), and reads its
// <swarmsim> block, checking every declaration against `devices`. Errors
// name the file, line and element.
Result<RobotModel> loadRobotModel(const std::string& urdf_path, const DeviceRegistries& devices);
// The same from text; `urdf_path` names it in errors and anchors its meshes.
Result<RobotModel> loadRobotModelText(const std::string& text, const std::string& urdf_path,
                                      const DeviceRegistries& devices);

}  // namespace swarmsim::robots
