#pragma once
// Small known scenes for pixel tests.
#include "recording/frame.h"
#include "recording/scene.h"

namespace swarmsim::rendering::testing {

// A 2 m x 1 m arena with a red zone on its left third and a blue one on its
// right third, and one kind of robot: a grey cylinder body (r 0.06 m) with
// an LED ring on top.
inline recording::Scene twoZoneArena(std::size_t robots) {
  recording::Scene scene;
  scene.arena = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  scene.floor_colour = {1, 1, 1};
  scene.zones.push_back({"red", {{0, 0}, {0.6f, 0}, {0.6f, 1}, {0, 1}}, {0.8f, 0.1f, 0.1f}});
  scene.zones.push_back({"blue", {{1.4f, 0}, {2, 0}, {2, 1}, {1.4f, 1}}, {0.1f, 0.2f, 0.8f}});
  recording::BodyKind kind;
  kind.name = "puck";
  kind.radius = 0.06f;
  kind.height = 0.11f;
  recording::VisualPart body;
  body.kind = recording::VisualPart::Kind::cylinder;
  body.size = {0.12f, 0.12f, 0.1f};
  body.position = {0, 0, 0.05f};
  kind.parts.push_back(body);
  recording::VisualPart ring = body;
  ring.size = {0.12f, 0.12f, 0.01f};
  ring.position = {0, 0, 0.105f};
  ring.rgba = {0.95f, 0.95f, 0.95f, 1};
  ring.shows_leds = true;
  kind.parts.push_back(ring);
  scene.kinds.push_back(kind);
  for (std::size_t i = 0; i < robots; ++i) scene.robots.push_back({0, "pucks"});
  scene.control_steps = 100;
  return scene;
}

inline recording::RobotState robotAt(double x, double y, swarmsim::Colour leds) {
  recording::RobotState s = recording::quantise({x, y, 0}, Eigen::Quaterniond::Identity());
  s.leds = leds;
  return s;
}

}  // namespace swarmsim::rendering::testing
