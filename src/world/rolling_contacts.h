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
// `tyre` is the wheel's, in its frame at `t` in the world.
class Tyre {
 public:
  // Its point farthest along `down` (a unit vector), in its frame.
  virtual btVector3 lowest(const btVector3& down) const = 0;

 protected:
  ~Tyre() = default;
};
void rollContacts(btPersistentManifold& m, const btCollisionObject& wheel, const Tyre& tyre,
                  const btTransform& t);

// A convex collision shape's own support point (the foot-bot's wheels).
class ShapeTyre final : public Tyre {
 public:
  explicit ShapeTyre(const btConvexShape& shape) : shape_(shape) {}
  btVector3 lowest(const btVector3& down) const override;

 private:
  const btConvexShape& shape_;
};

// A round tyre of radius `rim` about `axle` (a unit vector) through `centre`:
// its point is in the middle of its tread, where a flat tyre's support is one
// of its rims (whichever a rounding error picks), and it is round where a
// mesh's hull is a polygon (whose corners, met in turn, turned a braked
// robot 0.02 rad/s).
class RoundTyre final : public Tyre {
 public:
  RoundTyre(const btVector3& axle, const btVector3& centre, btScalar rim) : axle_(axle), centre_(centre), rim_(rim) {}
  btVector3 lowest(const btVector3& down) const override;

 private:
  btVector3 axle_, centre_;
  btScalar rim_;
};

}  // namespace swarmsim::world
