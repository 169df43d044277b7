#pragma once
// The ground's shape as plain geometry, without Bullet: the height of the
// ground anywhere, and how the floor is cut around troughs. The world
// builds its static bodies from this; sensors, placement and the renderer
// read it.
#include <vector>

#include "world/world_definition.h"

namespace swarmsim::world {

// The height field's surface at p, inside its bounds; split into triangles
// exactly as Bullet's btHeightfieldTerrainShape splits each grid cell.
double heightFieldAt(const HeightField& field, const Vec2& p);

// The ground's height at p (m): the highest feature covering p, else the
// floor (0), or a trough's bottom.
double groundHeight(const TerrainDefinition& terrain, const Vec2& p);

// The highest ground within `radius` of p, sampled at the centre and on two
// rings: where a body of that footprint can stand clear of the ground.
double highestGroundNear(const TerrainDefinition& terrain, const Vec2& p, double radius);

// The floor (z = 0) over `bounds` minus every trough, as disjoint
// axis-aligned rectangles; `bounds` itself when there are no troughs.
std::vector<Box2> floorTiles(const Box2& bounds, const std::vector<Trough>& troughs);

}  // namespace swarmsim::world
