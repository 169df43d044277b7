#include <gtest/gtest.h>

#include "scenario/regions.h"

namespace swarmsim::scenario {
namespace {

using world::Polygon;
using world::Vec2;

// E1's narrow-nest outline: a 3.125 m x 1.6 m rectangle, then a trapezoid
// narrowing to 0.4 m over 1 m.
const Polygon kNarrowNest{
    {{0, 0}, {3.125, 0}, {4.125, 0.6}, {4.125, 1.0}, {3.125, 1.6}, {0, 1.6}}};

TEST(ClipStripe, KeepsThePartBetweenTheTwoLines) {
  const Polygon trapezoid = clipStripe(kNarrowNest, 3.125, 4.125);
  EXPECT_NEAR(trapezoid.area(), 1.0, 1e-12);
  EXPECT_TRUE(trapezoid.isSimple());
  const auto box = trapezoid.bounds();
  EXPECT_DOUBLE_EQ(box.min.x(), 3.125);
  EXPECT_DOUBLE_EQ(box.max.x(), 4.125);
}

TEST(ClipStripe, ALineThroughAVertexLeavesNoRepeatedPoint) {
  const Polygon harvest = clipStripe(kNarrowNest, 0, 3.125);
  EXPECT_EQ(harvest.points.size(), 4u);
  EXPECT_NEAR(harvest.area(), 5.0, 1e-12);
  EXPECT_TRUE(harvest.isSimple());
}

TEST(ClipStripe, AStripeBeyondTheOutlineIsEmpty) {
  EXPECT_LT(clipStripe(kNarrowNest, 5, 6).points.size(), 3u);
  EXPECT_DOUBLE_EQ(clipStripe(kNarrowNest, -1, 10).area(), kNarrowNest.area());
}

}  // namespace
}  // namespace swarmsim::scenario
