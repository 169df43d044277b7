#include "world/rolling_contacts.h"

namespace swarmsim::world {

namespace {

// Contact points on one wheel whose normals differ by less than this are
// one contact (cos of about 10 degrees).
constexpr double kSameNormal = 0.985;

}  // namespace

btVector3 ShapeTyre::lowest(const btVector3& down) const { return shape_.localGetSupportingVertex(down); }

btVector3 RoundTyre::lowest(const btVector3& down) const {
  const btVector3 across = down - axle_ * down.dot(axle_);
  const btScalar length = across.length();
  return centre_ + (length > 0 ? across * (rim_ / length) : btVector3(0, 0, 0));
}

void rollContacts(btPersistentManifold& m, const btCollisionObject& wheel, const Tyre& tyre,
                  const btTransform& t) {
  const bool wheel_is_a = m.getBody0() == &wheel;
  btManifoldPoint kept[4];
  int count = 0;
  for (int k = 0; k < m.getNumContacts(); ++k) {
    btManifoldPoint point = m.getContactPoint(k);
    const btVector3 up = wheel_is_a ? point.m_normalWorldOnB : -point.m_normalWorldOnB;  // ground to wheel
    const btVector3 on_wheel = t * tyre.lowest(t.getBasis().transpose() * -up);
    const btVector3& ground = wheel_is_a ? point.m_positionWorldOnB : point.m_positionWorldOnA;
    point.m_distance1 = (on_wheel - ground).dot(up);
    const btVector3 on_ground = on_wheel - up * point.m_distance1;
    point.m_positionWorldOnA = wheel_is_a ? on_wheel : on_ground;
    point.m_positionWorldOnB = wheel_is_a ? on_ground : on_wheel;
    point.m_localPointA = m.getBody0()->getWorldTransform().invXform(point.m_positionWorldOnA);
    point.m_localPointB = m.getBody1()->getWorldTransform().invXform(point.m_positionWorldOnB);
    int same = -1;
    for (int j = 0; j < count && same < 0; ++j)
      if (kept[j].m_normalWorldOnB.dot(point.m_normalWorldOnB) > kSameNormal) same = j;
    if (same < 0) {
      kept[count++] = point;
      continue;
    }
    btManifoldPoint& one = kept[same];
    const btManifoldPoint& warmer = point.m_appliedImpulse > one.m_appliedImpulse ? point : one;
    const btScalar impulses[3] = {warmer.m_appliedImpulse, warmer.m_appliedImpulseLateral1,
                                  warmer.m_appliedImpulseLateral2};
    if (point.m_distance1 < one.m_distance1) one = point;
    one.m_appliedImpulse = impulses[0];
    one.m_appliedImpulseLateral1 = impulses[1];
    one.m_appliedImpulseLateral2 = impulses[2];
  }
  m.clearManifold();
  for (int j = 0; j < count; ++j) m.addManifoldPoint(kept[j]);
}

}  // namespace swarmsim::world
