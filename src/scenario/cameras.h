#pragma once
// Finding a camera by name: those a scenario defines, and the built-in ones
// every scenario has (top, perspective, orbit, follow:ID).
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "scenario/scenario.h"

namespace swarmsim::scenario {

// The built-in names, for help texts and error messages.
const std::vector<std::string>& builtinCameraNames();

// The camera called `name`, or why there is none (unknown name, a follow
// camera's robot id out of range). Scenario cameras shadow nothing: their
// names may not be built-in ones.
std::variant<CameraDefinition, std::string> findCamera(const std::vector<CameraDefinition>& cameras,
                                                       std::string_view name, long robot_count);

bool isBuiltinCameraName(std::string_view name);

}  // namespace swarmsim::scenario
