#include "behaviours/ground_zones.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmsim::behaviours {
namespace {

Zone read(ZoneRecogniser& zones, std::vector<double> greys) {
  std::vector<GroundReading> ground;
  for (double g : greys) ground.push_back({g});
  return zones.update(ground);
}

// One sensor, so that each reading decides.
Zone one(ZoneLevels levels, double grey) {
  ZoneRecogniser zones(levels);
  return read(zones, {grey});
}

TEST(ZoneLevels, NoisyReadingsFallToTheirOwnZone) {
  for (double noise : {0.9, 1.1}) {
    EXPECT_EQ(one({}, 1.0 * noise), Zone::floor);
    EXPECT_EQ(one({}, 0.5 * noise), Zone::exchange);
    EXPECT_EQ(one({}, 0.25 * noise), Zone::nest);
  }
  EXPECT_EQ(one({}, 0.0), Zone::source);
}

TEST(ZoneLevels, ConfiguredLevelsAreUsed) {
  const ZoneLevels levels{0.0, 0.3, 0.6, 1.0};
  EXPECT_EQ(one(levels, 0.95), Zone::source);
  EXPECT_EQ(one(levels, 0.05), Zone::floor);
}

TEST(ZoneRecogniser, StartsOnFloorAndFollowsTheMajority) {
  ZoneRecogniser zones(ZoneLevels{});
  EXPECT_EQ(read(zones, {}), Zone::floor);
  EXPECT_EQ(read(zones, {0.5, 0.52, 0.47, 1.0}), Zone::exchange);
  EXPECT_EQ(read(zones, {0.0, 0.0, 0.0, 0.5}), Zone::source);
}

TEST(ZoneRecogniser, KeepsItsZoneWhileStraddlingAnEdge) {
  ZoneRecogniser zones(ZoneLevels{});
  EXPECT_EQ(read(zones, {1.0, 1.0, 1.0, 1.0}), Zone::floor);
  EXPECT_EQ(read(zones, {0.5, 0.5, 1.0, 1.0}), Zone::floor);
  EXPECT_EQ(read(zones, {0.5, 0.5, 0.5, 1.0}), Zone::exchange);
  EXPECT_EQ(read(zones, {0.5, 0.5, 1.0, 1.0}), Zone::exchange);
}

}  // namespace
}  // namespace swarmsim::behaviours
