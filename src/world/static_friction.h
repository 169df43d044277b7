#pragma once
// Friction of every static body (floor, terrain, walls); parts that touch
// them scale theirs by it, since Bullet multiplies the two. The world's
// static bodies and every body kind's parts share it.
namespace swarmsim::world {

inline constexpr double kStaticFriction = 0.5;

}  // namespace swarmsim::world
