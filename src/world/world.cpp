#include "world/world.h"

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "world/articulated_body.h"
#include "world/body_grid.h"
#include "world/bullet_conversions.h"
#include "world/climbing_robot.h"
#include "world/dynamic_robot.h"
#include "world/flying_robot.h"
#include "world/grips.h"
#include "world/kinematic_body.h"
#include "world/loose_object.h"
#include "world/motion_check.h"
#include "world/static_friction.h"
#include "world/terrain.h"

namespace swarmsim::world {

namespace {

// Overlaps are resolved by passes over the pairs the broadphase found once
// per step, until none is deeper than the tolerance. Walls are resolved
// exactly in every pass, so robots never end a step inside a wall.
constexpr int kMaxResolutionPasses = 16;
constexpr double kOverlapTolerance = 1e-4;  // m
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


// Tracks and wheels adjust their contacts after collision detection and
// just before the solver, the one moment every manifold is fresh; then the
// motors find their wheels' and tracks' rows among the solver's, to share
// their torque by load in every iteration.
class DrivenSolver : public btSequentialImpulseConstraintSolver {
 public:
  btScalar solveGroup(btCollisionObject** bodies, int body_count, btPersistentManifold** manifolds,
                      int manifold_count, btTypedConstraint** constraints, int constraint_count,
                      const btContactSolverInfo& info, btIDebugDraw* debug, btDispatcher* dispatcher) override {
    DynamicWheeledRobot::prepareContacts(manifolds, manifold_count, batch_);
    ArticulatedBody::prepareContacts(manifolds, manifold_count);
    return btSequentialImpulseConstraintSolver::solveGroup(bodies, body_count, manifolds, manifold_count,
                                                           constraints, constraint_count, info, debug,
                                                           dispatcher);
  }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int body_count, btPersistentManifold** manifolds,
                                        int manifold_count, btTypedConstraint** constraints, int constraint_count,
                                        const btContactSolverInfo& info, btIDebugDraw* debug) override {
    const btScalar result = btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySetup(
        bodies, body_count, manifolds, manifold_count, constraints, constraint_count, info, debug);
    DynamicWheeledRobot::bindContactRows(batch_, m_tmpSolverContactConstraintPool,
                                         m_tmpSolverContactFrictionConstraintPool);
    return result;
  }

 private:
  DynamicWheeledRobot::Batch batch_;
};

// Bullet's island callback finds each island's joints by scanning all the
// world's joints, for every island: with one island per robot, 3 % of a step
// at 500 robots, and growing with the square of the swarm. This world finds
// them by binary search in the same sorted array and batches islands as
// Bullet does, so the solver gets the same groups in the same order.
class IslandWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

  void solveConstraints(btContactSolverInfo& info) override {
    m_sortedConstraints.resize(m_constraints.size());
    for (int i = 0; i < m_constraints.size(); ++i) m_sortedConstraints[i] = m_constraints[i];
    m_sortedConstraints.quickSort([](const btTypedConstraint* a, const btTypedConstraint* b) {
      return islandOf(a) < islandOf(b);
    });
    Islands islands(*m_constraintSolver, info, m_sortedConstraints, getDebugDrawer(), getDispatcher());
    m_constraintSolver->prepareSolve(getNumCollisionObjects(), getDispatcher()->getNumManifolds());
    m_islandManager->buildAndProcessIslands(getDispatcher(), this, &islands);
    islands.solve();
    m_constraintSolver->allSolved(info, getDebugDrawer());
  }

 private:
  // As Bullet's btGetConstraintIslandId.
  static int islandOf(const btTypedConstraint* c) {
    const int a = c->getRigidBodyA().getIslandTag();
    return a >= 0 ? a : c->getRigidBodyB().getIslandTag();
  }

  // Collects islands until a batch has more than m_minimumSolverBatchSize
  // joints and manifolds, then solves it.
  struct Islands final : btSimulationIslandManager::IslandCallback {
    Islands(btConstraintSolver& solver, const btContactSolverInfo& info, btAlignedObjectArray<btTypedConstraint*>& sorted,
            btIDebugDraw* debug, btDispatcher* dispatcher)
        : solver(solver), info(info), sorted(sorted), debug(debug), dispatcher(dispatcher) {}

    void processIsland(btCollisionObject** island_bodies, int body_count, btPersistentManifold** island_manifolds,
                       int manifold_count, int island) override {
      btTypedConstraint** begin = sorted.size() ? &sorted[0] : nullptr;
      btTypedConstraint** end = begin + sorted.size();
      if (island < 0) {  // islands not split (setSplitIslands): everything at once
        solver.solveGroup(island_bodies, body_count, island_manifolds, manifold_count, begin, sorted.size(), info,
                          debug, dispatcher);
        return;
      }
      btTypedConstraint** first =
          std::lower_bound(begin, end, island, [](const btTypedConstraint* c, int id) { return islandOf(c) < id; });
      btTypedConstraint** last =
          std::upper_bound(first, end, island, [](int id, const btTypedConstraint* c) { return id < islandOf(c); });
      for (int i = 0; i < body_count; ++i) bodies.push_back(island_bodies[i]);
      for (int i = 0; i < manifold_count; ++i) manifolds.push_back(island_manifolds[i]);
      for (btTypedConstraint** c = first; c != last; ++c) constraints.push_back(*c);
      if (constraints.size() + manifolds.size() > info.m_minimumSolverBatchSize) solve();
    }

    void solve() {
      solver.solveGroup(bodies.size() ? &bodies[0] : nullptr, bodies.size(),
                        manifolds.size() ? &manifolds[0] : nullptr, manifolds.size(),
                        constraints.size() ? &constraints[0] : nullptr, constraints.size(), info, debug, dispatcher);
      bodies.resize(0);
      manifolds.resize(0);
      constraints.resize(0);
    }

    btConstraintSolver& solver;
    const btContactSolverInfo& info;
    btAlignedObjectArray<btTypedConstraint*>& sorted;
    btIDebugDraw* debug;
    btDispatcher* dispatcher;
    btAlignedObjectArray<btCollisionObject*> bodies;
    btAlignedObjectArray<btPersistentManifold*> manifolds;
    btAlignedObjectArray<btTypedConstraint*> constraints;
  };
};

constexpr double kHeightFieldMargin = 0.0;  // m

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

// A body in the world, of whichever kind, and what the world keeps of it
// when it has left.
struct Slot {
  BodySpec spec;
  Pose2 start;
  Pose2 pose;  // where it was when it left the world
  double energy = 0;  // J spent (docs/physics.md, "Energy")
  std::unique_ptr<Body> body;  // nullptr once it has left the world
  // The body again when it is kinematic: the world pushes these apart itself.
  KinematicWheeledBody* kinematic = nullptr;
};

// The body of a kind for `spec`: one line per kind.
std::unique_ptr<Body> makeBody(const BodyContext& context, const BodySpec& spec, const Pose2& start, BodyId id,
                               KinematicWheeledBody*& kinematic) {
  if (spec.flight.present) return std::make_unique<FlyingRobot>(context, spec, start, id);
  if (spec.climbing.present) return std::make_unique<ClimbingRobot>(context, spec, start, id);
  if (spec.level_of_detail == LevelOfDetail::dynamic && spec.articulated)
    return std::make_unique<ArticulatedBody>(context, spec, start, id);
  if (spec.level_of_detail == LevelOfDetail::dynamic)
    return std::make_unique<DynamicWheeledRobot>(context, spec, start, id);
  auto body = std::make_unique<KinematicWheeledBody>(context, spec, start, static_cast<int>(id));
  kinematic = body.get();
  return body;
}

}  // namespace

struct World::Impl {
  WorldDefinition definition;
  std::vector<Wall> walls;
  std::vector<Box2> zone_bounds;  // one per zone, a cheap first test
  bool convex = false;
  long steps = 0;
  std::vector<Slot> bodies;
  bool has_dynamic = false;
  double max_radius = 0;

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  DrivenSolver solver;
  IslandWorld bullet{&dispatcher, &broadphase, &solver, &configuration};
  Grips grips{bullet};
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;
  std::vector<std::unique_ptr<LooseObject>> obstacles;  // as definition.obstacles
  std::vector<ObstacleRole> obstacle_roles;             // as definition.obstacles
  std::vector<std::size_t> fixed_obstacles;  // those that block lines of sight

  std::vector<Vec2> displacement;          // per body, one resolution pass
  std::vector<std::pair<BodyId, BodyId>> robot_pairs;
  // Scratch space for queries, which run on the world's own thread.
  mutable std::vector<BodyId> scratch;
  mutable std::vector<const Wall*> scratch_walls;
  mutable std::vector<std::size_t> scratch_obstacles;
  // Footprint centres as of the last step, and a grid of them, for queries.
  std::vector<Vec2> centres;
  BodyGrid grid;

  explicit Impl(const WorldDefinition& d) : definition(d) {
    bullet.setGravity(btVector3(0, 0, -definition.physics.gravity));
    // With one friction direction per contact (Bullet's default) a wheel's
    // single contact point holds only along its current slip; at rest the
    // robot creeps and yaws. Two directions hold it. Caching lets a track's
    // contacts keep the belt directions DynamicWheeledRobot::prepareContacts
    // gives them (only points flagged so are affected).
    if (definition.physics.two_friction_directions)
      bullet.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
    buildWalls();
    buildFloor();
    buildObstacles();
    describeObstacles();
    buildCeiling();
    has_dynamic = !obstacles.empty();
    for (const auto& zone : definition.zones) zone_bounds.push_back(zone.area.bounds());
    convex = isConvex(definition.arena.outline);
    grid.reset(definition.arena.outline.bounds(), kGridCell);
  }

  ~Impl() {
    grips.releaseAll();
    bodies.clear();  // bodies remove themselves from `bullet`
    for (auto& b : static_bodies) bullet.removeRigidBody(b.get());
    obstacles.clear();  // objects remove themselves from `bullet`
  }

  void addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& where) {
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
    info.m_startWorldTransform = where;
    info.m_friction = kStaticFriction;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(-1);
    bullet.addRigidBody(body.get());
    static_shapes.push_back(std::move(shape));
    static_bodies.push_back(std::move(body));
  }

  void addBox(const Box2& area, double bottom, double top) {
    const Vec2 half = (area.max - area.min) / 2, centre = (area.max + area.min) / 2;
    addStatic(std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), (top - bottom) / 2)),
              btTransform(btQuaternion::getIdentity(), btVector3(centre.x(), centre.y(), (top + bottom) / 2)));
  }

  // A plane, unless troughs cut holes in it: then boxes around the holes,
  // each hole with a bottom.
  void buildFloor() {
    const auto& terrain = definition.terrain;
    if (terrain.troughs.empty()) {
      addStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btTransform::getIdentity());
    } else {
      Box2 bounds = definition.arena.outline.bounds();
      const Vec2 margin = Vec2::Constant(definition.arena.wall_thickness + 1.0);
      bounds = {bounds.min - margin, bounds.max + margin};
      double deepest = 0;
      for (const Trough& t : terrain.troughs) {
        deepest = std::max(deepest, t.depth);
        addBox(t.area, -t.depth - 0.05, -t.depth);
      }
      for (const Box2& tile : floorTiles(bounds, terrain.troughs)) addBox(tile, -deepest - 0.05, 0);
    }
    for (const Step& step : terrain.steps) addBox(step.area, -0.05, step.height);
    for (const Ramp& r : terrain.ramps) addRamp(r);
    for (const HeightField& f : terrain.height_fields) addHeightField(f);
  }

  // A slab whose top face is the ramp, tilted about the axis across it.
  void addRamp(const Ramp& r) {
    constexpr double kThickness = 0.05;
    const Vec2 size = r.area.max - r.area.min, centre = (r.area.max + r.area.min) / 2;
    const double run = r.along_x ? size.x() : size.y();
    const double across = r.along_x ? size.y() : size.x();
    const double angle = std::atan2(r.to - r.from, run);
    const double length = std::hypot(run, r.to - r.from);
    // Tilting about y lifts +x for a negative angle; about x lifts +y for a positive one.
    const btQuaternion tilt = r.along_x ? btQuaternion(btVector3(0, 1, 0), -angle)
                                        : btQuaternion(btVector3(1, 0, 0), angle);
    const btVector3 top_centre(centre.x(), centre.y(), (r.from + r.to) / 2);
    const btVector3 down = quatRotate(tilt, btVector3(0, 0, -kThickness / 2));
    const btVector3 half = r.along_x ? btVector3(length / 2, across / 2, kThickness / 2)
                                     : btVector3(across / 2, length / 2, kThickness / 2);
    addStatic(std::make_unique<btBoxShape>(half), btTransform(tilt, top_centre + down));
  }

  // Bullet reads the samples in place: padded copies live as long as the world.
  std::vector<std::vector<float>> height_samples;

  // The field gets a skirt: one more ring of samples sunk below the floor,
  // so that nothing meets a thin triangle's free edge at floor level (a
  // track's end touching one got a horizontal normal and stopped dead).
  void addHeightField(const HeightField& f) {
    constexpr float kSkirt = -0.005f;  // m
    const int columns = f.columns + 2, rows = f.rows + 2;
    auto& samples = height_samples.emplace_back(static_cast<std::size_t>(columns * rows), kSkirt);
    for (int j = 0; j < f.rows; ++j)
      std::copy_n(f.heights.begin() + j * f.columns, f.columns, samples.begin() + (j + 1) * columns + 1);
    const auto [low, high] = std::minmax_element(samples.begin(), samples.end());
    // (The constructor taking PHY_FLOAT reads the samples as btScalar, i.e.
    // double in this build: use the one typed for float.)
    const float* data = samples.data();
    auto shape = std::make_unique<btHeightfieldTerrainShape>(columns, rows, data, *low, *high, 2, false);
    shape->setLocalScaling(btVector3(f.spacing, f.spacing, 1));
    // Thin triangles give contacts that penetrate them arbitrary normals: a
    // margin makes them solid, and the field sinks by it to compensate.
    shape->setMargin(kHeightFieldMargin);
    // Bullet centres a height field on its bounding box.
    const Box2 b = f.bounds();
    addStatic(std::move(shape), btTransform(btQuaternion::getIdentity(),
                                            btVector3((b.min.x() + b.max.x()) / 2, (b.min.y() + b.max.y()) / 2,
                                                      (*low + *high) / 2.0 - kHeightFieldMargin)));
  }

  // Loose obstacles stand on the ground unless raised (onto a shelf's
  // board, or as a board); mass 0 fixes one in place.
  void buildObstacles() {
    for (const auto& o : definition.obstacles)
      obstacles.push_back(std::make_unique<LooseObject>(
          bullet, o, highestGroundNear(definition.terrain, o.position, o.size.head<2>().norm() / 2)));
  }

  // What the sensing queries need to know of the obstacles beyond their bodies.
  void describeObstacles() {
    obstacle_roles.assign(definition.obstacles.size(), ObstacleRole::object);
    for (const ShelfDefinition& shelf : definition.shelves) {
      for (std::size_t index : shelf.board_obstacles) obstacle_roles.at(index) = ObstacleRole::board;
      for (std::size_t index : shelf.post_obstacles) obstacle_roles.at(index) = ObstacleRole::post;
    }
    for (std::size_t index = 0; index < obstacles.size(); ++index)
      if (obstacles[index]->fixed()) fixed_obstacles.push_back(index);
  }

  // True when the segment a-b passes through a wall below the wall's top.
  bool wallBetween(const Vec3& a, const Vec3& b) const {
    const Vec2 a2 = a.head<2>(), b2 = b.head<2>();
    const double length = (b2 - a2).norm();
    if (length == 0) return false;  // straight up or down: no wall is in the way
    const Vec2 dir = (b2 - a2) / length;
    const Box2 line{a2.cwiseMin(b2), a2.cwiseMax(b2)};
    for (const Wall& w : walls) {
      if (!w.bounds.overlaps(line)) continue;
      const double t = raySegment(a2, dir, w.a, w.b);
      if (t >= 0 && t <= length && a.z() + (b.z() - a.z()) * t / length <= definition.arena.wall_height)
        return true;
    }
    return false;
  }

  // A slab over the arena and its walls, its lower face at the ceiling's height.
  void buildCeiling() {
    const CeilingDefinition& c = definition.ceiling;
    if (!c.present) return;
    constexpr double kThickness = 0.1;  // m
    const Box2 b = definition.arena.outline.bounds();
    const Vec2 margin = Vec2::Constant(definition.arena.wall_thickness);
    addBox({b.min - margin, b.max + margin}, c.height, c.height + kThickness);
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
    const Slot& b = bodies[id];
    if (b.body) {
      const Vec3 p = b.body->position();
      return {p.x(), p.y()};
    }
    return {b.pose.x, b.pose.y};
  }

  static Vec3 livePosition(const Slot& b) {
    if (b.body) return b.body->position();
    return {b.pose.x, b.pose.y, 0};  // removed: on the floor
  }

  // A flying or climbing body's bottom above the top of a body on the
  // floor: the two cannot touch, and one's sensors at the other's height
  // miss it.
  static bool above(const Slot& b, double top) {
    return b.body && b.body->leavesTheFloor() && b.body->position().z() > top;
  }

  void stepKinematic(double dt) {
    for (auto& b : bodies)
      if (b.kinematic) b.kinematic->drive(dt);
    broadphase.calculateOverlappingPairs(&dispatcher);
    collectRobotPairs();
    for (int pass = 0; pass < kMaxResolutionPasses; ++pass)
      if (resolveOverlaps() < kOverlapTolerance) break;
    // Dynamic bodies collide with the kinematic ones where they now are.
    if (has_dynamic)
      for (auto& b : bodies)
        if (b.kinematic) b.kinematic->sync();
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
      KinematicWheeledBody* b = bodies[id].kinematic;
      if (!b) continue;
      b->moveTo(b->centre() + displacement[id]);
      deepest = std::max(deepest, keepInsideWalls(*b, bodies[id].spec.radius));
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
    if (above(bodies[i], bodies[j].spec.height) || above(bodies[j], bodies[i].spec.height)) return 0;
    const bool i_moves = bodies[i].kinematic, j_moves = bodies[j].kinematic;
    if (!i_moves && !j_moves) return 0;  // Bullet's contacts handle these
    const double share = (i_moves && j_moves) ? 0.5 : 1.0;
    if (i_moves) displacement[i] -= normal * overlap * share;
    if (j_moves) displacement[j] += normal * overlap * share;
    return overlap;
  }

  // Projects the body back inside the walls; returns how deep it was (m).
  double keepInsideWalls(KinematicWheeledBody& b, double r) {
    Vec2 p = b.centre();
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
    b.moveTo(p);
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
    for (auto& b : bodies)
      if (b.body) b.body->startControlStep();
    grips.startControlStep();
    const SubStep step{h, definition.physics.gravity, definition.ceiling};
    for (int s = 0; s < substeps; ++s) {
      for (auto& b : bodies)
        if (b.body) b.body->beforeSubStep(step);
      bullet.stepSimulation(h, 0);
      for (auto& b : bodies)
        if (b.body) b.body->afterSubStep(step);
      grips.afterSubStep(h);
    }
    for (auto& b : bodies)
      if (b.body) b.body->endControlStep(dt);
    grips.endControlStep(dt);
  }

  // docs/physics.md, "Energy".
  void spendEnergy(double dt) {
    for (Slot& b : bodies)
      if (b.body) b.energy = b.body->energyUsed(b.energy, dt, b.spec.power);
  }

  void rayFan(BodyId from, const Vec2& c, double z, double yaw, double rim, std::span<const Vec2> directions,
              double max_range, std::span<const BodyId> candidates, std::span<double> out) const;

  void refreshQueries() {
    grid.clear();
    for (BodyId id = 0; id < bodies.size(); ++id) {
      if (!bodies[id].body) continue;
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

BodyId World::addRobot(const BodySpec& spec, const Pose2& start) {
  auto& impl = *impl_;
  const auto id = static_cast<BodyId>(impl.bodies.size());
  Slot& slot = impl.bodies.emplace_back();
  slot.spec = spec;
  slot.pose = slot.start = start;
  const BodyContext context{impl.bullet, impl.definition, impl.obstacles, impl.grips};
  slot.body = makeBody(context, spec, start, id, slot.kinematic);
  impl.grips.add(id, spec, *slot.body);
  if (!slot.kinematic) impl.has_dynamic = true;
  impl.max_radius = std::max(impl.max_radius, spec.radius);
  impl.centres.push_back(impl.liveCentre(id));
  impl.grid.insert(id, impl.centres.back());
  if (slot.kinematic) slot.kinematic->sync();
  return id;
}

void World::push(BodyId id, const Vec3& impulse) {
  Slot& b = impl_->bodies.at(id);
  btRigidBody* body = b.body ? b.body->rigidBody() : nullptr;
  if (!body) return;
  body->activate(true);
  body->applyCentralImpulse(toBullet(impulse));
}

void World::removeBody(BodyId id) {
  auto& impl = *impl_;
  Slot& b = impl.bodies.at(id);
  if (!b.body) return;
  impl.grips.remove(id);
  b.pose = b.body->pose();
  b.body.reset();  // takes itself out of `bullet`
  b.kinematic = nullptr;
  impl.refreshQueries();
}

bool World::removed(BodyId id) const { return !impl_->bodies.at(id).body; }

std::span<const Vec2> World::centres() const { return impl_->centres; }

void World::setWheelSpeeds(BodyId id, double left, double right) {
  Slot& b = impl_->bodies.at(id);
  if (!b.body) return;
  const double cap = b.spec.max_wheel_speed;
  // A controller's NaN or infinity stops the wheel rather than the world.
  b.body->setWheelSpeeds(std::isfinite(left) ? std::clamp(left, -cap, cap) : 0.0,
                         std::isfinite(right) ? std::clamp(right, -cap, cap) : 0.0);
}

void World::step() {
  const double dt = impl_->definition.physics.control_step;
  if (impl_->has_dynamic) impl_->stepDynamic(dt);
  impl_->stepKinematic(dt);
  impl_->spendEnergy(dt);
  impl_->refreshQueries();
  ++impl_->steps;
}

std::vector<MotionFault> World::motionFaults() const {
  auto& impl = *impl_;
  std::vector<std::optional<std::string>> causes(impl.bodies.size());
  for (BodyId id = 0; id < impl.bodies.size(); ++id) {
    const Slot& b = impl.bodies[id];
    if (const btRigidBody* body = b.body ? b.body->rigidBody() : nullptr) causes[id] = bodyFault(*body, "its body");
  }
  // A joint belongs to its first body that is a robot's own (wheels, arms
  // and turrets are parts, with user index -1).
  for (int i = 0; i < impl.bullet.getNumConstraints(); ++i) {
    btTypedConstraint& joint = *impl.bullet.getConstraint(i);
    const int a = joint.getRigidBodyA().getUserIndex(), b = joint.getRigidBodyB().getUserIndex();
    const int owner = a >= 0 ? a : b;
    if (owner < 0 || causes[owner]) continue;
    causes[owner] = bodyFault(joint.getRigidBodyA(), "a jointed part");
    if (!causes[owner]) causes[owner] = bodyFault(joint.getRigidBodyB(), "a jointed part");
    if (const double stretch = jointStretch(joint); !causes[owner] && stretch > kTornJoint) {
      char text[64];
      std::snprintf(text, sizeof text, "a joint is torn %.3g m apart", stretch);
      causes[owner] = text;
    }
  }
  std::vector<MotionFault> faults;
  for (BodyId id = 0; id < causes.size(); ++id)
    if (causes[id]) faults.push_back({id, std::move(*causes[id])});
  return faults;
}

double World::energyUsed(BodyId id) const { return impl_->bodies.at(id).energy; }

double World::time() const { return impl_->steps * impl_->definition.physics.control_step; }

Pose2 World::pose(BodyId id) const {
  const Slot& b = impl_->bodies.at(id);
  return b.body ? b.body->pose() : b.pose;
}

Vec3 World::position(BodyId id) const { return Impl::livePosition(impl_->bodies.at(id)); }

Eigen::Quaterniond World::orientation(BodyId id) const {
  const Slot& b = impl_->bodies.at(id);
  if (b.body) return b.body->orientation();
  return Eigen::Quaterniond(Eigen::AngleAxisd(b.pose.yaw, Vec3::UnitZ()));
}

const BodySpec& World::spec(BodyId id) const { return impl_->bodies.at(id).spec; }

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
  const Pose2 p = pose(from);
  impl_->rayFan(from, {p.x, p.y}, position(from).z() + height, p.yaw, impl_->bodies[from].spec.radius, directions,
                max_range, candidates, out);
}

void World::rayDistances(BodyId from, const Vec3& origin, double yaw, std::span<const Vec2> directions,
                         double max_range, std::span<const BodyId> candidates, std::span<double> out) const {
  impl_->rayFan(from, origin.head<2>(), origin.z(), yaw, 0, directions, max_range, candidates, out);
}

// Horizontal rays at height z from the circle of radius `rim` about c,
// along `directions` turned by `yaw`; `from` is not seen.
void World::Impl::rayFan(BodyId from, const Vec2& c, double z, double yaw, double rim,
                         std::span<const Vec2> directions, double max_range, std::span<const BodyId> candidates,
                         std::span<double> out) const {
  assert(out.size() == directions.size());
  const auto& impl = *this;
  const double reach = rim + max_range;
  auto& near = impl.scratch;
  near.clear();
  for (BodyId other : candidates) {
    const Slot& o = impl.bodies[other];
    const double touch = reach + o.spec.radius;
    const double bottom = Impl::livePosition(o).z();
    if (other != from && z >= bottom && z <= bottom + o.spec.height &&
        (impl.centres[other] - c).squaredNorm() <= touch * touch)
      near.push_back(other);
  }
  auto& walls = impl.scratch_walls;
  walls.clear();
  if (z <= impl.definition.arena.wall_height)
    for (const Wall& w : impl.walls)
      if ((closestOnSegment(c, w.a, w.b) - c).squaredNorm() <= reach * reach) walls.push_back(&w);
  auto& obstacles = impl.scratch_obstacles;
  obstacles.clear();
  for (std::size_t index = 0; index < impl.obstacles.size(); ++index) {
    const Vec3 centre = impl.obstacles[index]->centre();
    const double bound = impl.obstacles[index]->reach(), touch = reach + bound;
    if (std::abs(centre.z() - z) <= bound && (centre.head<2>() - c).squaredNorm() <= touch * touch)
      obstacles.push_back(index);
  }
  if (near.empty() && walls.empty() && obstacles.empty()) {  // in the open: the usual case
    std::fill(out.begin(), out.end(), max_range);
    return;
  }
  const Eigen::Rotation2Dd to_world(yaw);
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
    for (std::size_t index : obstacles) {
      const Crossing crossing = impl.obstacles[index]->crossing({origin.x(), origin.y(), z}, {dir.x(), dir.y(), 0});
      if (!crossing.misses() && crossing.exit >= 0) best = std::min(best, std::max(crossing.enter, 0.0));
    }
    out[k] = best;
  }
}

bool World::inLineOfSight(BodyId a, BodyId b) const {
  // Body centres never leave the arena, and no wall of a convex arena can
  // come between two points inside it.
  return impl_->convex || !wallsBlock(impl_->centres[a], impl_->centres[b]);
}

bool World::inLineOfSight(const Vec3& a, const Vec3& b) const {
  // A segment no longer than this inside a solid only touches it (m).
  constexpr double kTouching = 1e-9;
  const auto& impl = *impl_;
  if (!impl.convex && impl.wallBetween(a, b)) return false;
  const Vec3 along = b - a;
  const double length2 = along.squaredNorm();
  for (std::size_t index : impl.fixed_obstacles) {
    const Vec3 centre = obstaclePosition(index);
    const double t = length2 > 0 ? std::clamp((centre - a).dot(along) / length2, 0.0, 1.0) : 0.0;
    const double bound = impl.obstacles[index]->reach();
    if ((a + t * along - centre).squaredNorm() > bound * bound) continue;  // far from the segment
    const Crossing crossing = impl.obstacles[index]->crossing(a, along);
    if ((std::min(crossing.exit, 1.0) - std::max(crossing.enter, 0.0)) * std::sqrt(length2) > kTouching)
      return false;
  }
  return true;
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

void* World::partOf(BodyId id, PartKind kind) const {
  const Slot& b = impl_->bodies.at(id);
  return b.body ? b.body->part(kind) : nullptr;
}

int World::grippedBy(BodyId id) const { return impl_->grips.grippedBy(id); }

std::size_t World::movingLinkCount(BodyId id) const {
  const Slot& b = impl_->bodies.at(id);
  return b.body ? b.body->linkCount() : 0;
}

LinkPose World::movingLink(BodyId id, std::size_t k) const { return impl_->bodies.at(id).body->link(k); }

const Pose2& World::startPose(BodyId id) const { return impl_->bodies.at(id).start; }

double World::groundHeight(const Vec2& p) const { return world::groundHeight(impl_->definition.terrain, p); }

Vec3 World::obstaclePosition(std::size_t index) const {
  return impl_->obstacles.at(index)->centre();
}

Eigen::Quaterniond World::obstacleOrientation(std::size_t index) const {
  return impl_->obstacles.at(index)->orientation();
}

ObstacleRole World::obstacleRole(std::size_t index) const { return impl_->obstacle_roles.at(index); }

}  // namespace swarmsim::world
