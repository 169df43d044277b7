#include "world/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "world/bullet_check.h"

namespace swarmsim::world {
namespace {

TEST(Geometry, PolygonAreaAndContainment) {
  const Polygon narrow{{{0, 0}, {3.125, 0}, {4.125, 0.6}, {4.125, 1.0}, {3.125, 1.6}, {0, 1.6}}};
  EXPECT_NEAR(narrow.area(), 6.0, 1e-12);
  EXPECT_TRUE(narrow.isSimple());
  EXPECT_TRUE(narrow.contains({4.0, 0.8}));
  EXPECT_FALSE(narrow.contains({4.0, 0.2}));  // cut off by the narrowing
  EXPECT_TRUE(narrow.contains({0, 0}));       // the boundary is inside
  EXPECT_NEAR(narrow.distanceToBoundary({1, 0.8}), 0.8, 1e-12);
}

TEST(Geometry, SelfIntersectingPolygonIsNotSimple) {
  const Polygon bowtie{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}};
  EXPECT_FALSE(bowtie.isSimple());
}

TEST(Geometry, RayAgainstSegmentAndCircle) {
  EXPECT_NEAR(raySegment({0, 0}, {1, 0}, {2, -1}, {2, 1}), 2.0, 1e-12);
  EXPECT_LT(raySegment({0, 0}, {-1, 0}, {2, -1}, {2, 1}), 0);  // behind
  EXPECT_NEAR(rayCircle({0, 0}, {1, 0}, {1, 0}, 0.25), 0.75, 1e-12);
  EXPECT_LT(rayCircle({0, 0}, {0, 1}, {1, 0}, 0.25), 0);  // misses
}

TEST(Geometry, FastAtan2AgreesWithTheStandardOneEverywhere) {
  double worst = 0;
  for (int i = -200; i <= 200; ++i)
    for (int j = -200; j <= 200; ++j) {
      const double y = i * 0.013, x = j * 0.0071;
      worst = std::max(worst, std::abs(fastAtan2(y, x) - std::atan2(y, x)));
    }
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(fastAtan2(0.0, -1.0), std::atan2(0.0, -1.0));
  EXPECT_EQ(fastAtan2(-0.0, 1.0), std::atan2(-0.0, 1.0));
  EXPECT_EQ(fastAtan2(1e300, 1e-300), std::atan2(1e300, 1e-300));
}

TEST(Geometry, BulletPrecisionMatchesTheLinkedLibrary) { EXPECT_TRUE(bulletPrecisionMatches()); }

}  // namespace
}  // namespace swarmsim::world
