// Cameras, overlay counters and the video block of a scenario.
#include <gtest/gtest.h>

#include "scenario/cameras.h"
#include "scenario/scenario_test_support.h"

namespace swarmsim::scenario {
namespace {

using testing::hasError;
using testing::kMinimal;
using testing::load;
using testing::loadValid;
using Kind = CameraDefinition::Kind;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(Views, CamerasAreReadWithTheirTypesAndNames) {
  const auto s = loadValid(kMinimal + R"(cameras:
  corner: {type: perspective, position: [-1, -1, 2], target: [1, 0.5, 0], fov: 40}
  chase: {type: follow, robot: 2, distance: 0.5}
  around: {type: orbit, period: 60}
  high: {type: orbit, height: 3}
)");
  ASSERT_EQ(s.cameras.size(), 4u);
  EXPECT_EQ(s.cameras[0].name, "corner");
  EXPECT_EQ(s.cameras[0].kind, Kind::perspective);
  EXPECT_DOUBLE_EQ(s.cameras[0].fov, 40);
  EXPECT_EQ(s.cameras[1].kind, Kind::follow);
  EXPECT_EQ(s.cameras[1].robot, 2);
  EXPECT_TRUE(s.cameras[2].fit_arena);   // nothing says where: it frames the arena
  EXPECT_FALSE(s.cameras[3].fit_arena);  // a height was given
  EXPECT_DOUBLE_EQ(s.cameras[3].target.x(), 1);    // but it still circles the arena's middle
  EXPECT_DOUBLE_EQ(s.cameras[3].target.y(), 0.5);
}

TEST(Views, CameraErrorsAreLocated) {
  EXPECT_TRUE(hasError(load(kMinimal + "cameras:\n  top: {type: orbit}\n"), 11, 3, "cameras.top",
                       "built-in camera name"));
  EXPECT_TRUE(hasError(load(kMinimal + "cameras:\n  c: {type: fisheye}\n"), 11, 13,
                       "cameras.c.type", "unknown value 'fisheye'; valid: top_down, perspective"));
  EXPECT_TRUE(hasError(load(kMinimal + "cameras:\n  c: {type: follow, robot: 3}\n"), 11, 28,
                       "cameras.c.robot", "expected a value in [0, 2], got 3"));
  EXPECT_TRUE(hasError(load(kMinimal + "cameras:\n  c: {type: top_down, fov: 30}\n"), 11, 28,
                       "cameras.c.fov", "does not apply to this camera type"));
  EXPECT_TRUE(hasError(load(kMinimal + "cameras:\n  c: {type: perspective}\n"), 11, 6, "cameras.c",
                       "needs 'position'"));
  EXPECT_TRUE(hasError(load(replaced(kMinimal, "count: 3", "count: 0") +
                            "cameras:\n  c: {type: follow, robot: 0}\n"),
                       11, 6, "cameras.c", "the scenario has none"));
}

TEST(Views, OverlayDefaultsToEverySubtaskAndDelivered) {
  const auto s = loadValid(kMinimal);
  ASSERT_EQ(s.overlay.size(), 2u);
  EXPECT_EQ(s.overlay[0].value, OverlayCounter::Value::each_subtask);
  EXPECT_EQ(s.overlay[1].value, OverlayCounter::Value::delivered);
  const auto chosen = loadValid(kMinimal + R"(overlay:
  - {label: harvesters, subtask: harvest}
  - {count: carrying}
)");
  ASSERT_EQ(chosen.overlay.size(), 2u);
  EXPECT_EQ(chosen.overlay[0].label, "harvesters");
  EXPECT_EQ(chosen.overlay[0].subtask, "harvest");
  EXPECT_EQ(chosen.overlay[1].label, "carrying");
  EXPECT_TRUE(hasError(load(kMinimal + "overlay:\n  - {label: x, count: speed}\n"), 11, 23,
                       "overlay[0].count", "unknown value 'speed'"));
  EXPECT_TRUE(hasError(load(kMinimal + "overlay:\n  - {label: x}\n"), 11, 5, "overlay[0]",
                       "count, subtask"));
}

TEST(Views, VideoBlockIsCheckedAgainstTheRunAndTheCameras) {
  const auto s = loadValid(kMinimal + "control_steps: 100\noutputs:\n  video: {width: 640, height: 480, speed: 2, to: 20}\n");
  ASSERT_TRUE(s.outputs.video.has_value());
  EXPECT_EQ(s.outputs.video->width, 640);
  EXPECT_DOUBLE_EQ(s.outputs.video->to, 20);
  EXPECT_TRUE(hasError(load(kMinimal + "outputs:\n  video: {width: 641}\n"), 11, 18,
                       "outputs.video.width", "must be even"));
  EXPECT_TRUE(hasError(load(kMinimal + "control_steps: 100\noutputs:\n  video: {from: 30}\n"), 12, 17,
                       "outputs.video.from", "expected a value in [0, 20], got 30"));
  EXPECT_TRUE(hasError(load(kMinimal + "outputs:\n  video: {from: 5, to: 5}\n"), 11, 24,
                       "outputs.video.to", "must be after 'from'"));
  EXPECT_TRUE(hasError(load(kMinimal + "outputs:\n  video: {camera: side}\n"), 11, 19,
                       "outputs.video.camera", "unknown camera 'side'"));
  EXPECT_TRUE(hasError(load(kMinimal + "outputs:\n  video: {camera: 'follow:3'}\n"), 11, 19,
                       "outputs.video.camera", "no robot with that id"));
}

TEST(Views, ZoneColourIsOptional) {
  const auto s = loadValid(kMinimal + "zones:\n  - {name: a, ground: 0.5, stripe: [0, 1], colour: [1, 0, 0]}\n  - {name: b, ground: 0.2, stripe: [1, 2]}\n");
  ASSERT_EQ(s.world.zones.size(), 2u);
  ASSERT_TRUE(s.world.zones[0].colour.has_value());
  EXPECT_DOUBLE_EQ(s.world.zones[0].colour->x(), 1);
  EXPECT_FALSE(s.world.zones[1].colour.has_value());
}

TEST(FindCamera, KnowsTheBuiltInsAndChecksFollowIds) {
  EXPECT_EQ(std::get<CameraDefinition>(findCamera({}, "top", 3)).kind, Kind::top_down);
  EXPECT_EQ(std::get<CameraDefinition>(findCamera({}, "orbit", 3)).kind, Kind::orbit);
  EXPECT_EQ(std::get<CameraDefinition>(findCamera({}, "follow:2", 3)).robot, 2);
  EXPECT_TRUE(std::holds_alternative<std::string>(findCamera({}, "follow:3", 3)));
  EXPECT_TRUE(std::holds_alternative<std::string>(findCamera({}, "follow:x", 3)));
  CameraDefinition mine;
  mine.name = "mine";
  mine.kind = Kind::perspective;
  EXPECT_EQ(std::get<CameraDefinition>(findCamera({mine}, "mine", 3)).kind, Kind::perspective);
}

}  // namespace
}  // namespace swarmsim::scenario
