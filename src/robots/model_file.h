#pragma once
// Reading a robot model's file, before any body is derived from it: TinyXML
// for syntax, locations and the checks urdfdom cannot locate; the <swarmsim>
// block (device_declarations.h); urdfdom for links and joints; assimp for
// meshes (mesh_files.h).
#include <map>
#include <string>

#include "common/diagnostic.h"
#include "common/result.h"
#include "robots/device.h"
#include "robots/robot_model.h"

namespace swarmsim::robots {

// A model as its file gives it (of the body, only the power the <swarmsim>
// block sets), and where the file writes its parts, so that what is derived
// from them can be located.
struct ModelFile {
  RobotModel model;
  std::map<std::string, SourceLocation> links, joints;  // their elements, by name
  std::map<std::string, SourceLocation> inertials;      // links' <inertial>, by link
};

// `urdf_path` names the file in errors and anchors its meshes; errors come
// in no particular order.
Result<ModelFile> readModelFile(const std::string& text, const std::string& urdf_path,
                                const DeviceRegistries& devices);

}  // namespace swarmsim::robots
