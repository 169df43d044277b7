#include "rendering/renderer.h"

#include <gtest/gtest.h>

#include "simulation/capture.h"
#include "scenes.h"
#include "simulation/simulation_fixture.h"

namespace swarmsim::rendering {
namespace {

using testing::robotAt;
using testing::twoZoneArena;

struct Pixel {
  int r, g, b;
};

Pixel at(const Image& image, const Eigen::Vector2f& p) {
  const auto* px = image.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
  return {px[0], px[1], px[2]};
}

std::unique_ptr<Renderer> renderer(const recording::Scene& scene, int w, int h) {
  auto r = Renderer::create(scene, w, h);
  EXPECT_TRUE(r.ok()) << formatAll(r.errors());
  return std::move(r.value());
}

TEST(Renderer, RedLedShowsRedWhereTheTopDownCameraProjectsIt) {
  const auto scene = twoZoneArena(1);
  recording::Frame frame;
  frame.robots = {robotAt(1.0, 0.5, colours::red)};
  auto r = renderer(scene, 400, 200);
  const View view = viewOf({}, scene, frame, 400, 200);
  const Image& image = r->draw(frame, view);
  const Pixel led = at(image, view.project({1.0f, 0.5f, 0.11f}, 400, 200));
  EXPECT_GT(led.r, 240);
  EXPECT_LT(led.g, 15);
  EXPECT_LT(led.b, 15);
  // The same robot with its LEDs off shows its grey ring, not red.
  frame.robots[0].leds = colours::off;
  const Pixel off = at(r->draw(frame, view), view.project({1.0f, 0.5f, 0.11f}, 400, 200));
  EXPECT_LT(std::abs(off.r - off.g), 20);
}

TEST(Renderer, EachFloorZoneShowsItsColourWhereItIs) {
  const auto scene = twoZoneArena(0);
  auto r = renderer(scene, 400, 200);
  const View view = viewOf({}, scene, {}, 400, 200);
  const Image& image = r->draw({}, view);
  const Pixel red = at(image, view.project({0.3f, 0.5f, 0}, 400, 200));
  const Pixel plain = at(image, view.project({1.0f, 0.5f, 0}, 400, 200));
  const Pixel blue = at(image, view.project({1.7f, 0.5f, 0}, 400, 200));
  EXPECT_NEAR(red.r, 204, 3);
  EXPECT_NEAR(red.g, 26, 3);
  EXPECT_NEAR(blue.b, 204, 3);
  EXPECT_NEAR(blue.r, 26, 3);
  EXPECT_GT(plain.r, 250);
  EXPECT_GT(plain.b, 250);
}

TEST(Renderer, WallOccludesARobotBehindItInPerspective) {
  auto scene = twoZoneArena(1);
  scene.wall_height = 0.3f;
  recording::Frame frame;
  // A robot close to the south wall; the camera is outside the arena to the
  // south, lower than the wall, looking north at the robot.
  frame.robots = {robotAt(1.0, 0.15, colours::red)};
  scenario::CameraDefinition c;
  c.kind = scenario::CameraDefinition::Kind::perspective;
  c.position = {1.0, -1.0, 0.12};
  c.target = {1.0, 0.15, 0.1};
  auto r = renderer(scene, 320, 240);
  const View view = viewOf(c, scene, frame, 320, 240);
  const Pixel behind_wall = at(r->draw(frame, view), view.project({1.0f, 0.15f, 0.105f}, 320, 240));
  EXPECT_LT(behind_wall.r - behind_wall.g, 60) << "red shows through the wall";
  // Without walls the LED is in plain view at the same pixel.
  scene.wall_height = 0.001f;
  auto open = renderer(scene, 320, 240);
  const Pixel seen = at(open->draw(frame, view), view.project({1.0f, 0.15f, 0.105f}, 320, 240));
  EXPECT_GT(seen.r, 200);
  EXPECT_LT(seen.g, 40);
}

TEST(Renderer, CarriedPreyIsDrawnOnTopOfTheRobot) {
  const auto scene = twoZoneArena(1);
  recording::Frame frame;
  frame.robots = {robotAt(1.0, 0.5, colours::blue)};
  auto r = renderer(scene, 400, 200);
  const View view = viewOf({}, scene, frame, 400, 200);
  const auto centre = view.project({1.0f, 0.5f, 0.2f}, 400, 200);
  const Pixel without = at(r->draw(frame, view), centre);
  frame.robots[0].carrying = true;
  const Pixel with = at(r->draw(frame, view), centre);
  EXPECT_GT(without.b, 240);
  EXPECT_GT(with.r, 150);  // orange prey covers the blue ring
  EXPECT_LT(with.b, 80);
}

// What a video shows of a hand-bot that held its arms at `targets` (the
// test reacher's parameters) for 3 s.
struct HandbotShot {
  recording::Scene scene;
  recording::Frame frame;
};

HandbotShot handbot(const std::string& targets) {
  using namespace simulation::testing;
  auto sim = simulation::Simulation::create(prepareText(handbotBench(targets, 15)));
  EXPECT_TRUE(sim.ok()) << formatAll(sim.errors());
  while (!sim.value()->finished()) sim.value()->step();
  HandbotShot shot{simulation::captureScene(*sim.value()), {}};
  simulation::captureFrame(*sim.value(), shot.frame);
  return shot;
}

// The hand's orange (0.85, 0.45, 0.1), lit, not the body's grey, the arms'
// dark grey or the floor's white.
bool handColoured(const Pixel& p) { return p.r > 150 && p.r - p.b > 100 && p.r - p.g > 40; }

TEST(Renderer, AHandBotsHandIsDrawnWhereItsArmPutsIt) {
  // The pixel showing `in_body` (the robot's frame) from the top camera.
  const auto seen = [](const HandbotShot& shot, const Eigen::Vector3f& in_body) {
    auto r = renderer(shot.scene, 800, 400);
    const View view = viewOf({}, shot.scene, shot.frame, 800, 400);
    const recording::RobotState& robot = shot.frame.robots[0];
    return at(r->draw(shot.frame, view),
              view.project(robot.position() + robot.orientation() * in_body, 800, 400));
  };
  // The left hand's top, its arm drawn in (0.2 m ahead) or out (0.35 m).
  const Eigen::Vector3f drawn_in(0.2f, 0.1f, 0.3f), out(0.35f, 0.1f, 0.3f);
  const HandbotShot retracted = handbot("{}"), extended = handbot("{left_reach: 0.35}");
  EXPECT_TRUE(handColoured(seen(retracted, drawn_in)));
  EXPECT_FALSE(handColoured(seen(retracted, out)));
  EXPECT_TRUE(handColoured(seen(extended, out)));
  EXPECT_FALSE(handColoured(seen(extended, drawn_in)));  // its arm's rod shows there
}

TEST(Renderer, RejectsImageSizesOutOfRange) {
  const auto scene = twoZoneArena(0);
  EXPECT_FALSE(Renderer::create(scene, 8, 100).ok());
  EXPECT_FALSE(Renderer::create(scene, 100, 100000).ok());
}

}  // namespace
}  // namespace swarmsim::rendering
