#pragma once
// An object the scenario places (definition().obstacles: a cube, a
// cylinder, a shelf's board or post) as a body of the world: loose when it
// has mass (pushed, held in a claw, carried), fixed in place at mass 0.
// Bullet moves it and it has nothing of its own to do in a step, so the
// world keeps these apart from the robots, in the obstacles' index space
// (definition order). Internal to src/world (includes Bullet).
#include <memory>

#include "world/body.h"
#include "world/geometry.h"

namespace swarmsim::world {

class LooseObject final : public Body {
 public:
  // Standing on `ground` (m) unless the definition raises it.
  LooseObject(btDiscreteDynamicsWorld& bullet, const ObstacleDefinition& definition, double ground);
  ~LooseObject() override;

  Vec3 position() const override;  // the centre of its bottom
  Eigen::Quaterniond orientation() const override;
  btRigidBody* rigidBody() override { return body_.get(); }
  double frameHeight() const override { return definition_.size.z() / 2; }

  Vec3 centre() const;  // of its mass
  // m, from its centre to its farthest corner (a cylinder's overestimates: fine).
  double reach() const { return definition_.size.norm() / 2; }
  bool fixed() const { return definition_.mass == 0; }
  // The line origin + t dir through it, where it is now.
  Crossing crossing(const Vec3& origin, const Vec3& dir) const;

 private:
  btDiscreteDynamicsWorld& bullet_;
  const ObstacleDefinition& definition_;
  std::unique_ptr<btCollisionShape> shape_;
  std::unique_ptr<btRigidBody> body_;
};

}  // namespace swarmsim::world
