#pragma once
// Contacts that roll with a wheel, for every body on wheels Bullet moves
// (dynamic_robot.h, articulated_body.h). Internal to src/world.
#include <btBulletDynamicsCommon.h>

namespace swarmsim::world {

// Bullet keeps a contact point fixed on the wheel, so a rolling wheel
// leaves its old points behind it, still pressed into the ground: they
// push the wheel round and the robot speeds up by itself (a weak motor
// drove at twice its commanded speed). So each point moves to where the
// wheel meets the ground now along its normal, with its impulses (the
// solver still starts warm), and points that share a normal become one:
// the nearest, with the largest impulses. The distance is measured from
// the point's spot on the ground: Bullet's own is from its spot on the
// wheel, which has turned up with the wheel, and kept from step to step
// that error grew (a wheel rolling fast down a ramp sank into it).
//
// `shape` is the wheel's convex tyre, at `t` in the world. Given `axle`
// (a unit vector in the shape's frame), the points move to the middle of
// the tread: a flat tyre's support is one of its rims, whichever a rounding
// error picks.
void rollContacts(btPersistentManifold& m, const btCollisionObject& wheel, const btConvexShape& shape,
                  const btTransform& t, const btVector3* axle = nullptr);

}  // namespace swarmsim::world
