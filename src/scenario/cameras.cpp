#include "scenario/cameras.h"

#include "control/params.h"

namespace swarmsim::scenario {

namespace {

constexpr std::string_view kFollowPrefix = "follow:";

CameraDefinition orbitFittingArena(std::string name, double period) {
  CameraDefinition c;
  c.name = std::move(name);
  c.kind = CameraDefinition::Kind::orbit;
  c.fit_arena = true;
  c.period = period;
  return c;
}

}  // namespace

const std::vector<std::string>& builtinCameraNames() {
  static const std::vector<std::string> names{"top", "perspective", "orbit", "follow:ID"};
  return names;
}

bool isBuiltinCameraName(std::string_view name) {
  return name == "top" || name == "perspective" || name == "orbit" ||
         name.starts_with(kFollowPrefix);
}

std::variant<CameraDefinition, std::string> findCamera(const std::vector<CameraDefinition>& cameras,
                                                       std::string_view name, long robot_count) {
  for (const auto& c : cameras)
    if (c.name == name) return c;
  if (name == "top") {
    CameraDefinition c;
    c.name = "top";
    return c;
  }
  if (name == "perspective") return orbitFittingArena("perspective", 0);
  if (name == "orbit") return orbitFittingArena("orbit", 120);
  if (name.starts_with(kFollowPrefix)) {
    const auto id = parseInteger(name.substr(kFollowPrefix.size()));
    if (!id || *id < 0 || *id >= robot_count)
      return "camera '" + std::string(name) + "': no robot with that id (ids 0 to " +
             std::to_string(robot_count - 1) + ")";
    CameraDefinition c;
    c.name = std::string(name);
    c.kind = CameraDefinition::Kind::follow;
    c.robot = *id;
    return c;
  }
  std::vector<std::string> valid;
  for (const auto& c : cameras) valid.push_back(c.name);
  for (const auto& n : builtinCameraNames()) valid.push_back(n);
  return "unknown camera '" + std::string(name) + "'; valid: " + joinNames(valid, ", ");
}

}  // namespace swarmsim::scenario
