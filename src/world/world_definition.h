#pragma once
// What a world is built from: validated, immutable, shared by every run of a
// scenario. Each run builds its own World from it.
#include <optional>
#include <string>
#include <vector>

#include "world/geometry.h"

namespace swarmsim::world {

// What a floor zone means for prey handling.
enum class ZoneRole { plain, source, exchange, nest };

struct ZoneDefinition {
  std::string name;
  ZoneRole role = ZoneRole::plain;
  double ground = 0.5;  // grey level the ground sensors read, [0, 1]
  Polygon area;
  std::optional<Vec3> colour;  // RGB in [0, 1] for videos; none: the ground grey level
};

struct LightDefinition {
  Vec3 position{0, 0, 0};
  double intensity = 1.0;  // relative; a sensor facing the light at 1 m reads intensity / 2
};

struct ArenaDefinition {
  Polygon outline;              // the inside of the walls
  double wall_height = 0.2;     // m
  double wall_thickness = 0.05; // m
  double floor_ground = 1.0;    // grey level of the floor outside every zone
};

struct PhysicsSettings {
  double control_step = 0.2;  // s
  int substeps = 20;          // physics steps per control step (dynamic bodies)
  double gravity = 9.81;      // m/s^2
};

struct WorldDefinition {
  ArenaDefinition arena;
  std::vector<ZoneDefinition> zones;  // later zones lie on top of earlier ones
  std::vector<LightDefinition> lights;
  PhysicsSettings physics;
};

}  // namespace swarmsim::world
