#include "world/world.h"

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "world/body_grid.h"
#include "world/bullet_conversions.h"
#include "world/dynamic_robot.h"
#include "world/terrain.h"

namespace swarmsim::world {

namespace {

// Collision filter groups. Kinematic robots never pair with walls in the
// broadphase: their wall contacts are resolved exactly against the outline.
constexpr int kKinematicGroup = btBroadphaseProxy::KinematicFilter;
constexpr int kKinematicMask = btBroadphaseProxy::KinematicFilter | btBroadphaseProxy::DefaultFilter;
constexpr int kDynamicGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kDynamicMask = btBroadphaseProxy::AllFilter;

// Overlaps are resolved by passes over the pairs the broadphase found once
// per step, until none is deeper than the tolerance. Walls are resolved
// exactly in every pass, so robots never end a step inside a wall.
constexpr int kMaxResolutionPasses = 16;
constexpr double kOverlapTolerance = 1e-4;  // m
constexpr double kPairMargin = 0.02;        // m, AABB inflation for the passes
constexpr double kGridCell = 0.5;           // m, about the camera's range

bool isConvex(const Polygon& polygon) {
  const auto& p = polygon.points;
  const std::size_t n = p.size();
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double turn = cross(p[(i + 1) % n] - p[i], p[(i + 2) % n] - p[(i + 1) % n]);
    const int s = (turn > 0) - (turn < 0);
    if (s != 0 && sign != 0 && s != sign) return false;
    if (s != 0) sign = s;
  }
  return true;
}


struct Wall {
  Vec2 a, b;
  Vec2 inward;  // unit normal pointing into the arena
  Box2 bounds;
};

// True when a rim point lies just behind a wall (a body pressed into it, as
// dynamic contacts allow): the sensor there touches the wall.
bool pokesThrough(const Vec2& rim_point, const Wall& w, double depth_limit) {
  const double behind = -w.inward.dot(rim_point - w.a);
  if (behind <= 0 || behind > depth_limit) return false;
  const Vec2 along = w.b - w.a;
  const double u = along.dot(rim_point - w.a) / along.squaredNorm();
  return u >= 0 && u <= 1;
}

struct Body {
  WheeledBodySpec spec;
  double left = 0, right = 0;
  Pose2 pose;  // kinematic and removed bodies only
  std::unique_ptr<btCollisionObject> object;  // kinematic bodies only
  std::unique_ptr<DynamicWheeledRobot> dynamic;
  bool removed = false;
  bool kinematic() const { return !dynamic && !removed; }
};

Pose2 integrateDifferentialDrive(const Pose2& p, double left, double right, double separation,
                                 double dt) {
  const double v = (left + right) / 2;
  const double w = (right - left) / separation;
  Pose2 next = p;
  if (std::abs(w * dt) < 1e-9) {
    next.x += v * std::cos(p.yaw) * dt;
    next.y += v * std::sin(p.yaw) * dt;
  } else {
    next.yaw = p.yaw + w * dt;
    next.x += v / w * (std::sin(next.yaw) - std::sin(p.yaw));
    next.y -= v / w * (std::cos(next.yaw) - std::cos(p.yaw));
  }
  // One step turns far less than a full turn: one correction wraps it.
  if (next.yaw > M_PI) next.yaw -= 2 * M_PI;
  if (next.yaw < -M_PI) next.yaw += 2 * M_PI;
  return next;
}

double yawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace

struct World::Impl {
  WorldDefinition definition;
  std::vector<Wall> walls;
  std::vector<Box2> zone_bounds;  // one per zone, a cheap first test
  bool convex = false;
  long steps = 0;
  std::vector<Body> bodies;
  bool has_dynamic = false;
  double max_radius = 0;

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld bullet{&dispatcher, &broadphase, &solver, &configuration};
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;
  std::vector<std::unique_ptr<btRigidBody>> obstacles;  // as definition.obstacles

  std::vector<Vec2> displacement;          // per body, one resolution pass
  std::vector<std::pair<BodyId, BodyId>> robot_pairs;
  // Scratch space for queries, which run on the world's own thread.
  mutable std::vector<BodyId> scratch;
  mutable std::vector<const Wall*> scratch_walls;
  // Footprint centres as of the last step, and a grid of them, for queries.
  std::vector<Vec2> centres;
  BodyGrid grid;

  explicit Impl(const WorldDefinition& d) : definition(d) {
    bullet.setGravity(btVector3(0, 0, -definition.physics.gravity));
    buildWalls();
    buildFloor();
    buildObstacles();
    has_dynamic = !obstacles.empty();
    for (const auto& zone : definition.zones) zone_bounds.push_back(zone.area.bounds());
    convex = isConvex(definition.arena.outline);
    grid.reset(definition.arena.outline.bounds(), kGridCell);
  }

  ~Impl() {
    for (auto& b : bodies)
      if (b.object) bullet.removeCollisionObject(b.object.get());
    bodies.clear();  // dynamic robots remove themselves from `bullet`
    for (auto& b : static_bodies) bullet.removeRigidBody(b.get());
    for (auto& b : obstacles) bullet.removeRigidBody(b.get());
  }

  void addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& where) {
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
    info.m_startWorldTransform = where;
    info.m_friction = 0.5;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(-1);
    bullet.addRigidBody(body.get());
    static_shapes.push_back(std::move(shape));
    static_bodies.push_back(std::move(body));
  }

  void buildFloor() {
    addStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btTransform::getIdentity());
  }

  // Loose obstacles stand on the ground; mass 0 fixes one in place.
  void buildObstacles() {
    for (const auto& o : definition.obstacles) {
      std::unique_ptr<btCollisionShape> shape;
      if (o.cylinder)
        shape = std::make_unique<btCylinderShapeZ>(btVector3(o.size.x() / 2, o.size.x() / 2, o.size.z() / 2));
      else
        shape = std::make_unique<btBoxShape>(btVector3(o.size.x() / 2, o.size.y() / 2, o.size.z() / 2));
      btVector3 inertia(0, 0, 0);
      if (o.mass > 0) shape->calculateLocalInertia(o.mass, inertia);
      const double base = highestGroundNear(definition.terrain, o.position, o.size.head<2>().norm() / 2);
      btRigidBody::btRigidBodyConstructionInfo info(o.mass, nullptr, shape.get(), inertia);
      info.m_startWorldTransform = btTransform(btQuaternion(btVector3(0, 0, 1), o.yaw),
                                               btVector3(o.position.x(), o.position.y(), base + o.size.z() / 2));
      info.m_friction = o.friction;
      auto body = std::make_unique<btRigidBody>(info);
      body->setUserIndex(-1);
      body->setActivationState(DISABLE_DEACTIVATION);
      bullet.addRigidBody(body.get());
      static_shapes.push_back(std::move(shape));
      obstacles.push_back(std::move(body));
    }
  }

  // Walls stand outside the outline, their inner faces on its edges.
  void buildWalls() {
    const auto& outline = definition.arena.outline.points;
    const std::size_t n = outline.size();
    double signed_area = 0;
    for (std::size_t i = 0; i < n; ++i)
      signed_area += outline[i].x() * outline[(i + 1) % n].y() - outline[(i + 1) % n].x() * outline[i].y();
    const double outward_sign = signed_area > 0 ? 1 : -1;
    const double thickness = definition.arena.wall_thickness;
    const double height = definition.arena.wall_height;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = outline[i], b = outline[(i + 1) % n];
      const Vec2 along = (b - a).normalized();
      const Vec2 outward = outward_sign * Vec2(along.y(), -along.x());
      walls.push_back({a, b, -outward, {a.cwiseMin(b), a.cwiseMax(b)}});
      const Vec2 centre = (a + b) / 2 + outward * thickness / 2;
      btTransform where(btQuaternion(btVector3(0, 0, 1), std::atan2(along.y(), along.x())),
                        btVector3(centre.x(), centre.y(), height / 2));
      addStatic(std::make_unique<btBoxShape>(btVector3((b - a).norm() / 2 + thickness, thickness / 2,
                                                       height / 2)),
                where);
    }
  }

  Vec2 liveCentre(BodyId id) const {
    const Body& b = bodies[id];
    if (b.dynamic) {
      const Vec3 p = b.dynamic->position();
      return {p.x(), p.y()};
    }
    return {b.pose.x, b.pose.y};
  }

  void syncKinematic(Body& b) {
    // A Z cylinder looks the same at every yaw: only its position matters.
    b.object->setWorldTransform(
        btTransform(btQuaternion::getIdentity(), btVector3(b.pose.x, b.pose.y, b.spec.height / 2)));
    // Inflated so that the pairs found once per step still cover the small
    // moves of the resolution passes.
    const double reach = b.spec.radius + kPairMargin;
    broadphase.setAabb(b.object->getBroadphaseHandle(),
                       btVector3(b.pose.x - reach, b.pose.y - reach, 0),
                       btVector3(b.pose.x + reach, b.pose.y + reach, b.spec.height), &dispatcher);
  }

  void stepKinematic(double dt) {
    for (auto& b : bodies)
      if (b.kinematic()) {
        b.pose = integrateDifferentialDrive(b.pose, b.left, b.right, b.spec.wheel_separation, dt);
        syncKinematic(b);
      }
    broadphase.calculateOverlappingPairs(&dispatcher);
    collectRobotPairs();
    for (int pass = 0; pass < kMaxResolutionPasses; ++pass)
      if (resolveOverlaps() < kOverlapTolerance) break;
    // Dynamic bodies collide with the kinematic ones where they now are.
    if (has_dynamic)
      for (auto& b : bodies)
        if (b.kinematic()) syncKinematic(b);
  }

  void collectRobotPairs() {
    robot_pairs.clear();
    btBroadphasePairArray& pairs = broadphase.getOverlappingPairCache()->getOverlappingPairArray();
    for (int i = 0; i < pairs.size(); ++i) {
      const auto* a = static_cast<const btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
      const auto* b = static_cast<const btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
      if (a->getUserIndex() < 0 || b->getUserIndex() < 0) continue;
      robot_pairs.emplace_back(static_cast<BodyId>(a->getUserIndex()),
                               static_cast<BodyId>(b->getUserIndex()));
    }
  }

  // One Jacobi pass: displacements are summed before any is applied, so the
  // order in which Bullet reports pairs cannot change the result. Returns
  // the deepest overlap it found (m).
  double resolveOverlaps() {
    displacement.assign(bodies.size(), Vec2::Zero());
    double deepest = 0;
    for (const auto& [i, j] : robot_pairs) deepest = std::max(deepest, separate(i, j));
    for (BodyId id = 0; id < bodies.size(); ++id) {
      Body& b = bodies[id];
      if (!b.kinematic()) continue;
      b.pose.x += displacement[id].x();
      b.pose.y += displacement[id].y();
      deepest = std::max(deepest, keepInsideWalls(b));
    }
    return deepest;
  }

  double separate(BodyId i, BodyId j) {
    const Vec2 delta = liveCentre(j) - liveCentre(i);
    const double minimum = bodies[i].spec.radius + bodies[j].spec.radius;
    const double distance2 = delta.squaredNorm();
    if (distance2 >= minimum * minimum) return 0;
    const double distance = std::sqrt(distance2);
    // Coincident centres: separate along x, deterministically.
    const Vec2 normal = distance > 1e-12 ? Vec2(delta / distance) : Vec2(1, 0);
    const double overlap = minimum - distance;
    const bool i_moves = !bodies[i].dynamic, j_moves = !bodies[j].dynamic;
    if (!i_moves && !j_moves) return 0;  // Bullet's contacts handle these
    const double share = (i_moves && j_moves) ? 0.5 : 1.0;
    if (i_moves) displacement[i] -= normal * overlap * share;
    if (j_moves) displacement[j] += normal * overlap * share;
    return overlap;
  }

  // Projects the body back inside the walls; returns how deep it was (m).
  double keepInsideWalls(Body& b) {
    const double r = b.spec.radius;
    Vec2 p(b.pose.x, b.pose.y);
    // Far from every wall's line: nothing to do (the usual case).
    bool near_a_wall = false;
    for (const Wall& w : walls) near_a_wall |= w.inward.dot(p - w.a) < r;
    if (!near_a_wall) return 0;
    double depth = 0;
    if (!definition.arena.outline.contains(p)) {
      const Vec2 inside = nearestOnOutline(p);
      depth = (inside - p).norm() + r;
      p = inside;
    }
    for (const Wall& w : walls) {
      if (w.inward.dot(p - w.a) >= r) continue;
      const Vec2 closest = closestOnSegment(p, w.a, w.b);
      const Vec2 away = p - closest;
      const double distance = away.norm();
      if (distance >= r) continue;
      p = closest + (distance > 1e-12 ? Vec2(away / distance) : w.inward) * r;
      depth = std::max(depth, r - distance);
    }
    b.pose.x = p.x();
    b.pose.y = p.y();
    return depth;
  }


  Vec2 nearestOnOutline(const Vec2& p) const {
    Vec2 best = walls.front().a;
    for (const Wall& w : walls) {
      const Vec2 c = closestOnSegment(p, w.a, w.b);
      if ((c - p).squaredNorm() < (best - p).squaredNorm()) best = c;
    }
    return best;
  }

  void stepDynamic(double dt) {
    const int substeps = definition.physics.substeps;
    const double h = dt / substeps;
    for (int s = 0; s < substeps; ++s) {
      for (auto& b : bodies)
        if (b.dynamic) b.dynamic->applyMotors(h);
      bullet.stepSimulation(h, 0);
    }
  }

  void refreshQueries() {
    grid.clear();
    for (BodyId id = 0; id < bodies.size(); ++id) {
      if (bodies[id].removed) continue;
      centres[id] = liveCentre(id);
      grid.insert(id, centres[id]);
    }
  }
};

World::World(const WorldDefinition& definition) : impl_(std::make_unique<Impl>(definition)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const WorldDefinition& World::definition() const { return impl_->definition; }

BodyId World::addWheeledRobot(const WheeledBodySpec& spec, const Pose2& start) {
  auto& impl = *impl_;
  const auto id = static_cast<BodyId>(impl.bodies.size());
  Body body;
  body.spec = spec;
  body.pose = start;
  if (spec.level_of_detail == LevelOfDetail::dynamic) {
    body.dynamic = std::make_unique<DynamicWheeledRobot>(impl.bullet, spec, start, kDynamicGroup,
                                                         kDynamicMask, static_cast<int>(id));
    impl.has_dynamic = true;
  } else {
    auto shape = std::make_unique<btCylinderShapeZ>(btVector3(spec.radius, spec.radius, spec.height / 2));
    body.object = std::make_unique<btCollisionObject>();
    body.object->setCollisionShape(shape.get());
    body.object->setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT);
    body.object->setUserIndex(static_cast<int>(id));
    impl.static_shapes.push_back(std::move(shape));
    impl.bullet.addCollisionObject(body.object.get(), kKinematicGroup, kKinematicMask);
  }
  impl.max_radius = std::max(impl.max_radius, spec.radius);
  impl.bodies.push_back(std::move(body));
  impl.centres.push_back(impl.liveCentre(id));
  impl.grid.insert(id, impl.centres.back());
  if (!impl.bodies.back().dynamic) impl.syncKinematic(impl.bodies.back());
  return id;
}

void World::removeBody(BodyId id) {
  auto& impl = *impl_;
  Body& b = impl.bodies.at(id);
  if (b.removed) return;
  b.pose = pose(id);
  if (b.object) impl.bullet.removeCollisionObject(b.object.get());
  b.object.reset();
  b.dynamic.reset();  // removes itself from `bullet`
  b.removed = true;
  impl.refreshQueries();
}

bool World::removed(BodyId id) const { return impl_->bodies.at(id).removed; }

std::span<const Vec2> World::centres() const { return impl_->centres; }

void World::setWheelSpeeds(BodyId id, double left, double right) {
  Body& b = impl_->bodies.at(id);
  if (b.removed) return;
  const double cap = b.spec.max_wheel_speed;
  // A controller's NaN or infinity stops the wheel rather than the world.
  b.left = std::isfinite(left) ? std::clamp(left, -cap, cap) : 0.0;
  b.right = std::isfinite(right) ? std::clamp(right, -cap, cap) : 0.0;
  if (b.dynamic) b.dynamic->setWheelSpeeds(b.left, b.right);
}

void World::step() {
  const double dt = impl_->definition.physics.control_step;
  if (impl_->has_dynamic) impl_->stepDynamic(dt);
  impl_->stepKinematic(dt);
  impl_->refreshQueries();
  ++impl_->steps;
}

double World::time() const { return impl_->steps * impl_->definition.physics.control_step; }

Pose2 World::pose(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  if (!b.dynamic) return b.pose;
  const Vec3 p = b.dynamic->position();
  return {p.x(), p.y(), yawOf(b.dynamic->orientation())};
}

Vec3 World::position(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  return b.dynamic ? b.dynamic->position() : Vec3(b.pose.x, b.pose.y, 0);  // removed: on the floor
}

Eigen::Quaterniond World::orientation(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  if (b.dynamic) return b.dynamic->orientation();
  return Eigen::Quaterniond(Eigen::AngleAxisd(b.pose.yaw, Vec3::UnitZ()));
}

const WheeledBodySpec& World::spec(BodyId id) const { return impl_->bodies.at(id).spec; }

void World::bodiesNear(const Vec2& centre, double radius, BodyId exclude,
                       std::vector<BodyId>& out) const {
  const auto& impl = *impl_;
  impl.grid.forEachNear(centre, radius + impl.max_radius, [&](std::uint32_t id) {
    const double reach = radius + impl.bodies[id].spec.radius;
    if (id != exclude && (impl.centres[id] - centre).squaredNorm() <= reach * reach)
      out.push_back(id);
  });
}

void World::rimRayDistances(BodyId from, double height, std::span<const Vec2> directions,
                            double max_range, std::span<const BodyId> candidates,
                            std::span<double> out) const {
  assert(out.size() == directions.size());
  const auto& impl = *impl_;
  const Pose2 p = pose(from);
  const Vec2 c(p.x, p.y);
  const double rim = impl.bodies[from].spec.radius;
  const double reach = rim + max_range;
  auto& near = impl.scratch;
  near.clear();
  for (BodyId other : candidates) {
    const double touch = reach + impl.bodies[other].spec.radius;
    if (other != from && height <= impl.bodies[other].spec.height &&
        (impl.centres[other] - c).squaredNorm() <= touch * touch)
      near.push_back(other);
  }
  auto& walls = impl.scratch_walls;
  walls.clear();
  if (height <= impl.definition.arena.wall_height)
    for (const Wall& w : impl.walls)
      if ((closestOnSegment(c, w.a, w.b) - c).squaredNorm() <= reach * reach) walls.push_back(&w);
  if (near.empty() && walls.empty()) {  // in the open: the usual case
    std::fill(out.begin(), out.end(), max_range);
    return;
  }
  const Eigen::Rotation2Dd to_world(p.yaw);
  for (std::size_t k = 0; k < directions.size(); ++k) {
    const Vec2 dir = to_world * directions[k];
    const Vec2 origin = c + dir * rim;
    double best = max_range;
    for (const Wall* w : walls) {
      const double t = pokesThrough(origin, *w, rim) ? 0 : raySegment(origin, dir, w->a, w->b);
      if (t >= 0 && t < best) best = t;
    }
    for (BodyId other : near) {
      const double t = rayCircle(origin, dir, impl.centres[other], impl.bodies[other].spec.radius);
      if (t >= 0 && t < best) best = t;
    }
    out[k] = best;
  }
}

bool World::inLineOfSight(BodyId a, BodyId b) const {
  // Body centres never leave the arena, and no wall of a convex arena can
  // come between two points inside it.
  return impl_->convex || !wallsBlock(impl_->centres[a], impl_->centres[b]);
}

bool World::wallsBlock(const Vec2& a, const Vec2& b) const {
  const Box2 line{a.cwiseMin(b), a.cwiseMax(b)};
  for (const Wall& w : impl_->walls)
    if (w.bounds.overlaps(line) && segmentsIntersect(a, b, w.a, w.b)) return true;
  return false;
}

const ZoneDefinition* World::zoneAt(const Vec2& p) const {
  const auto& zones = impl_->definition.zones;
  for (std::size_t i = zones.size(); i-- > 0;)
    if (impl_->zone_bounds[i].contains(p) && zones[i].area.contains(p)) return &zones[i];
  return nullptr;
}

double World::groundAt(const Vec2& p) const {
  const ZoneDefinition* zone = zoneAt(p);
  return zone ? zone->ground : impl_->definition.arena.floor_ground;
}

bool World::isFree(const Vec2& centre, double radius) const {
  const auto& impl = *impl_;
  if (!impl.definition.arena.outline.contains(centre)) return false;
  if (impl.definition.arena.outline.distanceToBoundary(centre) < radius) return false;
  auto& near = impl.scratch;
  near.clear();
  bodiesNear(centre, radius, std::numeric_limits<BodyId>::max(), near);
  return near.empty();
}

double World::groundHeight(const Vec2& p) const { return world::groundHeight(impl_->definition.terrain, p); }

Vec3 World::obstaclePosition(std::size_t index) const {
  return fromBullet(impl_->obstacles.at(index)->getWorldTransform().getOrigin());
}

Eigen::Quaterniond World::obstacleOrientation(std::size_t index) const {
  return fromBullet(impl_->obstacles.at(index)->getWorldTransform().getRotation());
}

}  // namespace swarmsim::world
