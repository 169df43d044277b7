#include "world/bullet_check.h"

#include <btBulletCollisionCommon.h>

#include <cmath>

namespace swarmsim::world {

bool bulletPrecisionMatches() {
  static_assert(sizeof(btScalar) == sizeof(double), "swarmsim builds against bullet-float64");
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &configuration);
  btSphereShape sphere(1.0);
  btCollisionObject object;
  object.setCollisionShape(&sphere);
  world.addCollisionObject(&object);
  const btVector3 from(-3, 0, 0), to(3, 0, 0);
  btCollisionWorld::ClosestRayResultCallback hit(from, to);
  world.rayTest(from, to, hit);
  world.removeCollisionObject(&object);
  // The hit is at x = -1, a third of the way. The float build is about a
  // millimetre off here (1.6e-4 of the ray), the double build microns.
  return hit.hasHit() && std::abs(hit.m_closestHitFraction - 1.0 / 3.0) < 1e-5;
}

}  // namespace swarmsim::world
