#pragma once
// What a scenario tells about where a group's robots will work, for
// controllers to check their parameters against before a run (a set-point
// outside the arena, a climb above the ceiling): located errors at load,
// not failures mid-run. Never given to a running controller.
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "fields.h"

namespace swarmsim {

struct Surroundings {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // m, the arena's bounding box
  double ceiling = std::numeric_limits<double>::infinity();  // m above the floor
  double robot_height = 0;  // m
  // Where the group's robots start: the placement's bounding box, and
  // their heading when the group sets one.
  double start_min_x = 0, start_min_y = 0, start_max_x = 0, start_max_y = 0;
  std::optional<double> heading;
  // The sensor and actuator types the robots' model declares.
  std::vector<std::string> devices;
  static constexpr auto fields() {
    using S = Surroundings;
    return std::tuple{field("min_x", &S::min_x), field("min_y", &S::min_y), field("max_x", &S::max_x),
        field("max_y", &S::max_y), field("ceiling", &S::ceiling), field("robot_height", &S::robot_height),
        field("start_min_x", &S::start_min_x), field("start_min_y", &S::start_min_y),
        field("start_max_x", &S::start_max_x), field("start_max_y", &S::start_max_y),
        field("heading", &S::heading), field("devices", &S::devices)};
  }
};

// A parameter that does not fit the surroundings: its name and why.
struct MisfitParam {
  std::string name;
  std::string message;
  static constexpr auto fields() {
    return std::tuple{field("name", &MisfitParam::name), field("message", &MisfitParam::message)};
  }
};

static_assert(describesEveryMember<Surroundings>() && describesEveryMember<MisfitParam>());

}  // namespace swarmsim
