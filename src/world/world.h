#pragma once
// The physical world of one run: arena walls, floor zones, lights and robot
// bodies, stepped by Bullet. This is the only part of swarmsim that includes
// Bullet; its public headers do not, so nothing above it can.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "world/geometry.h"
#include "world/world_definition.h"

namespace swarmsim::world {

using BodyId = std::uint32_t;

// How faithfully a robot body is simulated; the controller cannot tell.
enum class LevelOfDetail {
  kinematic,  // planar motion from wheel speeds, overlaps pushed apart
  dynamic,    // Bullet rigid bodies, wheel motors with torque limits, friction
};

// A differential-drive robot body (foot-bot, s-bot).
struct WheeledBodySpec {
  double radius = 0.058;           // m, footprint
  double height = 0.1;             // m
  double mass = 0.7;               // kg
  double wheel_radius = 0.02;      // m
  double wheel_separation = 0.1;   // m, between the wheels' contact points
  double wheel_width = 0.015;      // m
  double wheel_mass = 0.05;        // kg each
  double max_wheel_speed = 0.1;    // m/s at the rim
  double max_wheel_torque = 0.15;  // N m per wheel (dynamic)
  double friction = 1.0;           // wheel-floor friction coefficient (dynamic)
  LevelOfDetail level_of_detail = LevelOfDetail::kinematic;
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
  BodyId addWheeledRobot(const WheeledBodySpec& spec, const Pose2& start);
  // Takes the body out of the world for good: nothing collides with it or
  // senses it any more; its id stays taken and its last pose readable.
  void removeBody(BodyId body);
  bool removed(BodyId body) const;
  // Every body's footprint centre on the floor, by BodyId, as of the last
  // step; valid until the next step() or addWheeledRobot().
  std::span<const Vec2> centres() const;

  // Wheel rim speeds (m/s), capped at the body's maximum; kept until changed.
  void setWheelSpeeds(BodyId body, double left, double right);

  // Advances one control step (definition().physics.control_step seconds).
  void step();
  double time() const;  // s since the start

  Pose2 pose(BodyId body) const;
  Vec3 position(BodyId body) const;
  Eigen::Quaterniond orientation(BodyId body) const;
  const WheeledBodySpec& spec(BodyId body) const;

  // --- Queries for sensors. All are read-only and exact (analytic). ---

  // Bodies whose footprint comes within `radius` of `centre`, `exclude`
  // left out; appends to `out` in an order fixed by the bodies' positions.
  void bodiesNear(const Vec2& centre, double radius, BodyId exclude,
                  std::vector<BodyId>& out) const;
  // Horizontal rays from the rim of `from` at `height` above the floor,
  // along body-frame unit `directions`: distance from the rim to the first
  // wall or body among `candidates` (e.g. from bodiesNear), or `max_range`
  // when none is closer. out.size() == directions.size().
  void rimRayDistances(BodyId from, double height, std::span<const Vec2> directions,
                       double max_range, std::span<const BodyId> candidates,
                       std::span<double> out) const;
  // True when an arena wall crosses the straight line a-b.
  bool wallsBlock(const Vec2& a, const Vec2& b) const;
  // True when no arena wall crosses the line between two bodies' centres.
  bool inLineOfSight(BodyId a, BodyId b) const;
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
  // mass and orientation now.
  Vec3 obstaclePosition(std::size_t index) const;
  Eigen::Quaterniond obstacleOrientation(std::size_t index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::world
