// The hand-bot's nose and hand cameras against positions worked out by hand:
// the shipped hand-bot stands at (1, 1) facing +x; its nose lens is at the
// upper body's front, (1.07, 1, 0.27), its hands' palms at x 1.23, y 1.1
// (left) and 0.9 (right), z 0.27, with the arms drawn in; each image's half
// field of view is 0.5 rad, tan 0.5463.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "robots/device.h"
#include "robots/model_loader.h"
#include "world/world_test_support.h"

namespace swarmsim::robots {
namespace {

constexpr double kTanHalfField = 0.54630;

world::ObstacleDefinition cube(world::Vec2 at, double elevation, world::Vec3 colour) {
  world::ObstacleDefinition cube;
  cube.name = "cube";
  cube.size = {0.06, 0.06, 0.06};
  cube.position = at;
  cube.elevation = elevation;
  cube.mass = 0;  // fixed where it is put
  cube.colour = colour;
  return cube;
}

struct Scene {
  world::World world;
  world::BodyId handbot;
  std::vector<Signals> signals;
  RandomStream random{5};
  std::vector<std::unique_ptr<Sensor>> cameras;  // nose, left hand, right hand

  explicit Scene(world::WorldDefinition d) : world(arena(std::move(d))) {
    const auto model = loadRobotModel(SWARMSIM_SOURCE_DIR "/models/urdf/handbot.urdf",
                                      builtinDevices());
    EXPECT_TRUE(model.ok()) << formatAll(model.errors());
    world::BodySpec spec = model->body;
    spec.level_of_detail = world::LevelOfDetail::dynamic;
    handbot = world.addRobot(spec, {1, 1, 0});
    signals.emplace_back();
    for (const auto& d : model->sensors)
      if (d.type == "arm_camera")
        cameras.push_back(builtinDevices().sensors.find(d.type)->create(d.params));
    EXPECT_EQ(cameras.size(), 3u);
    settle(1);
  }

  static world::WorldDefinition arena(world::WorldDefinition d) {
    d.arena.outline = world::Polygon::rectangle({0, 0}, {4, 4});
    return d;
  }

  void settle(double seconds) {
    for (double t = 0; t < seconds; t += world.definition().physics.control_step) world.step();
  }

  std::vector<ViewBlob> see(int camera) {
    ReadingBuffers out;
    const world::Pose2 p = world.pose(handbot);
    world.bodiesNear({p.x, p.y}, 3, handbot, out.nearby);
    const SensingContext context{world, handbot, p, {std::cos(p.yaw), std::sin(p.yaw)},
                                 signals, out.nearby, random, 0, nullptr};
    cameras[static_cast<std::size_t>(camera)]->read(context, out);
    return camera == 0 ? out.nose_camera : out.hand_cameras[static_cast<std::size_t>(camera - 1)];
  }
};

constexpr int kNose = 0, kLeftHand = 1, kRightHand = 2;
const world::Vec3 kRed{0.9, 0.1, 0.1};

// A red cube 0.6 m ahead, 0.2 m to the right, at the nose's height.
world::WorldDefinition redCubeAhead() {
  world::WorldDefinition d;
  d.obstacles.push_back(cube({1.6, 0.8}, 0.24, kRed));
  return d;
}

TEST(ArmCamera, TheNoseSeesAnObjectAheadWhereItIs) {
  Scene scene(redCubeAhead());
  const auto seen = scene.see(kNose);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].kind, SeenKind::object);
  EXPECT_EQ(seen[0].colour, (Colour{230, 26, 26}));
  // Ray (0.53, -0.2, 0): to the right, level.
  EXPECT_NEAR(seen[0].x, 0.2 / 0.53 / kTanHalfField, 0.03);
  EXPECT_NEAR(seen[0].y, 0, 0.03);
  // 6 cm at 0.567 m: 2 asin(0.03 / 0.567) over the 1 rad image.
  EXPECT_NEAR(seen[0].size, 0.106, 0.006);
}

TEST(ArmCamera, EachHandSeesFromItsPalmAndTurnsWithTheHand) {
  Scene scene(redCubeAhead());
  // The left palm's ray (0.37, -0.3, 0) is outside its field of view.
  EXPECT_TRUE(scene.see(kLeftHand).empty());
  const auto level = scene.see(kRightHand);
  ASSERT_EQ(level.size(), 1u);
  EXPECT_NEAR(level[0].x, 0.1 / 0.37 / kTanHalfField, 0.04);
  EXPECT_NEAR(level[0].y, 0, 0.03);
  // The right hand turned a quarter turn about the arm (right-handed): its
  // up is the robot's right, so the cube shows at the image's top.
  world::ArmsCommand turned;
  turned.arms[1].hand = M_PI / 2;
  scene.world.part<world::ArmsControl>(scene.handbot)->command(turned);
  scene.settle(1.5);
  const auto quarter = scene.see(kRightHand);
  ASSERT_EQ(quarter.size(), 1u);
  EXPECT_NEAR(quarter[0].x, 0, 0.04);
  EXPECT_NEAR(quarter[0].y, 0.1 / 0.37 / kTanHalfField, 0.04);
}

TEST(ArmCamera, CloserLooksBiggerAndBeyondRangeIsNotSeen) {
  world::WorldDefinition d;
  d.obstacles.push_back(cube({1.57, 1}, 0.24, kRed));  // 0.5 m from the nose
  d.obstacles.push_back(cube({2.07, 1.1}, 0.24, kRed));  // 1.0 m
  d.obstacles.push_back(cube({2.67, 1}, 0.24, kRed));  // 1.6 m: beyond the 1.5 m
  Scene scene(d);
  const auto seen = scene.see(kNose);
  ASSERT_EQ(seen.size(), 2u);
  const ViewBlob& near = seen[0].size > seen[1].size ? seen[0] : seen[1];
  const ViewBlob& far = seen[0].size > seen[1].size ? seen[1] : seen[0];
  EXPECT_NEAR(near.size / far.size, 2.0, 0.1);
  EXPECT_LT(far.x, 0);  // the farther one is 0.1 m to the left
}

TEST(ArmCamera, AFixedObstacleHidesWhatIsBehindIt) {
  world::WorldDefinition d = redCubeAhead();
  world::ObstacleDefinition screen;
  screen.name = "screen";
  screen.size = {0.02, 0.6, 0.6};
  screen.position = {1.4, 1};
  screen.mass = 0;
  d.obstacles.push_back(screen);
  Scene scene(d);
  const auto seen = scene.see(kNose);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].colour, (Colour{153, 153, 153}));  // only the grey screen
}

TEST(ArmCamera, SeesAShelfBoardAtItsNearestPointAndALitRobot) {
  world::WorldDefinition d;
  world::ShelfDefinition shelf;
  shelf.name = "shelf";
  shelf.position = {1.75, 1};
  shelf.yaw = M_PI;  // its front, facing -x, at x 1.6
  shelf.boards = {0.3};
  world::addShelf(d, shelf);
  Scene scene(d);
  const world::BodyId footbot = scene.world.addRobot(world::testing::sbotBody(), {2.3, 0.7, 0});
  scene.signals.emplace_back().leds = colours::green;
  const auto seen = scene.see(kNose);
  // The robot, the board and, under the board, the two back posts; the
  // front posts are out of view.
  ASSERT_EQ(seen.size(), 4u);
  std::vector<ViewBlob> posts;
  const ViewBlob* robot = nullptr;
  const ViewBlob* board = nullptr;
  for (const ViewBlob& blob : seen) {
    if (blob.kind == SeenKind::robot) robot = &blob;
    else if (std::abs(blob.x) < 0.5) board = &blob;
    else posts.push_back(blob);
  }
  ASSERT_TRUE(robot && board);
  ASSERT_EQ(posts.size(), 2u);
  for (const ViewBlob& post : posts) {
    EXPECT_EQ(post.kind, SeenKind::shelf);
    // Their inner edges 0.37 m across, their front faces 0.8 m ahead.
    EXPECT_NEAR(std::abs(post.x), 0.37 / 0.8 / kTanHalfField, 0.02);
  }
  EXPECT_EQ(robot->colour, colours::green);
  const double half_height = scene.world.spec(footbot).height / 2;
  // Beyond the shelf, under its board, between its posts: ray (1.23, -0.3, ...).
  EXPECT_NEAR(robot->x, 0.3 / 1.23 / kTanHalfField, 0.03);
  EXPECT_NEAR(robot->y, (half_height - 0.27) / 1.23 / kTanHalfField, 0.03);
  // The board's bottom at 0.28, its front at x 1.6: just above the axis.
  EXPECT_EQ(board->kind, SeenKind::shelf);
  EXPECT_NEAR(board->x, 0, 0.02);
  EXPECT_NEAR(board->y, 0.01 / 0.53 / kTanHalfField, 0.02);
}

}  // namespace
}  // namespace swarmsim::robots
