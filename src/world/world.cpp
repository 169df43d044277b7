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

#include "world/body_grid.h"
#include "world/bullet_conversions.h"
#include "world/dynamic_robot.h"
#include "world/climbing_robot.h"
#include "world/flying_robot.h"
#include "world/motion_check.h"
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
// A held ring's turret: light against the chassis (kg), but with an inertia
// (kg m^2) about ten times a 10 cm ring's: with its own, the solver left the
// two joints through it 2 cm soft under a robot's pull.
constexpr double kTurretMass = 0.1;
constexpr double kTurretInertia = 0.005;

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

// A jaw touches a ring when it is this close to the ring's surface.
constexpr double kJawTouch = 0.01;  // m: the open jaw spans 2 cm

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

// While a body's ring is held: its turret as a body of its own on a hinge
// about the body's axis, so the ring turns with the turret when the turret
// is free or driven, as on the robot (one turret carries gripper and ring).
struct HeldRing {
  std::unique_ptr<btRigidBody> turret;
  std::unique_ptr<btGeneric6DofSpring2Constraint> hinge;  // chassis (A) to turret (B)
  JointFeedback feedback;
  double base_angle;  // the body's turret angle when the ring was first gripped
  int grips = 0;      // grippers that hold it
};

struct Body {
  BodySpec spec;
  double left = 0, right = 0;
  // Gripper and turret (dynamic bodies with a gripper).
  bool gripper_closed = false;
  bool grip_broke = false;  // in the current control step
  TurretMode turret_mode = TurretMode::locked;
  double turret_speed = 0;  // rad/s, TurretMode::speed
  double turret_angle = 0;  // rad, while neither gripping nor held
  std::unique_ptr<HeldRing> held_ring;
  // Sums over the control step's sub-steps (s), for DriveForces.
  Vec2 traction_sum{0, 0};
  double turret_torque_sum = 0;
  DriveForces forces;
  Pose2 pose;  // kinematic and removed bodies only
  Pose2 start;
  std::unique_ptr<btCollisionObject> object;  // kinematic bodies only
  std::unique_ptr<DynamicWheeledRobot> dynamic;
  std::unique_ptr<RigidRobot> rigid;  // a flying or climbing body, as one of these says
  FlyingRobot* flying = nullptr;
  ClimbingRobot* climbing = nullptr;
  bool removed = false;
  double energy = 0;  // J spent (docs/physics.md, "Energy")
  bool kinematic() const { return !dynamic && !rigid && !removed; }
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
  DrivenSolver solver;
  btSphereShape turret_shape{0.01};  // held rings' turrets, which touch nothing
  IslandWorld bullet{&dispatcher, &broadphase, &solver, &configuration};
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;
  std::vector<std::unique_ptr<btRigidBody>> obstacles;  // as definition.obstacles
  std::vector<ObstacleRole> obstacle_roles;             // as definition.obstacles
  std::vector<double> obstacle_reach;  // m, from each obstacle's centre to its farthest corner
  std::vector<std::size_t> fixed_obstacles;  // those that block lines of sight

  // A joint from a gripper's turret axis to the turret of the body whose
  // ring it holds.
  struct Grip {
    BodyId gripper, held;
    double base_angle;  // turret angle when it closed
    std::unique_ptr<btGeneric6DofSpring2Constraint> joint;
    std::unique_ptr<JointFeedback> feedback;
  };
  std::vector<Grip> grips;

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
    while (!grips.empty()) release(grips.size() - 1);
    for (auto& b : bodies)
      if (b.object) bullet.removeCollisionObject(b.object.get());
    bodies.clear();  // dynamic robots remove themselves from `bullet`
    for (auto& b : static_bodies) bullet.removeRigidBody(b.get());
    for (auto& b : obstacles) bullet.removeRigidBody(b.get());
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
    for (const auto& o : definition.obstacles) {
      std::unique_ptr<btCollisionShape> shape;
      if (o.cylinder)
        shape = std::make_unique<btCylinderShapeZ>(btVector3(o.size.x() / 2, o.size.x() / 2, o.size.z() / 2));
      else
        shape = std::make_unique<btBoxShape>(btVector3(o.size.x() / 2, o.size.y() / 2, o.size.z() / 2));
      btVector3 inertia(0, 0, 0);
      if (o.mass > 0) shape->calculateLocalInertia(o.mass, inertia);
      const double base = o.elevation > 0 ? o.elevation
                                           : highestGroundNear(definition.terrain, o.position,
                                                               o.size.head<2>().norm() / 2);
      btRigidBody::btRigidBodyConstructionInfo info(o.mass, nullptr, shape.get(), inertia);
      info.m_startWorldTransform = btTransform(btQuaternion(btVector3(0, 0, 1), o.yaw),
                                               btVector3(o.position.x(), o.position.y(), base + o.size.z() / 2));
      info.m_friction = o.friction / kStaticFriction;
      auto body = std::make_unique<btRigidBody>(info);
      body->setUserIndex(-1);
      body->setActivationState(DISABLE_DEACTIVATION);
      bullet.addRigidBody(body.get());
      static_shapes.push_back(std::move(shape));
      obstacles.push_back(std::move(body));
    }
  }

  // What the sensing queries need to know of the obstacles beyond their bodies.
  void describeObstacles() {
    obstacle_roles.assign(definition.obstacles.size(), ObstacleRole::object);
    for (const ShelfDefinition& shelf : definition.shelves) {
      for (std::size_t index : shelf.board_obstacles) obstacle_roles.at(index) = ObstacleRole::board;
      for (std::size_t index : shelf.post_obstacles) obstacle_roles.at(index) = ObstacleRole::post;
    }
    for (std::size_t index = 0; index < definition.obstacles.size(); ++index) {
      const ObstacleDefinition& o = definition.obstacles[index];
      obstacle_reach.push_back(o.size.norm() / 2);  // a cylinder's (d, d, h) overestimates: fine
      if (o.mass == 0) fixed_obstacles.push_back(index);
    }
  }

  // The line origin + t dir through obstacle `index` where it is now.
  Crossing crossObstacle(std::size_t index, const Vec3& origin, const Vec3& dir) const {
    const btTransform& t = obstacles[index]->getWorldTransform();
    const Vec3 o = fromBullet(t.invXform(toBullet(origin)));
    const Vec3 d = fromBullet(t.getBasis().transpose() * toBullet(dir));
    const ObstacleDefinition& shape = definition.obstacles[index];
    return shape.cylinder ? lineThroughCylinder(o, d, shape.size.x() / 2, shape.size.z() / 2)
                          : lineThroughBox(o, d, shape.size / 2);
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
    const Body& b = bodies[id];
    if (b.dynamic || b.rigid) {
      const Vec3 p = livePosition(b);
      return {p.x(), p.y()};
    }
    return {b.pose.x, b.pose.y};
  }

  static Vec3 livePosition(const Body& b) {
    if (b.dynamic) return b.dynamic->position();
    if (b.rigid) return b.rigid->position();
    return {b.pose.x, b.pose.y, 0};  // kinematic and removed: on the floor
  }

  // A flying or climbing body's bottom above the top of a body on the
  // floor: the two cannot touch, and one's sensors at the other's height
  // miss it.
  bool above(const Body& b, double top) const { return b.rigid && livePosition(b).z() > top; }

  // The Bullet body that carries a dynamic body's ring, and its frame's
  // height above the body's bottom; none for kinematic bodies.
  static btRigidBody* chassisOf(const Body& b) {
    if (b.dynamic) return &b.dynamic->chassis();
    if (b.rigid) return &b.rigid->body();
    return nullptr;
  }
  static double frameHeight(const Body& b) {
    return b.rigid ? b.rigid->centreHeight() : b.spec.wheel_radius;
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
    if (above(bodies[i], bodies[j].spec.height) || above(bodies[j], bodies[i].spec.height)) return 0;
    const bool i_moves = bodies[i].kinematic(), j_moves = bodies[j].kinematic();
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
    for (auto& b : bodies) {
      if (b.rigid) b.rigid->startControlStep();
      if (b.dynamic) b.dynamic->startControlStep();
      b.traction_sum.setZero();
      b.turret_torque_sum = 0;
      b.grip_broke = false;
    }
    const double g = definition.physics.gravity;
    for (int s = 0; s < substeps; ++s) {
      for (auto& b : bodies) {
        if (b.dynamic) b.dynamic->applyMotors(h);
        if (b.rigid) b.rigid->applyForces(h, g);
      }
      bullet.stepSimulation(h, 0);
      for (auto& b : bodies) {
        if (b.dynamic) b.dynamic->measure(h);
        if (b.rigid) b.rigid->afterStep(h, g, definition.ceiling);
      }
      measureGrips(h);
    }
    for (auto& b : bodies) {
      if (!b.dynamic) continue;
      b.forces.left_torque = b.dynamic->leftTorqueSum() / dt;
      b.forces.right_torque = b.dynamic->rightTorqueSum() / dt;
      b.forces.traction = b.traction_sum / dt;
      b.forces.turret_torque = b.turret_torque_sum / dt;
      if (b.turret_mode == TurretMode::speed && !b.held_ring && !gripOf(static_cast<BodyId>(&b - bodies.data())))
        b.turret_angle += std::clamp(b.turret_speed, -b.spec.gripper.turret_speed, b.spec.gripper.turret_speed) * dt;
    }
  }

  // Grip forces feed the traction sensors; a grip pulled beyond its
  // gripper's limit breaks.
  void measureGrips(double h) {
    for (std::size_t i = 0; i < grips.size();) {
      Grip& g = grips[i];
      Body& gripper = bodies[g.gripper];
      const btJointFeedback& f = *g.feedback;
      const btTransform& t = gripper.dynamic->chassis().getWorldTransform();
      gripper.traction_sum += horizontal(t, f.m_appliedForceBodyA) * h;
      gripper.turret_torque_sum += f.m_appliedTorqueBodyA.dot(t.getBasis().getColumn(2)) * h;
      if (f.m_appliedForceBodyA.length() > gripper.spec.gripper.break_force) {
        gripper.turret_angle = turretAngle(*g.joint, g.base_angle);
        gripper.grip_broke = true;
        release(i);
      } else {
        ++i;
      }
    }
    if (grips.empty()) return;  // no held rings either: spare the scan of every body
    for (Body& held : bodies) {
      if (!held.held_ring) continue;
      const btJointFeedback& f = held.held_ring->feedback;
      const btTransform& t = chassisOf(held)->getWorldTransform();
      held.traction_sum += horizontal(t, f.m_appliedForceBodyA) * h;
      held.turret_torque_sum += f.m_appliedTorqueBodyA.dot(t.getBasis().getColumn(2)) * h;
    }
  }

  // A world force in a body's horizontal frame.
  static Vec2 horizontal(const btTransform& t, const btVector3& force) {
    const btVector3 local = t.getBasis().transpose() * force;
    return Vec2(local.x(), local.y());
  }

  const Grip* gripOf(BodyId gripper) const {
    for (const Grip& g : grips)
      if (g.gripper == gripper) return &g;
    return nullptr;
  }

  // A turret's angle on its body from the joint about its axis (body A):
  // the constraint's angle turns frame A against frame B, so the turret
  // turns the other way.
  static double turretAngle(btGeneric6DofSpring2Constraint& joint, double base_angle) {
    joint.calculateTransforms();
    return base_angle - joint.getAngle(2);
  }

  double turretAngle(BodyId id) const {
    const Body& b = bodies[id];
    if (const Grip* g = gripOf(id)) return turretAngle(*g->joint, g->base_angle);
    if (b.held_ring) return turretAngle(*b.held_ring->hinge, b.held_ring->base_angle);
    return b.turret_angle;
  }

  void release(std::size_t index) {
    const BodyId held = grips[index].held;
    ignoreContacts(grips[index].gripper, held, false);
    bullet.removeConstraint(grips[index].joint.get());
    grips.erase(grips.begin() + static_cast<std::ptrdiff_t>(index));
    Body& b = bodies[held];
    if (--b.held_ring->grips > 0) return;
    b.turret_angle = turretAngle(held);
    bullet.removeConstraint(b.held_ring->hinge.get());
    bullet.removeRigidBody(b.held_ring->turret.get());
    b.held_ring.reset();
  }

  // The jaw's point in the world: on the turret, `reach` from the axis.
  btVector3 jawPoint(const Body& b) const {
    const GripperSpec& g = b.spec.gripper;
    const btVector3 local(g.reach * std::cos(b.turret_angle), g.reach * std::sin(b.turret_angle),
                          g.height - b.spec.wheel_radius);
    return b.dynamic->chassis().getWorldTransform() * local;
  }

  // The body whose ring the jaw touches (the nearest to its surface), or none.
  std::optional<BodyId> ringAtJaw(BodyId id) const {
    const btVector3 jaw = jawPoint(bodies[id]);
    std::optional<BodyId> best;
    double best_gap = kJawTouch;
    for (BodyId other = 0; other < bodies.size(); ++other) {
      const Body& o = bodies[other];
      if (other == id || !chassisOf(o) || !o.spec.ring.present) continue;
      // In the other body's frame, from its footprint centre.
      const btVector3 p = chassisOf(o)->getWorldTransform().invXform(jaw) + btVector3(0, 0, frameHeight(o));
      const double gap = std::abs(std::hypot(p.x(), p.y()) - o.spec.ring.radius);
      const bool level = std::abs(p.z() - o.spec.ring.height) <= o.spec.ring.thickness / 2 + kJawTouch;
      if (level && gap <= best_gap) {
        best_gap = gap;
        best = other;
      }
    }
    return best;
  }

  // A gripper on `id` closes on `other`'s ring: a joint from the gripper's
  // turret axis, at the jaw's height, to the other's turret.
  void grip(BodyId id, BodyId other) {
    Body& b = bodies[id];
    btRigidBody& turret = holdRing(other);
    const btTransform frame_a(btQuaternion(btVector3(0, 0, 1), b.turret_angle),
                              btVector3(0, 0, b.spec.gripper.height - b.spec.wheel_radius));
    btTransform frame_b =
        turret.getWorldTransform().inverse() * b.dynamic->chassis().getWorldTransform() * frame_a;
    // A ring built lower than the jaw (the hand-bot's) is pulled up to it:
    // grippers that together hold the robot's weight lift it off its base.
    const double lift = b.spec.gripper.height - bodies[other].spec.ring.height;
    if (lift > 0) frame_b.getOrigin() -= btVector3(0, 0, lift);
    Grip g{id, other, b.turret_angle,
           std::make_unique<btGeneric6DofSpring2Constraint>(b.dynamic->chassis(), turret, frame_a, frame_b),
           std::make_unique<JointFeedback>()};
    g.joint->setLinearLowerLimit(btVector3(0, 0, 0));
    g.joint->setLinearUpperLimit(btVector3(0, 0, 0));
    g.joint->setJointFeedback(g.feedback.get());
    bullet.addConstraint(g.joint.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
    ignoreContacts(id, other, true);  // the jaw reaches inside the other's outline
    grips.push_back(std::move(g));
    driveTurret(*grips.back().joint, b);
  }

  void ignoreContacts(BodyId a, BodyId b, bool ignore) {
    chassisOf(bodies[a])->setIgnoreCollisionCheck(chassisOf(bodies[b]), ignore);
    chassisOf(bodies[b])->setIgnoreCollisionCheck(chassisOf(bodies[a]), ignore);
  }

  // The turret of a body whose ring a gripper closes on, made on the first grip.
  btRigidBody& holdRing(BodyId id) {
    Body& b = bodies[id];
    if (!b.held_ring) {
      auto ring = std::make_unique<HeldRing>();
      ring->base_angle = b.turret_angle;
      btRigidBody& chassis = *chassisOf(b);
      btRigidBody::btRigidBodyConstructionInfo info(kTurretMass, nullptr, &turret_shape,
                                                    btVector3(1, 1, 1) * kTurretInertia);
      info.m_startWorldTransform = chassis.getWorldTransform();
      ring->turret = std::make_unique<btRigidBody>(info);
      ring->turret->setActivationState(DISABLE_DEACTIVATION);
      ring->turret->setLinearVelocity(chassis.getLinearVelocity());
      ring->turret->setAngularVelocity(chassis.getAngularVelocity());
      bullet.addRigidBody(ring->turret.get(), 0, 0);  // touches nothing
      ring->hinge = std::make_unique<btGeneric6DofSpring2Constraint>(
          chassis, *ring->turret, btTransform::getIdentity(), btTransform::getIdentity());
      ring->hinge->setLinearLowerLimit(btVector3(0, 0, 0));
      ring->hinge->setLinearUpperLimit(btVector3(0, 0, 0));
      ring->hinge->setJointFeedback(&ring->feedback);
      bullet.addConstraint(ring->hinge.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
      b.held_ring = std::move(ring);
      driveTurret(*b.held_ring->hinge, b);
    }
    ++b.held_ring->grips;
    return *b.held_ring->turret;
  }

  // A joint about a turret's axis (angular z) as `b` drives its turret:
  // locked where it is, free, or turned at the commanded speed.
  static void driveTurret(btGeneric6DofSpring2Constraint& j, const Body& b) {
    j.setAngularLowerLimit(btVector3(0, 0, 0));
    j.setAngularUpperLimit(btVector3(0, 0, 0));
    j.enableMotor(5, false);
    if (b.turret_mode == TurretMode::locked) {
      j.calculateTransforms();
      const double angle = j.getAngle(2);
      j.setAngularLowerLimit(btVector3(0, 0, angle));
      j.setAngularUpperLimit(btVector3(0, 0, angle));
      return;
    }
    j.setAngularLowerLimit(btVector3(0, 0, 1));  // lower above upper: free
    j.setAngularUpperLimit(btVector3(0, 0, -1));
    if (b.turret_mode == TurretMode::speed) {
      j.enableMotor(5, true);
      j.setTargetVelocity(5, -std::clamp(b.turret_speed, -b.spec.gripper.turret_speed, b.spec.gripper.turret_speed));
      j.setMaxMotorForce(5, b.spec.gripper.turret_torque);
    }
  }

  // A flying body has spent what its battery lost; any other its
  // electronics' idle power and its motors' work at their efficiency.
  void spendEnergy(double dt) {
    for (Body& b : bodies) {
      if (b.removed) continue;
      if (b.flying) {
        b.energy = b.spec.flight.battery - b.flying->battery();
        continue;
      }
      const double work = b.dynamic ? b.dynamic->motorWork() : b.rigid ? b.rigid->motorWork() : 0;
      b.energy += b.spec.power.idle * dt + work / b.spec.power.motor_efficiency;
    }
  }

  void releaseAllOf(BodyId id) {
    for (std::size_t i = 0; i < grips.size();)
      if (grips[i].gripper == id || grips[i].held == id)
        release(i);
      else
        ++i;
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

BodyId World::addRobot(const BodySpec& spec, const Pose2& start) {
  auto& impl = *impl_;
  const auto id = static_cast<BodyId>(impl.bodies.size());
  Body body;
  body.spec = spec;
  body.pose = body.start = start;
  if (spec.flight.present) {
    const double ground = highestGroundNear(impl.definition.terrain, {start.x, start.y}, spec.radius);
    auto flying = std::make_unique<FlyingRobot>(impl.bullet, spec, start, ground, kDynamicGroup, kDynamicMask,
                                                static_cast<int>(id));
    body.flying = flying.get();
    body.rigid = std::move(flying);
    impl.has_dynamic = true;
  } else if (spec.climbing.present) {
    const double ground = highestGroundNear(impl.definition.terrain, {start.x, start.y}, spec.radius);
    auto climbing = std::make_unique<ClimbingRobot>(impl.bullet, spec, start, ground, kDynamicGroup,
                                                    kDynamicMask, static_cast<int>(id));
    body.climbing = climbing.get();
    body.rigid = std::move(climbing);
    impl.has_dynamic = true;
  } else if (spec.level_of_detail == LevelOfDetail::dynamic) {
    const double ground = highestGroundNear(impl.definition.terrain, {start.x, start.y}, spec.radius);
    body.dynamic = std::make_unique<DynamicWheeledRobot>(impl.bullet, spec, start, ground, kDynamicGroup,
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
  if (impl.bodies.back().kinematic()) impl.syncKinematic(impl.bodies.back());
  return id;
}

void World::emptyBattery(BodyId id) {
  if (FlyingRobot* flying = impl_->bodies.at(id).flying) flying->emptyBattery();
}

void World::push(BodyId id, const Vec3& impulse) {
  Body& b = impl_->bodies.at(id);
  btRigidBody* body = b.dynamic ? &b.dynamic->chassis() : b.rigid ? &b.rigid->body() : nullptr;
  if (!body) return;
  body->activate(true);
  body->applyCentralImpulse(toBullet(impulse));
}

void World::removeBody(BodyId id) {
  auto& impl = *impl_;
  Body& b = impl.bodies.at(id);
  if (b.removed) return;
  impl.releaseAllOf(id);
  b.pose = pose(id);
  if (b.object) impl.bullet.removeCollisionObject(b.object.get());
  b.object.reset();
  b.dynamic.reset();  // removes itself from `bullet`
  b.rigid.reset();    // so does this
  b.flying = nullptr;
  b.climbing = nullptr;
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
  impl_->spendEnergy(dt);
  impl_->refreshQueries();
  ++impl_->steps;
}

std::vector<MotionFault> World::motionFaults() const {
  auto& impl = *impl_;
  std::vector<std::optional<std::string>> causes(impl.bodies.size());
  for (BodyId id = 0; id < impl.bodies.size(); ++id) {
    const Body& b = impl.bodies[id];
    if (b.dynamic) causes[id] = bodyFault(b.dynamic->chassis(), "its body");
    if (b.rigid) causes[id] = bodyFault(b.rigid->body(), "its body");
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
  const Body& b = impl_->bodies.at(id);
  if (!b.dynamic && !b.rigid) return b.pose;
  const Vec3 p = Impl::livePosition(b);
  return {p.x(), p.y(), yawOf(orientation(id))};
}

Vec3 World::position(BodyId id) const { return Impl::livePosition(impl_->bodies.at(id)); }

Eigen::Quaterniond World::orientation(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  if (b.dynamic) return b.dynamic->orientation();
  if (b.rigid) return b.rigid->orientation();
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
  assert(out.size() == directions.size());
  const auto& impl = *impl_;
  const Pose2 p = pose(from);
  const Vec2 c(p.x, p.y);
  const double z = position(from).z() + height;  // the rays' height above the floor
  const double rim = impl.bodies[from].spec.radius;
  const double reach = rim + max_range;
  auto& near = impl.scratch;
  near.clear();
  for (BodyId other : candidates) {
    const Body& o = impl.bodies[other];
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
    const Vec3 centre = obstaclePosition(index);
    const double bound = impl.obstacle_reach[index], touch = reach + bound;
    if (std::abs(centre.z() - z) <= bound && (centre.head<2>() - c).squaredNorm() <= touch * touch)
      obstacles.push_back(index);
  }
  if (near.empty() && walls.empty() && obstacles.empty()) {  // in the open: the usual case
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
    for (std::size_t index : obstacles) {
      const Crossing crossing = impl.crossObstacle(index, {origin.x(), origin.y(), z}, {dir.x(), dir.y(), 0});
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
    const double bound = impl.obstacle_reach[index];
    if ((a + t * along - centre).squaredNorm() > bound * bound) continue;  // far from the segment
    const Crossing crossing = impl.crossObstacle(index, a, along);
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

void World::setGripper(BodyId id, bool closed) {
  auto& impl = *impl_;
  Body& b = impl.bodies.at(id);
  if (!b.dynamic || !b.spec.gripper.present || closed == b.gripper_closed) return;
  b.gripper_closed = closed;
  if (!closed) {
    if (const auto* g = impl.gripOf(id)) {
      b.turret_angle = impl.turretAngle(id);
      impl.release(static_cast<std::size_t>(g - impl.grips.data()));
    }
    return;
  }
  if (const auto other = impl.ringAtJaw(id)) impl.grip(id, *other);
}

void World::setTurret(BodyId id, TurretMode mode, double speed) {
  auto& impl = *impl_;
  Body& b = impl.bodies.at(id);
  if (!b.dynamic || !b.spec.gripper.present) return;
  if (mode == b.turret_mode && speed == b.turret_speed) return;
  b.turret_mode = mode;
  b.turret_speed = std::isfinite(speed) ? speed : 0.0;
  for (auto& g : impl.grips)
    if (g.gripper == id) impl.driveTurret(*g.joint, b);
  if (b.held_ring) impl.driveTurret(*b.held_ring->hinge, b);
}

GripperState World::gripper(BodyId id) const {
  const auto& impl = *impl_;
  const Body& b = impl.bodies.at(id);
  GripperState state;
  state.closed = b.gripper_closed;
  state.broke = b.grip_broke;
  const auto* g = impl.gripOf(id);
  state.gripping = g != nullptr;
  state.turret_angle = impl.turretAngle(id);
  state.turret_angle = std::remainder(state.turret_angle, 2 * M_PI);
  for (const auto& grip : impl.grips) state.gripped_by += grip.held == id;
  return state;
}

DriveForces World::driveForces(BodyId id) const { return impl_->bodies.at(id).forces; }

std::optional<BodyId> World::grippedBody(BodyId id) const {
  const auto* g = impl_->gripOf(id);
  return g ? std::optional<BodyId>(g->held) : std::nullopt;
}

void World::setFlightTarget(BodyId id, const FlightTarget& target) {
  Body& b = impl_->bodies.at(id);
  if (!b.flying) return;
  const bool finite = target.position.allFinite() && target.velocity.allFinite() && std::isfinite(target.yaw);
  b.flying->setTarget(finite ? target : FlightTarget{});  // a controller's NaN stops the rotors, not the world
}

void World::setMagnet(BodyId id, bool on) {
  Body& b = impl_->bodies.at(id);
  if (b.flying) b.flying->setMagnet(on);
}

FlightState World::flight(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  if (!b.flying) return {};
  const Vec3 p = b.flying->position();
  return {b.flying->velocity(), p.z() - groundHeight({p.x(), p.y()}), b.flying->attached(), b.flying->battery(),
          b.flying->thrust()};
}

void World::setRope(BodyId id, const RopeCommand& command) {
  Body& b = impl_->bodies.at(id);
  if (!b.climbing) return;
  RopeCommand safe = command;
  // A controller's NaN holds the rope where it is rather than breaking the world.
  if (std::isnan(safe.length)) safe.length = b.climbing->rope().length;
  if (!std::isfinite(safe.fans)) safe.fans = 0;
  b.climbing->command(safe);
}

RopeState World::rope(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  return b.climbing ? b.climbing->rope() : RopeState{};
}

void World::setArms(BodyId id, const ArmsCommand& command) {
  Body& b = impl_->bodies.at(id);
  if (!b.climbing || !b.climbing->arms()) return;
  ArmsCommand safe = command;
  // A controller's NaN holds a joint still rather than breaking the world.
  bool finite = std::isfinite(safe.nose);
  for (const ArmCommand& arm : safe.arms) finite = finite && std::isfinite(arm.reach) && std::isfinite(arm.hand);
  if (!finite) {
    const ArmsState now = b.climbing->arms()->state();
    if (!std::isfinite(safe.nose)) safe.nose = now.nose;
    for (int k = 0; k < 2; ++k) {
      if (!std::isfinite(safe.arms[k].reach)) safe.arms[k].reach = now.arms[k].reach;
      if (!std::isfinite(safe.arms[k].hand)) safe.arms[k].hand = now.arms[k].hand;
    }
  }
  b.climbing->arms()->command(safe);
}

ArmsState World::arms(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  return b.climbing && b.climbing->arms() ? b.climbing->arms()->state() : ArmsState{};
}

std::optional<std::size_t> World::heldObstacle(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  if (!b.climbing || !b.climbing->arms()) return std::nullopt;
  for (int k = 0; k < 2; ++k)
    if (const btRigidBody* held = b.climbing->arms()->held(k))
      for (std::size_t index = 0; index < impl_->obstacles.size(); ++index)
        if (impl_->obstacles[index].get() == held) return index;
  return std::nullopt;
}

Vec3 World::handPosition(BodyId id, int k) const {
  const Body& b = impl_->bodies.at(id);
  if (!b.climbing || !b.climbing->arms()) return position(id);
  return fromBullet(b.climbing->arms()->hand(k).getWorldTransform().getOrigin());
}

Eigen::Quaterniond World::handOrientation(BodyId id, int k) const {
  const Body& b = impl_->bodies.at(id);
  if (!b.climbing || !b.climbing->arms()) return orientation(id);
  return fromBullet(b.climbing->arms()->hand(k).getWorldTransform().getRotation());
}

std::size_t World::movingLinkCount(BodyId id) const {
  const Body& b = impl_->bodies.at(id);
  return b.climbing && b.climbing->arms() ? 3 : 0;  // the nose and two hands
}

LinkPose World::movingLink(BodyId id, std::size_t k) const {
  const HandBotArms& arms = *impl_->bodies.at(id).climbing->arms();
  const btTransform& t =
      (k == 0 ? arms.nose() : arms.hand(static_cast<int>(k) - 1)).getWorldTransform();
  return {fromBullet(t.getOrigin()), fromBullet(t.getRotation())};
}

const Pose2& World::startPose(BodyId id) const { return impl_->bodies.at(id).start; }

double World::groundHeight(const Vec2& p) const { return world::groundHeight(impl_->definition.terrain, p); }

Vec3 World::obstaclePosition(std::size_t index) const {
  return fromBullet(impl_->obstacles.at(index)->getWorldTransform().getOrigin());
}

Eigen::Quaterniond World::obstacleOrientation(std::size_t index) const {
  return fromBullet(impl_->obstacles.at(index)->getWorldTransform().getRotation());
}

ObstacleRole World::obstacleRole(std::size_t index) const { return impl_->obstacle_roles.at(index); }

}  // namespace swarmsim::world
