#pragma once
// The physical world of one run: arena walls, floor zones, lights and robot
// bodies, stepped by Bullet. This is the only part of swarmsim that includes
// Bullet; its public headers do not, so nothing above it can.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "world/body_parts.h"
#include "world/body_spec.h"
#include "world/geometry.h"
#include "world/world_definition.h"

namespace swarmsim::world {

// A body whose motion the physics has lost (src/world/motion_check.h).
struct MotionFault {
  BodyId body;
  std::string cause;  // e.g. "a joint is torn 0.12 m apart"
};

class World {
 public:
  explicit World(const WorldDefinition& definition);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldDefinition& definition() const;

  // Adds a robot body standing on the floor at `start`.
  BodyId addRobot(const BodySpec& spec, const Pose2& start);
  // Gives a dynamic body an impulse (N s) at its centre of mass; a
  // kinematic one has no momentum to change.
  void push(BodyId body, const Vec3& impulse);
  // Takes the body out of the world for good: nothing collides with it or
  // senses it any more; its id stays taken and its last pose readable.
  void removeBody(BodyId body);
  bool removed(BodyId body) const;
  // Every body's footprint centre on the floor, by BodyId, as of the last
  // step; valid until the next step() or addRobot().
  std::span<const Vec2> centres() const;

  // Wheel rim speeds (m/s), capped at the body's maximum; kept until changed.
  void setWheelSpeeds(BodyId body, double left, double right);

  // The part P (body_parts.h: GripperControl, DriveSensors, FlightControl,
  // RopeControl, ArmsControl) of a body, or nullptr when the body has none
  // or has left the world. Valid until the next addRobot() or removeBody().
  template <class P>
  P* part(BodyId body) {
    return static_cast<P*>(partOf(body, P::kKind));
  }
  template <class P>
  const P* part(BodyId body) const {
    return static_cast<const P*>(partOf(body, P::kKind));
  }
  // How many grippers hold the body's ring.
  int grippedBy(BodyId body) const;

  // The links that move on the body, for videos: a climbing body's arms have
  // three, in this order: the nose (its axis at the upper body's front, the
  // body's axes turned by the nose angle), the left hand and the right hand
  // (their centres and orientations, as ArmsControl::hand).
  // Other bodies, and removed ones, have none.
  std::size_t movingLinkCount(BodyId body) const;
  LinkPose movingLink(BodyId body, std::size_t k) const;  // k < movingLinkCount(body)
  // Where and how the body was added: the frame its odometry starts from.
  const Pose2& startPose(BodyId body) const;

  // Advances one control step (definition().physics.control_step seconds).
  void step();
  double time() const;  // s since the start
  // As of the last step, each body whose state is not a number, that moves
  // or spins as no robot can, or whose joints (wheels, gripper, magnet,
  // arms) are torn apart: one per body, by id.
  std::vector<MotionFault> motionFaults() const;
  // J the body has spent so far: docs/physics.md, "Energy". A removed
  // body's stays what it was.
  double energyUsed(BodyId body) const;

  Pose2 pose(BodyId body) const;
  Vec3 position(BodyId body) const;
  Eigen::Quaterniond orientation(BodyId body) const;
  const BodySpec& spec(BodyId body) const;

  // --- Queries for sensors. All are read-only and exact (analytic). ---

  // Bodies whose footprint comes within `radius` of `centre`, `exclude`
  // left out; appends to `out` in an order fixed by the bodies' positions.
  void bodiesNear(const Vec2& centre, double radius, BodyId exclude,
                  std::vector<BodyId>& out) const;
  // Horizontal rays from the rim of `from` at `height` above its bottom,
  // along body-frame unit `directions`: distance from the rim to the first
  // wall, obstacle (objects, shelves' boards and posts) or body among
  // `candidates` (e.g. from bodiesNear), or `max_range` when none is closer.
  // out.size() == directions.size().
  void rimRayDistances(BodyId from, double height, std::span<const Vec2> directions,
                       double max_range, std::span<const BodyId> candidates,
                       std::span<double> out) const;
  // The same from a point of the body (a sensor on one of its links): rays
  // from `origin` (world frame) along `directions` turned by `yaw`, the
  // distance from there; `from` itself is not seen.
  void rayDistances(BodyId from, const Vec3& origin, double yaw, std::span<const Vec2> directions,
                    double max_range, std::span<const BodyId> candidates, std::span<double> out) const;
  // True when an arena wall crosses the straight line a-b.
  bool wallsBlock(const Vec2& a, const Vec2& b) const;
  // True when no arena wall crosses the line between two bodies' centres.
  bool inLineOfSight(BodyId a, BodyId b) const;
  // True when neither an arena wall (below its top) nor a fixed obstacle
  // (shelves' boards and posts, fixed objects) lies across the segment a-b;
  // touching a surface, as a point on it does, does not count.
  bool inLineOfSight(const Vec3& a, const Vec3& b) const;
  // The grey level of the floor at p: the topmost zone containing p, or the
  // arena floor.
  double groundAt(const Vec2& p) const;
  // The topmost zone containing p, or nullptr.
  const ZoneDefinition* zoneAt(const Vec2& p) const;
  // True when a disc of `radius` at `centre` lies inside the arena, clear
  // of the walls and of every body.
  bool isFree(const Vec2& centre, double radius) const;
  // The ground's height at p (m; terrain.h), negative in a trough.
  double groundHeight(const Vec2& p) const;

  // Loose obstacles, indexed as in definition().obstacles: their centre of
  // mass and orientation now, and what each is.
  Vec3 obstaclePosition(std::size_t index) const;
  Eigen::Quaterniond obstacleOrientation(std::size_t index) const;
  ObstacleRole obstacleRole(std::size_t index) const;

 private:
  void* partOf(BodyId body, PartKind kind) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::world
