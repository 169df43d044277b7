#include "rendering/camera.h"

#include <gtest/gtest.h>

namespace swarmsim::rendering {
namespace {

recording::Scene arena(float width, float depth) {
  recording::Scene scene;
  scene.arena = {{0, 0}, {width, 0}, {width, depth}, {0, depth}};
  return scene;
}

TEST(TopDownCamera, FitsTheArenaAndKeepsNorthUp) {
  const auto scene = arena(4, 2);
  scenario::CameraDefinition top;
  top.margin = 0;
  const View v = viewOf(top, scene, {}, 800, 400);
  const auto corner = v.project({0, 2, 0}, 800, 400);  // north-west corner: top left
  EXPECT_NEAR(corner.x(), 0, 1e-3);
  EXPECT_NEAR(corner.y(), 0, 1e-3);
  const auto centre = v.project({2, 1, 0}, 800, 400);
  EXPECT_NEAR(centre.x(), 400, 1e-3);
  EXPECT_NEAR(centre.y(), 200, 1e-3);
}

TEST(PerspectiveCamera, TargetIsInTheImageCentre) {
  const auto scene = arena(4, 2);
  scenario::CameraDefinition c;
  c.kind = scenario::CameraDefinition::Kind::perspective;
  c.position = {-1, -1, 2};
  c.target = {1, 0.5, 0};
  const View v = viewOf(c, scene, {}, 640, 480);
  const auto p = v.project({1, 0.5, 0}, 640, 480);
  EXPECT_NEAR(p.x(), 320, 1e-2);
  EXPECT_NEAR(p.y(), 240, 1e-2);
  // Higher in the world is higher in the image.
  EXPECT_LT(v.project({1, 0.5, 0.5}, 640, 480).y(), p.y());
}

TEST(OrbitCamera, FittingTheArenaSeesAllItsCorners) {
  const auto scene = arena(3, 2);
  scenario::CameraDefinition c;
  c.kind = scenario::CameraDefinition::Kind::orbit;
  c.fit_arena = true;
  for (long step : {0L, 123L, 400L}) {
    recording::Frame frame;
    frame.step = step;
    const View v = viewOf(c, scene, frame, 1280, 720);
    for (const auto& corner : scene.arena) {
      const auto p = v.project({corner.x(), corner.y(), 0}, 1280, 720);
      EXPECT_GT(p.x(), 0);
      EXPECT_LT(p.x(), 1280);
      EXPECT_GT(p.y(), 0);
      EXPECT_LT(p.y(), 720);
    }
  }
}

}  // namespace
}  // namespace swarmsim::rendering
