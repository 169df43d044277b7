#pragma once
// The physics watchdog: a body whose position is not finite, or far outside
// the arena, means the simulation broke (an exploding contact, a runaway
// solver), and nothing it measures from then on can be trusted.
#include <optional>
#include <string>

#include "simulation/metrics.h"
#include "world/geometry.h"
#include "world/world_definition.h"

namespace swarmsim::simulation {

// Metres beyond the arena's bounding box, below the floor and above the
// ceiling that no body reaches while the simulation holds.
inline constexpr double kWorldMargin = 1.0;

// Metres above the floor that no body reaches without a ceiling: nothing
// caps a flight there, but eye-bots fly a few metres up, so a body this high
// was launched by the solver, not flown.
inline constexpr double kOpenSky = 20.0;

// Why a body at `position` has left the world, or nullopt while it has not.
std::optional<std::string> outOfWorld(const world::Vec3& position, const world::Box2& arena,
                                      const world::CeilingDefinition& ceiling);

// "robot 3 of group 'g' at 12.4 s (control step 62): " and the cause.
std::string describe(const PhysicsFault& fault);

}  // namespace swarmsim::simulation
