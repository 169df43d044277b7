#pragma once
// A robot body of whichever kind (kinematic_body.h, dynamic_robot.h,
// flying_robot.h, climbing_robot.h): what the world asks of every body as
// it steps, in the order of the bodies' ids. Internal to src/world
// (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <cstddef>
#include <memory>
#include <vector>

#include "world/body_parts.h"
#include "world/body_spec.h"
#include "world/world_definition.h"

namespace swarmsim::world {

class Grips;
class LooseObject;

// What a body is built into; all of it outlives the body.
struct BodyContext {
  btDiscreteDynamicsWorld& bullet;
  const WorldDefinition& definition;
  const std::vector<std::unique_ptr<LooseObject>>& obstacles;  // as definition.obstacles
  Grips& grips;
};

// The collision filter of a body Bullet moves (every kind but the kinematic).
inline constexpr int kMovingGroup = btBroadphaseProxy::DefaultFilter;
inline constexpr int kMovingMask = btBroadphaseProxy::AllFilter;

// Where a body of `spec` added at `start` stands: the highest ground under its footprint (m).
double groundUnder(const BodyContext& context, const BodySpec& spec, const Pose2& start);

// One physics sub-step of a control step.
struct SubStep {
  double dt;       // s
  double gravity;  // m/s^2
  const CeilingDefinition& ceiling;
};

class Body {
 public:
  virtual ~Body() = default;  // takes it out of the Bullet world
  Body() = default;
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  // Wheel rim speeds (m/s), already capped; a body without wheels ignores them.
  virtual void setWheelSpeeds(double /*left*/, double /*right*/) {}

  // The physics' control step, when the world holds anything Bullet moves:
  // startControlStep, then per sub-step beforeSubStep, Bullet's step and
  // afterSubStep, then endControlStep.
  virtual void startControlStep() {}
  virtual void beforeSubStep(const SubStep&) {}
  virtual void afterSubStep(const SubStep&) {}
  virtual void endControlStep(double /*dt*/) {}

  virtual Vec3 position() const = 0;  // the centre of its bottom
  virtual Eigen::Quaterniond orientation() const = 0;
  virtual Pose2 pose() const;  // position's x and y, orientation's yaw
  // The Bullet body that takes pushes and carries the body's ring;
  // nullptr: none (the kinematic kind).
  virtual btRigidBody* rigidBody() { return nullptr; }
  const btRigidBody* rigidBody() const { return const_cast<Body*>(this)->rigidBody(); }
  // The rigid body's frame above the body's bottom (m).
  virtual double frameHeight() const { return 0; }
  // True for kinds that leave the floor (flying, climbing): such a body
  // above another's top cannot touch it.
  virtual bool leavesTheFloor() const { return false; }
  // J spent so far, `before` being what it had spent before this control
  // step of `dt`: its electronics' idle power and its motors' work at
  // their efficiency.
  virtual double energyUsed(double before, double dt, const PowerSpec& power) const;
  // J its motors did this control step.
  virtual double motorWork() const { return 0; }

  // The links that move on the body, for videos (World::movingLink).
  virtual std::size_t linkCount() const { return 0; }
  virtual LinkPose link(std::size_t /*k*/) const { return {}; }

  // The part of that kind (body_parts.h), or nullptr: as World::part.
  virtual void* part(PartKind) { return nullptr; }
};

// The heading of an orientation.
double yawOf(const Eigen::Quaterniond& q);

}  // namespace swarmsim::world
