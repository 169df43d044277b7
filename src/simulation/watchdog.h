#pragma once
// The physics watchdog: a body whose position is not finite, or far outside
// the arena, means the simulation broke (an exploding contact, a runaway
// solver), and nothing it measures from then on can be trusted.
#include <optional>
#include <string>

#include "world/geometry.h"

namespace swarmsim::simulation {

// Metres beyond the arena's bounding box (and above or below the floor)
// that no body reaches while the simulation holds.
inline constexpr double kWorldMargin = 1.0;

// Why a body at `position` has left the world, or nullopt while it has not.
std::optional<std::string> outOfWorld(const world::Vec3& position, const world::Box2& arena);

}  // namespace swarmsim::simulation
