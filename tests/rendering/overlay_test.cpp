#include "rendering/overlay.h"

#include <gtest/gtest.h>

#include "scenes.h"

namespace swarmsim::rendering {
namespace {

using Value = scenario::OverlayCounter::Value;

recording::Frame threeRobots() {
  recording::Frame frame;
  frame.step = 4518;  // 903.6 s at 0.2 s a step
  frame.delivered = 17;
  frame.subtasks = {"harvest", "store"};
  frame.robots.resize(3);
  frame.robots[0].subtask = 0;
  frame.robots[1].subtask = 1;
  frame.robots[2].subtask = 1;
  frame.robots[2].carrying = true;
  return frame;
}

TEST(OverlayLines, ShowTimeAndTheScenarioCounters) {
  auto scene = testing::twoZoneArena(3);
  scene.control_step = 0.2;
  scene.overlay = {{"storers", Value::subtask, "store"},
                   {"prey delivered", Value::delivered, ""},
                   {"carrying", Value::carrying, ""},
                   {"idle", Value::subtask, "rest"}};
  const auto lines = overlayLines(scene, threeRobots());
  const std::vector<std::string> expected{"time 0:15:03.6", "storers: 2", "prey delivered: 17",
                                          "carrying: 1", "idle: 0"};
  EXPECT_EQ(lines, expected);
}

TEST(OverlayLines, EachSubtaskListsTheSubtasksSeen) {
  auto scene = testing::twoZoneArena(3);
  scene.overlay = {{"", Value::each_subtask, ""}};
  const auto lines = overlayLines(scene, threeRobots());
  const std::vector<std::string> expected{"time 0:15:03.6", "harvest: 1", "store: 2"};
  EXPECT_EQ(lines, expected);
}

TEST(Overlay, DrawsWhiteTextOnADarkPanelInTheTopLeftCorner) {
  const auto scene = testing::twoZoneArena(3);
  Image image(320, 240);
  std::fill(image.rgba.begin(), image.rgba.end(), 255);
  auto overlay = Overlay::create(240);
  ASSERT_TRUE(overlay.ok()) << formatAll(overlay.errors());
  overlay->draw(image, scene, threeRobots());
  EXPECT_LT(image.pixel(6, 6)[0], 160);      // the panel darkens the white background
  EXPECT_EQ(image.pixel(300, 220)[0], 255);  // far from it nothing changes
}

}  // namespace
}  // namespace swarmsim::rendering
