#include "simulation/watchdog.h"

#include <cstdio>

namespace swarmsim::simulation {

std::optional<std::string> outOfWorld(const world::Vec3& p, const world::Box2& arena,
                                      const world::CeilingDefinition& ceiling) {
  char where[96];
  std::snprintf(where, sizeof where, "(%.4g, %.4g, %.4g) m", p.x(), p.y(), p.z());
  if (!p.allFinite()) return std::string("its position is not a number: ") + where;
  const double top = ceiling.present ? ceiling.height + kWorldMargin : kOpenSky;
  const bool outside = p.x() < arena.min.x() - kWorldMargin || p.x() > arena.max.x() + kWorldMargin ||
                       p.y() < arena.min.y() - kWorldMargin || p.y() > arena.max.y() + kWorldMargin ||
                       p.z() < -kWorldMargin || p.z() > top;
  if (outside) return std::string("it is far outside the arena, at ") + where;
  return std::nullopt;
}

std::string describe(const PhysicsFault& fault) {
  char when[48];
  std::snprintf(when, sizeof when, "%.1f s (control step %ld)", fault.time, fault.step);
  return "robot " + std::to_string(fault.robot) + " of group '" + fault.group + "' at " + when +
         ": " + fault.cause;
}

}  // namespace swarmsim::simulation
