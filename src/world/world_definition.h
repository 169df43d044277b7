#pragma once
// What a world is built from: validated, immutable, shared by every run of a
// scenario. Each run builds its own World from it.
#include <cstdint>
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
  std::string prey;  // a source: the type of prey it gives (e.g. "blue"); empty: untyped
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

// The ground's shape. The floor is flat at z = 0 except where a terrain
// feature says otherwise; features may overlap (the highest surface wins).

// Heights on a regular grid (procedural bumps, a greyscale image), resting
// on the floor: every height is >= 0.
struct HeightField {
  Vec2 origin{0, 0};   // m, the sample at the lowest x and y
  double spacing = 0.01;  // m between neighbouring samples
  int columns = 0, rows = 0;  // samples along x and along y, >= 2 each
  std::vector<float> heights;  // m above the floor, heights[row * columns + column]
  Box2 bounds() const {
    return {origin, origin + Vec2((columns - 1) * spacing, (rows - 1) * spacing)};
  }
};

// A raised block with vertical sides: a step up from the floor.
struct Step {
  Box2 area;
  double height = 0.02;  // m
};

// A sloped plane from height `from` at one side of `area` to `to` at the
// opposite side, along x or along y.
struct Ramp {
  Box2 area;
  bool along_x = true;
  double from = 0, to = 0.1;  // m, at the area's low and high side
};

// A hole in the floor with vertical sides and a flat bottom.
struct Trough {
  Box2 area;
  double depth = 0.05;  // m below the floor
};

// A loose rigid body on the floor or up on a shelf's board: a box or an
// upright cylinder.
struct ObstacleDefinition {
  std::string name;
  bool cylinder = false;
  Vec3 size{0.1, 0.1, 0.1};  // m: box extents; cylinder (diameter, diameter, height)
  Vec2 position{0, 0};       // m, centre of its footprint
  double elevation = 0;      // m: its bottom above the floor (0: on the floor, or the terrain)
  double yaw = 0;            // rad
  double mass = 0.5;         // kg; 0: fixed in place
  double friction = 0.5;     // against the floor
  std::optional<Vec3> colour;  // RGB in [0, 1]; none: grey
  std::string type;  // what kind of object it is for the task (e.g. "blue"); empty: none
  // What cameras and videos show.
  Vec3 shownColour() const { return colour.value_or(Vec3::Constant(0.6)); }
};

// What an obstacle is, for the sensors that tell them apart.
enum class ObstacleRole : std::uint8_t { object, board, post };

// A shelf: horizontal boards on four square corner posts, for hand-bots to
// climb and take objects from. Its parts are fixed obstacles in
// WorldDefinition::obstacles (see addShelf).
struct ShelfDefinition {
  std::string name;
  Vec2 position{0, 0};   // m, centre of its footprint
  double yaw = 0;        // rad: the direction its front faces
  double width = 0.8;    // m, across its front
  double depth = 0.3;    // m, from front to back
  std::vector<double> boards;  // m: each board's top above the floor, lowest first
  double board_thickness = 0.02;  // m
  double post = 0.03;             // m: side of each corner post, from the floor to the top board's top
  Vec3 colour{0.55, 0.38, 0.22};  // RGB in [0, 1]: wood
  std::vector<std::size_t> board_obstacles;  // per board, its index in WorldDefinition::obstacles
  std::vector<std::size_t> post_obstacles;   // per post, likewise

  // Where objects on board k stand: the board's outline and its top (m).
  struct Board {
    Polygon footprint;
    double top = 0;
  };
  Polygon footprint() const { return Polygon::orientedRectangle(position, {depth, width}, yaw); }
  Board board(std::size_t k) const { return {footprint(), boards.at(k)}; }
};

struct TerrainDefinition {
  std::vector<HeightField> height_fields;
  std::vector<Step> steps;
  std::vector<Ramp> ramps;
  std::vector<Trough> troughs;
  bool empty() const {
    return height_fields.empty() && steps.empty() && ramps.empty() && troughs.empty();
  }
};

// A flat ceiling over the whole arena at `height` above the floor (z = 0).
// Eye-bots' magnets and hand-bots' ropes hold only to its ferromagnetic
// regions: all of it when `ferromagnetic` is empty and `all_ferromagnetic`.
struct CeilingDefinition {
  bool present = false;
  double height = 3.0;  // m
  bool all_ferromagnetic = true;
  std::vector<Polygon> ferromagnetic;  // in the floor's x-y, seen from below
  bool ferromagneticAt(const Vec2& p) const {
    if (!present) return false;
    if (all_ferromagnetic) return true;
    for (const Polygon& region : ferromagnetic)
      if (region.contains(p)) return true;
    return false;
  }
};

struct PhysicsSettings {
  double control_step = 0.2;  // s
  int substeps = 20;          // physics steps per control step (dynamic bodies)
  double gravity = 9.81;      // m/s^2
  // Two friction directions per contact, kept from step to step, as the
  // wheels and tracks of dynamic wheeled bodies need (world.cpp); off,
  // Bullet's one. Not read from a scenario: preparing one sets it when a
  // group is dynamic wheeled.
  bool two_friction_directions = true;
};

struct WorldDefinition {
  ArenaDefinition arena;
  std::vector<ZoneDefinition> zones;  // later zones lie on top of earlier ones
  std::vector<LightDefinition> lights;
  TerrainDefinition terrain;
  std::vector<ObstacleDefinition> obstacles;  // shelves' parts included
  std::vector<ShelfDefinition> shelves;
  CeilingDefinition ceiling;
  PhysicsSettings physics;
};

// Appends the shelf's boards (`<name>.board<k>`) and then its posts
// (`<name>.post<k>`) to world.obstacles as fixed obstacles, and the shelf,
// with its boards' indices, to world.shelves. It has at least one board.
void addShelf(WorldDefinition& world, ShelfDefinition shelf);

}  // namespace swarmsim::world
