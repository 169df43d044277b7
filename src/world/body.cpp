#include "world/body.h"

#include <cmath>

#include "world/terrain.h"

namespace swarmsim::world {

Pose2 Body::pose() const {
  const Vec3 p = position();
  return {p.x(), p.y(), yawOf(orientation())};
}

double Body::energyUsed(double before, double dt, const PowerSpec& power) const {
  return before + (power.idle * dt + motorWork() / power.motor_efficiency);
}

double groundUnder(const BodyContext& context, const BodySpec& spec, const Pose2& start) {
  return highestGroundNear(context.definition.terrain, {start.x, start.y}, spec.radius);
}

double yawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace swarmsim::world
