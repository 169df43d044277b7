#include "rendering/antialias.h"

#include <gtest/gtest.h>

namespace swarmsim::rendering {
namespace {

// White below a line of slope 1/4, black above: a staircase of long steps.
Image staircase() {
  Image image(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      auto* p = image.pixel(x, y);
      const std::uint8_t v = y > 20 + x / 4 ? 255 : 0;
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  return image;
}

TEST(SmoothEdges, BlendsAlongAJaggedEdgeAndNowhereElse) {
  const Image before = staircase();
  Image after = before;
  smoothEdges(after);
  int blended = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const int v = after.pixel(x, y)[0];
      const int far = std::abs(y - (20 + x / 4));
      if (far > 2) {
        EXPECT_EQ(v, before.pixel(x, y)[0]) << x << "," << y;
      }
      if (v > 10 && v < 245) ++blended;
    }
  // Well over one grey pixel per stair step (16 steps of 4 pixels).
  EXPECT_GT(blended, 24);
}

TEST(SmoothEdges, LeavesFlatImagesAlone) {
  Image image(32, 16);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<std::uint8_t>(90 + i % 4);
  const Image before = image;
  smoothEdges(image);
  EXPECT_EQ(image.rgba, before.rgba);
}

}  // namespace
}  // namespace swarmsim::rendering
