// The eye-bot's cameras, 3D range and bearing and distance scanner against
// geometry worked out by hand, with eye-bots hovering where they were sent.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>

#include "sensor_bench.h"

namespace swarmsim::robots {
namespace {

using testing::Bench;
using testing::makeActuator;
using testing::makeSensor;
using world::BodyId;
using world::Vec3;
using world::testing::eyeBot;
using world::testing::flyTo;
using world::testing::squareArena;
using world::testing::stepFor;

constexpr double kLens = 0.02;         // m, the downward camera above the eye-bot's bottom
constexpr double kFootBotTop = 0.147;  // m
constexpr double kHover = 15;          // s: long enough to climb 2.2 m and settle within 0.1 mm

// The study foot-bot's body, on the floor.
world::BodySpec footBot() {
  world::BodySpec s = world::testing::footBot();
  s.level_of_detail = world::LevelOfDetail::kinematic;
  return s;
}

std::unique_ptr<Sensor> downwardCamera() {
  return makeSensor("downward_camera",
                    {{"range", "3"}, {"field_of_view", "3.141592653589793"}, {"height", "0.02"}});
}

const ImageBlob* find(const ReadingBuffers& r, SeenKind kind) {
  const auto it = std::find_if(r.downward_camera.begin(), r.downward_camera.end(),
                               [&](const ImageBlob& b) { return b.kind == kind; });
  return it == r.downward_camera.end() ? nullptr : &*it;
}

TEST(DownwardCamera, SeesALitRobotBelowWhereTheFishEyePutsIt) {
  Bench bench(squareArena(6));
  const BodyId eye = bench.add(eyeBot(), {3, 3, 0});
  const BodyId lit = bench.add(footBot(), {3.6, 2.2, 1.0});  // 0.6 m ahead and 0.8 m right
  bench.add(footBot(), {2.5, 3.5, 0});                       // unlit: not seen
  bench.signals[lit].leds = colours::red;
  bench.world.part<world::FlightControl>(eye)->setTarget(flyTo({3, 3, 2}));
  stepFor(bench.world, kHover);
  const auto camera = downwardCamera();
  auto r = bench.read(*camera, eye);
  ASSERT_EQ(r.downward_camera.size(), 1u);
  const ImageBlob blob = r.downward_camera[0];  // a copy: r is read again below
  EXPECT_EQ(blob.kind, SeenKind::robot);
  EXPECT_EQ(blob.colour, colours::red);
  // Its top is `below` under the lens and 1 m out: that far off the axis,
  // over the 90 degrees to the image's rim, along (right, front) = (0.8, 0.6).
  const double below = 2 + kLens - kFootBotTop;
  const double off_axis = std::atan2(1.0, below);
  const double radius = off_axis / (M_PI / 2);
  EXPECT_NEAR(blob.x, radius * 0.8, 1e-3);
  EXPECT_NEAR(blob.y, radius * 0.6, 1e-3);
  // The robot's estimate takes the top for the floor: 2.02 / below too far.
  EXPECT_NEAR(blob.forward, 0.6 * (2 + kLens) / below, 2e-3);
  EXPECT_NEAR(blob.left, -0.8 * (2 + kLens) / below, 2e-3);

  // Panned towards it and tilted by its angle, the camera has it in the middle.
  bench.signals[eye].camera_pan = std::atan2(-0.8, 0.6);
  bench.signals[eye].camera_tilt = off_axis;
  r = bench.read(*camera, eye);
  ASSERT_EQ(r.downward_camera.size(), 1u);
  EXPECT_NEAR(r.downward_camera[0].x, 0, 1e-3);
  EXPECT_NEAR(r.downward_camera[0].y, 0, 1e-3);
  EXPECT_NEAR(r.downward_camera[0].forward, blob.forward, 1e-9);  // the estimate does not move
  ASSERT_TRUE(r.camera_pan_tilt);
  EXPECT_EQ(r.camera_pan_tilt->pan, std::atan2(-0.8, 0.6));
  EXPECT_EQ(r.camera_pan_tilt->tilt, off_axis);
}

TEST(DownwardCamera, AShelfBoardHidesTheRobotUnderItAndShowsWhatIsOnIt) {
  world::WorldDefinition d = squareArena(6);
  world::ShelfDefinition shelf;
  shelf.name = "shelf";
  shelf.position = {2.2, 3.8};  // behind the eye-bot and to its left
  shelf.width = 0.8;
  shelf.depth = 0.6;
  shelf.boards = {0.5};
  world::addShelf(d, shelf);
  world::ObstacleDefinition book;
  book.name = "book";
  book.size = {0.1, 0.1, 0.2};
  book.position = {2.3, 3.9};
  book.elevation = 0.5;  // on the board
  book.mass = 0.2;
  book.colour = Vec3(0.8, 0.1, 0.1);
  d.obstacles.push_back(book);
  Bench bench(d);
  const BodyId eye = bench.add(eyeBot(), {3, 3, 0});
  const BodyId under = bench.add(footBot(), {2.2, 3.8, 0});
  bench.signals[under].leds = colours::blue;
  bench.world.part<world::FlightControl>(eye)->setTarget(flyTo({3, 3, 2}));
  stepFor(bench.world, kHover);
  const auto r = bench.read(*downwardCamera(), eye);
  EXPECT_EQ(find(r, SeenKind::robot), nullptr);  // the line to its top crosses the board
  ASSERT_EQ(r.downward_camera.size(), 2u);       // the board and the book; posts are not blobs
  const ImageBlob* board = find(r, SeenKind::shelf);
  const ImageBlob* object = find(r, SeenKind::object);
  ASSERT_TRUE(board && object);
  EXPECT_EQ(board->colour, (Colour{140, 97, 56}));  // the default wood, 0.55 0.38 0.22
  EXPECT_EQ(object->colour, (Colour{204, 26, 26}));
  EXPECT_LT(board->x, 0);  // to the left, behind
  EXPECT_LT(board->y, 0);
}

TEST(UpwardCamera, SeesAnEyeBotAboveAndNotOneBelow) {
  Bench bench(squareArena(6));
  const BodyId me = bench.add(eyeBot(), {3, 3, 0});
  const BodyId above = bench.add(eyeBot(), {3.6, 3, 0});
  const BodyId below = bench.add(eyeBot(), {2.3, 3, 0});  // stays on the floor
  bench.signals[above].leds = colours::green;
  bench.signals[below].leds = colours::blue;
  bench.world.part<world::FlightControl>(me)->setTarget(flyTo({3, 3, 1}));
  bench.world.part<world::FlightControl>(above)->setTarget(flyTo({3.6, 3, 2.2}));
  stepFor(bench.world, kHover);
  const auto camera = makeSensor("upward_camera", {{"range", "3"}});
  const auto r = bench.read(*camera, me);
  ASSERT_EQ(r.upward_camera.size(), 1u);
  EXPECT_EQ(r.upward_camera[0].colour, colours::green);
  EXPECT_NEAR(r.upward_camera[0].bearing, 0, 1e-3);
  // From the lens on my top (1.566 m) to its bottom, 0.6 m ahead at 2.2 m.
  EXPECT_NEAR(r.upward_camera[0].elevation, std::atan2(2.2 - 1.566, 0.6), 1e-3);
  EXPECT_TRUE(bench.read(*camera, above).upward_camera.empty());  // nothing is above it
}

TEST(RangeAndBearing, ReachesAnEyeBotIn3DOverAWallThatBlocksTheGround) {
  world::WorldDefinition d;
  d.arena.outline = world::Polygon{{{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 2}, {0, 2}}};  // an L
  Bench bench(d);
  const BodyId eye = bench.add(eyeBot(), {1.5, 1.5, 0});
  const BodyId near = bench.add(footBot(), {1, 1, 0});
  const BodyId far = bench.add(footBot(), {3, 3.5, 0});  // around the inner corner from `near`
  const auto emitter = makeActuator("range_and_bearing", {{"height", "0.1"}});
  for (BodyId b : {eye, near, far}) {
    Commands c;
    c.send_message = true;
    c.message[0] = static_cast<std::uint8_t>(40 + b);
    bench.apply(*emitter, b, c);
  }
  bench.world.part<world::FlightControl>(eye)->setTarget(flyTo({1.5, 1.5, 1.5}));
  stepFor(bench.world, kHover);
  const auto receiver = makeSensor("range_and_bearing", {{"range", "3"}, {"height", "0.1"}});
  const auto from = [&](const ReadingBuffers& r, BodyId b) -> const RangeAndBearingPacket* {
    for (const auto& packet : r.range_and_bearing)
      if (packet.data[0] == 40 + b) return &packet;
    return nullptr;
  };

  // The eye-bot's receiver, 1.6 m up, hears both foot-bots' emitters at 0.1 m:
  // the far one over the wall, which the line crosses 1.1 m up.
  const auto up = bench.read(*receiver, eye);
  ASSERT_EQ(up.range_and_bearing.size(), 2u);
  const auto* packet = from(up, near);
  ASSERT_NE(packet, nullptr);
  EXPECT_NEAR(packet->range, std::sqrt(0.5 * 0.5 * 2 + 1.5 * 1.5), 1e-3);
  EXPECT_NEAR(packet->bearing, -3 * M_PI / 4, 1e-3);
  EXPECT_NEAR(packet->elevation, -std::atan2(1.5, std::sqrt(0.5)), 1e-3);
  EXPECT_NE(from(up, far), nullptr);

  // On the ground the wall blocks; the eye-bot is heard above.
  const auto down = bench.read(*receiver, near);
  ASSERT_EQ(down.range_and_bearing.size(), 1u);
  packet = from(down, eye);
  ASSERT_NE(packet, nullptr);
  EXPECT_NEAR(packet->bearing, M_PI / 4, 1e-3);
  EXPECT_NEAR(packet->elevation, std::atan2(1.5, std::sqrt(0.5)), 1e-3);
}

TEST(DistanceScanner, ReadsTheDistanceToTheWallsWithinTheNoise) {
  Bench bench(squareArena(2));
  bench.noise = 0.1;
  const BodyId robot = bench.add(0.6, 1, 0);
  // A turn a step or faster: every angle every step.
  const auto scanner =
      makeSensor("distance_scanner",
                 {{"count", "4"}, {"range", "1.2"}, {"height", "0.05"}, {"rotation_speed", "100"}});
  for (int sample = 0; sample < 50; ++sample) {
    const auto r = bench.read(*scanner, robot);
    ASSERT_EQ(r.distance_scanner.size(), 4u);
    for (const ScanReading& reading : r.distance_scanner) {
      const int k = static_cast<int>(std::lround(reading.angle / (M_PI / 2)));
      const double wall =
          std::array{2 - 0.6, 1.0, 0.6, 1.0}.at(k) - 0.058;  // front, left, back, right
      if (wall > 1.2) {
        EXPECT_EQ(reading.distance, std::numeric_limits<double>::infinity());
      } else {
        EXPECT_GE(reading.distance, wall * 0.9 - 1e-12);
        EXPECT_LE(reading.distance, wall * 1.1 + 1e-12);
      }
    }
  }
}

TEST(DistanceScanner, EachStepReportsTheAnglesItSweptAndATurnReadsEachOnce) {
  Bench bench(squareArena(2));
  const BodyId robot = bench.add(1, 1, 0);
  const auto scanner =
      makeSensor("distance_scanner",
                 {{"count", "24"}, {"range", "1.5"}, {"rotation_speed", "6.283185307179586"}});
  std::multiset<long> seen;
  for (int step = 0; step < 5; ++step) {  // a turn: 1 s
    bench.world.step();
    const auto r = bench.read(*scanner, robot);
    EXPECT_GE(r.distance_scanner.size(), 4u);  // 4.8 readings a step
    EXPECT_LE(r.distance_scanner.size(), 5u);
    for (const ScanReading& reading : r.distance_scanner) {
      seen.insert(std::lround(reading.angle / (2 * M_PI / 24)));
      // From the middle of a 2 m square, the wall lies 1 m away along the
      // axis nearest the ray.
      const double wall =
          1 / std::max(std::abs(std::cos(reading.angle)), std::abs(std::sin(reading.angle)));
      EXPECT_NEAR(reading.distance, wall - 0.058, 1e-9);
    }
  }
  EXPECT_EQ(seen.size(), 24u);
  for (long k = 0; k < 24; ++k) EXPECT_EQ(seen.count(k), 1u) << k;
}

TEST(CameraPanTilt, TurnsTheHeadAtItsSpeedWithinItsLimits) {
  Bench bench(squareArena(2));
  const BodyId robot = bench.add(1, 1, 0);
  const auto head =
      makeActuator("camera_pan_tilt", {{"pan_range", "1"}, {"tilt_range", "0.5"}, {"speed", "2"}});
  Commands c;
  c.camera_pan = 3;  // beyond the limit
  c.camera_tilt = -0.45;
  const Signals& signals = bench.signals[robot];
  bench.apply(*head, robot, c);  // 0.4 rad in a 0.2 s step
  EXPECT_NEAR(signals.camera_pan, 0.4, 1e-12);
  EXPECT_NEAR(signals.camera_tilt, -0.4, 1e-12);
  bench.apply(*head, robot, c);
  bench.apply(*head, robot, c);
  EXPECT_NEAR(signals.camera_pan, 1, 1e-12);
  EXPECT_NEAR(signals.camera_tilt, -0.45, 1e-12);
  c.camera_pan = std::numeric_limits<double>::quiet_NaN();  // holds
  c.camera_tilt = 0;
  bench.apply(*head, robot, c);
  EXPECT_NEAR(signals.camera_pan, 1, 1e-12);
  EXPECT_NEAR(signals.camera_tilt, -0.05, 1e-12);
}

TEST(EyeBotDevices, RejectBadParametersAndGiveTheirUnits) {
  const auto& devices = builtinDevices();
  const auto* camera = devices.sensors.find("downward_camera");
  ASSERT_NE(camera, nullptr);
  const auto errors = camera->check({{"field_of_view", "7"}, {"zoom", "2"}});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].entry, 0u);
  EXPECT_NE(errors[0].message.find("outside"), std::string::npos);
  EXPECT_NE(errors[1].message.find("unknown parameter 'zoom'"), std::string::npos);
  EXPECT_EQ(devices.sensors.find("distance_scanner")->check({{"count", "0"}}).size(), 1u);
  for (const std::vector<ParamInfo>* params :
       {&camera->params, &devices.sensors.find("upward_camera")->params,
        &devices.sensors.find("distance_scanner")->params,
        &devices.sensors.find("range_and_bearing")->params,
        &devices.actuators.find("camera_pan_tilt")->params,
        &devices.actuators.find("range_and_bearing")->params})
    for (const ParamInfo& param : *params) {
      if (param.type == "integer") continue;  // counts have no unit
      EXPECT_NE(param.description.find(" ("), std::string::npos) << param.name << ": no unit";
    }
}

}  // namespace
}  // namespace swarmsim::robots
