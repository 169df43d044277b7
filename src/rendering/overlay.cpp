#include "rendering/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarmsim::rendering {

namespace {

std::string clock(double seconds) {
  const long tenths = std::lround(seconds * 10);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld.%ld", tenths / 36000, tenths / 600 % 60,
                tenths / 10 % 60, tenths % 10);
  return text;
}

long working(const recording::Frame& frame, long subtask) {
  return std::count_if(frame.robots.begin(), frame.robots.end(),
                       [&](const recording::RobotState& r) { return r.subtask == subtask; });
}

}  // namespace

std::vector<std::string> overlayLines(const recording::Scene& scene, const recording::Frame& frame) {
  using Value = scenario::OverlayCounter::Value;
  std::vector<std::string> lines{"time " + clock(frame.step * scene.control_step)};
  const auto line = [&](const std::string& label, long value) {
    lines.push_back(label + ": " + std::to_string(value));
  };
  for (const auto& counter : scene.overlay) {
    switch (counter.value) {
      case Value::delivered:
        line(counter.label, frame.delivered);
        break;
      case Value::carrying:
        line(counter.label, std::count_if(frame.robots.begin(), frame.robots.end(),
                                          [](const recording::RobotState& r) { return r.carrying; }));
        break;
      case Value::robots:
        line(counter.label, std::count_if(frame.robots.begin(), frame.robots.end(),
                                          [](const recording::RobotState& r) { return r.present; }));
        break;
      case Value::subtask: {
        const auto known = std::find(frame.subtasks.begin(), frame.subtasks.end(), counter.subtask);
        line(counter.label,
             known == frame.subtasks.end() ? 0 : working(frame, known - frame.subtasks.begin()));
        break;
      }
      case Value::each_subtask:
        for (std::size_t i = 0; i < frame.subtasks.size(); ++i)
          line(frame.subtasks[i], working(frame, static_cast<long>(i)));
        break;
    }
  }
  return lines;
}

Result<Overlay> Overlay::create(int image_height) {
  auto font = Font::loadDejaVuSans(std::clamp(image_height / 32, 10, 72));
  if (!font) return font.errors();
  return Overlay(std::move(font.value()));
}

void Overlay::draw(Image& image, const recording::Scene& scene, const recording::Frame& frame) const {
  const auto lines = overlayLines(scene, frame);
  const int pad = std::max(4, font_.lineHeight() / 3);
  int width = 0;
  for (const auto& l : lines) width = std::max(width, font_.textWidth(l));
  const int height = static_cast<int>(lines.size()) * font_.lineHeight();
  drawPanel(image, pad, pad, width + 2 * pad, height + 2 * pad, {0, 0, 0, 120});
  for (std::size_t i = 0; i < lines.size(); ++i)
    font_.draw(image, 2 * pad, 2 * pad + static_cast<int>(i) * font_.lineHeight(), lines[i],
               {255, 255, 255, 255});
}

}  // namespace swarmsim::rendering
