// Loading a robot model: reading its file (model_file.h), then deriving its
// body (body_derivation.h).
#include "robots/model_loader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "robots/body_derivation.h"
#include "robots/model_file.h"

namespace swarmsim::robots {
namespace {

Diagnostics inLineOrder(Diagnostics errors) {
  std::stable_sort(errors.begin(), errors.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.where.line, a.where.column) < std::tie(b.where.line, b.where.column);
  });
  return errors;
}

}  // namespace

Result<RobotModel> loadRobotModel(const std::string& urdf_path, const DeviceRegistries& devices) {
  const std::string file = std::filesystem::absolute(urdf_path).lexically_normal().string();
  std::ifstream in(file);
  if (!in) return fileError(file, "cannot read the robot model file");
  std::ostringstream text;
  text << in.rdbuf();
  return loadRobotModelText(text.str(), urdf_path, devices);
}

Result<RobotModel> loadRobotModelText(const std::string& text, const std::string& urdf_path,
                                      const DeviceRegistries& devices) {
  auto file = readModelFile(text, urdf_path, devices);
  if (!file) return inLineOrder(file.errors());
  if (Diagnostics errors = deriveBody(*file, devices); !errors.empty())
    return inLineOrder(std::move(errors));
  return std::move(file->model);
}

}  // namespace swarmsim::robots
