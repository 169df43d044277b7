// The world's sensing queries against known geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "world/world.h"
#include "world_test_support.h"

namespace swarmsim::world {
namespace {

using testing::sbotBody;
using testing::squareArena;

TEST(Queries, RimRaysMeasureTheDistanceToAWall) {
  World world(squareArena(2));
  const BodyId robot = world.addRobot(sbotBody(), {1.9, 1, 0});
  const Vec2 directions[] = {{1, 0}, {0, 1}, {-1, 0}};  // front, left, back
  double out[3];
  world.rimRayDistances(robot, 0.05, directions, 0.15, {}, out);
  EXPECT_NEAR(out[0], 2 - 1.9 - 0.058, 1e-12);  // wall ahead
  EXPECT_EQ(out[1], 0.15);                       // nothing within range
  EXPECT_EQ(out[2], 0.15);
}

TEST(Queries, RimRaysSeeOtherRobotsButNotAboveThem) {
  World world(squareArena(2));
  const BodyId robot = world.addRobot(sbotBody(), {1, 1, M_PI / 2});
  const BodyId other = world.addRobot(sbotBody(), {1, 1.2, 0});
  const Vec2 front[] = {{1, 0}};
  const BodyId candidates[] = {robot, other};  // the ray's own body is skipped
  double out[1];
  world.rimRayDistances(robot, 0.05, front, 0.15, candidates, out);
  EXPECT_NEAR(out[0], 0.2 - 2 * 0.058, 1e-12);
  world.rimRayDistances(robot, 0.15, front, 0.15, candidates, out);  // above the 0.1 m body
  EXPECT_EQ(out[0], 0.15);
}

TEST(Queries, RimRaysStopAtObstaclesAtTheirHeight) {
  WorldDefinition d = squareArena(4);
  ObstacleDefinition box;
  box.name = "box";
  box.size = {0.2, 0.4, 0.3};
  box.position = {2.5, 2};
  box.mass = 0;
  ObstacleDefinition drum = box;
  drum.name = "drum";
  drum.cylinder = true;
  drum.size = {0.2, 0.2, 0.3};
  drum.position = {2, 2.6};
  d.obstacles = {box, drum};
  World world(d);
  const BodyId robot = world.addRobot(sbotBody(), {2, 2, 0});
  const Vec2 directions[] = {{1, 0}, {0, 1}, {-1, 0}};  // the box ahead, the drum left, nothing behind
  double out[3];
  world.rimRayDistances(robot, 0.05, directions, 1, {}, out);
  EXPECT_NEAR(out[0], 0.4 - 0.058, 1e-12);
  EXPECT_NEAR(out[1], 0.5 - 0.058, 1e-12);
  EXPECT_EQ(out[2], 1);
  world.rimRayDistances(robot, 0.35, directions, 1, {}, out);  // above both
  EXPECT_EQ(out[0], 1);
  EXPECT_EQ(out[1], 1);
}

TEST(Queries, LineOfSightIn3DPassesOverLowWallsAndNotThroughShelves) {
  WorldDefinition d;
  d.arena.outline = Polygon{{{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 2}, {0, 2}}};  // an L, walls 0.2 m
  ShelfDefinition shelf;
  shelf.name = "shelf";
  shelf.position = {3, 1};
  shelf.width = 0.8;
  shelf.depth = 0.4;
  shelf.boards = {0.5};
  addShelf(d, shelf);
  World world(d);
  EXPECT_FALSE(world.inLineOfSight(Vec3(1, 1, 0.1), Vec3(3, 3.5, 0.1)));  // around the inner corner
  EXPECT_TRUE(world.inLineOfSight(Vec3(1.5, 1.5, 1.6), Vec3(3, 3.5, 0.1)));  // over the wall, 1.1 m up
  EXPECT_FALSE(world.inLineOfSight(Vec3(3, 1, 2), Vec3(3, 1, 0.1)));  // through the board
  EXPECT_TRUE(world.inLineOfSight(Vec3(3, 1, 2), Vec3(3, 1, 0.5)));   // to a point on its top
  EXPECT_TRUE(world.inLineOfSight(Vec3(3, 1, 0.1), Vec3(3.2, 1.1, 0.3)));  // under it
  EXPECT_EQ(world.obstacleRole(0), ObstacleRole::board);
  EXPECT_EQ(world.obstacleRole(1), ObstacleRole::post);
}

TEST(Queries, BodiesNearFindsTheNeighboursAndExcludesTheAsker) {
  World world(squareArena(4));
  const BodyId a = world.addRobot(sbotBody(), {1, 1, 0});
  const BodyId b = world.addRobot(sbotBody(), {1.5, 1, 0});
  world.addRobot(sbotBody(), {3, 3, 0});
  const BodyId d = world.addRobot(sbotBody(), {1, 1.3, 0});
  std::vector<BodyId> near;
  world.bodiesNear({1, 1}, 0.6, a, near);
  std::sort(near.begin(), near.end());
  EXPECT_EQ(near, (std::vector<BodyId>{b, d}));
}

TEST(Queries, WallsBlockLineOfSight) {
  WorldDefinition d;
  d.arena.outline = Polygon{{{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}};  // an L
  World world(d);
  EXPECT_FALSE(world.wallsBlock({0.5, 0.5}, {1.5, 0.5}));
  EXPECT_FALSE(world.wallsBlock({1.5, 0.5}, {1.5, 1.5}));
  EXPECT_TRUE(world.wallsBlock({0.5, 0.8}, {1.5, 1.5}));  // around the inner corner
}

TEST(Queries, LineOfSightBetweenBodiesInConvexAndConcaveArenas) {
  World box(squareArena(2));
  const BodyId a = box.addRobot(sbotBody(), {0.2, 0.2, 0});
  const BodyId b = box.addRobot(sbotBody(), {1.8, 1.8, 0});
  EXPECT_TRUE(box.inLineOfSight(a, b));
  WorldDefinition d;
  d.arena.outline = Polygon{{{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}};  // an L
  World l(d);
  const BodyId c = l.addRobot(sbotBody(), {0.5, 0.8, 0});
  const BodyId e = l.addRobot(sbotBody(), {1.5, 1.5, 0});
  const BodyId f = l.addRobot(sbotBody(), {1.5, 0.5, 0});
  EXPECT_FALSE(l.inLineOfSight(c, e));
  EXPECT_TRUE(l.inLineOfSight(c, f));
  EXPECT_TRUE(l.inLineOfSight(f, e));
}

TEST(Queries, GroundReadsTheTopmostZoneOrTheFloor) {
  WorldDefinition d = squareArena(2);
  d.zones.push_back({"source", ZoneRole::source, 0.0, Polygon::rectangle({0, 0}, {0.5, 2}), {}, ""});
  d.zones.push_back({"spot", ZoneRole::plain, 0.7, Polygon::rectangle({0.4, 0}, {0.6, 2}), {}, ""});
  World world(d);
  EXPECT_EQ(world.groundAt({0.2, 1}), 0.0);
  EXPECT_EQ(world.groundAt({0.45, 1}), 0.7);
  EXPECT_EQ(world.groundAt({1.5, 1}), 1.0);
  EXPECT_EQ(world.zoneAt({0.2, 1})->name, "source");
  EXPECT_EQ(world.zoneAt({1.5, 1}), nullptr);
}

TEST(Queries, ARayStartingInsideABodyOrPastAWallReadsContact) {
  World world(squareArena(2));
  const BodyId robot = world.addRobot(sbotBody(), {1, 1, 0});
  const BodyId touching = world.addRobot(sbotBody(), {1 + 2 * 0.058 - 1e-5, 1, 0});
  const Vec2 front[] = {{1, 0}}, back[] = {{-1, 0}};
  const BodyId candidates[] = {touching};
  double out[1];
  world.rimRayDistances(robot, 0.05, front, 0.15, candidates, out);
  EXPECT_EQ(out[0], 0);
  World walled(squareArena(2));
  const BodyId pressed = walled.addRobot(sbotBody(), {0.058 - 5e-4, 1, 0});
  walled.rimRayDistances(pressed, 0.05, back, 0.15, {}, out);
  EXPECT_EQ(out[0], 0);
}

TEST(Queries, AHugeArenaStillAnswersNeighbourQueries) {
  World world(squareArena(1e6));
  const BodyId a = world.addRobot(sbotBody(), {5e5, 5e5, 0});
  const BodyId b = world.addRobot(sbotBody(), {5e5 + 0.2, 5e5, 0});
  std::vector<BodyId> near;
  world.bodiesNear({5e5, 5e5}, 0.3, a, near);
  EXPECT_EQ(near, std::vector<BodyId>{b});
}

TEST(Queries, AnEmptyWorldAnswersQueries) {
  World world(squareArena(2));
  EXPECT_TRUE(world.isFree({1, 1}, 0.058));
  EXPECT_TRUE(world.centres().empty());
}

TEST(Queries, FreePlacesAreInsideClearOfWallsAndBodies) {
  World world(squareArena(2));
  world.addRobot(sbotBody(), {1, 1, 0});
  EXPECT_TRUE(world.isFree({1.5, 1.5}, 0.058));
  EXPECT_FALSE(world.isFree({1.1, 1}, 0.058));   // overlaps the robot
  EXPECT_FALSE(world.isFree({0.03, 1}, 0.058));  // in the wall
  EXPECT_FALSE(world.isFree({3, 1}, 0.058));     // outside
}

}  // namespace
}  // namespace swarmsim::world
