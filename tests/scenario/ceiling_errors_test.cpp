// A bad ceiling gives diagnostics at the right line, column and key path.
// The documents are kMinimal (9 lines, a 2 m x 1 m arena, walls 0.2 m
// high) or kDynamic (10 lines) with keys appended.
#include <gtest/gtest.h>

#include "scenario/terrain_test_support.h"

namespace swarmsim::scenario {
namespace {

using testing::hasError;
using testing::kDynamic;
using testing::kMinimal;
using testing::load;

// kMinimal with one ferromagnetic region; its item starts at 13:7.
Result<ScenarioDefinition> withRegion(const std::string& region) {
  return load(kMinimal + "ceiling:\n  height: 2.5\n  ferromagnetic:\n    - " + region + "\n");
}

TEST(CeilingErrors, KeysAreHeightAndFerromagnetic) {
  EXPECT_TRUE(hasError(load(kMinimal + "ceiling: {height: 2.5, colour: red}\n"), 10, 24,
                       "ceiling.colour", "unknown key 'colour'; valid: height, ferromagnetic"));
  EXPECT_TRUE(hasError(load(kMinimal + "ceiling: {ferromagnetic: []}\n"), 10, 10, "ceiling.height",
                       "missing required key 'height'"));
  EXPECT_TRUE(hasError(load(kMinimal + "ceiling: 2.5\n"), 10, 10, "ceiling",
                       "expected a mapping, got '2.5'"));
  EXPECT_TRUE(hasError(load(kMinimal + "ceiling: {height: 2.5, ferromagnetic: {stripe: [0, 1]}}\n"),
                       10, 39, "ceiling.ferromagnetic", "expected a list, got a mapping"));
}

TEST(CeilingErrors, HeightIsANumberUpToFiftyMetres) {
  EXPECT_TRUE(hasError(load(kMinimal + "ceiling: {height: high}\n"), 10, 19, "ceiling.height",
                       "expected a number, got 'high'"));
  EXPECT_TRUE(hasError(load(kMinimal + "ceiling: {height: 60}\n"), 10, 19, "ceiling.height",
                       "expected a value in (0, 50], got 60"));
  EXPECT_TRUE(hasError(load(kMinimal + "ceiling: {height: -1}\n"), 10, 19, "ceiling.height",
                       "expected a value in (0, 50], got -1"));
  // Parameters are checked at their final value, located where they are used.
  EXPECT_TRUE(hasError(load(kMinimal + "parameters: {h: 60}\nceiling: {height: \"${h}\"}\n"), 11,
                       19, "ceiling.height", "expected a value in (0, 50], got 60"));
}

TEST(CeilingErrors, HeightIsAboveTheWallsAndTheTerrain) {
  EXPECT_TRUE(hasError(load(kMinimal + "ceiling: {height: 0.2}\n"), 10, 19, "ceiling.height",
                       "a ceiling must be above the walls (0.2 m high), got 0.2"));
  std::string high_walls = kMinimal;
  high_walls.insert(high_walls.find("robots:"), "  wall_height: 1\n");
  EXPECT_TRUE(hasError(load(high_walls + "ceiling: {height: 0.8}\n"), 11, 19, "ceiling.height",
                       "a ceiling must be above the walls (1 m high), got 0.8"));
  const std::string terrain =
      "terrain:\n"
      "  - {type: step, stripe: [0, 0.5], height: 0.1}\n"
      "  - {type: ramp, stripe: [1, 2], from: 0, to: 0.45}\n";
  EXPECT_TRUE(hasError(load(kDynamic + terrain + "ceiling: {height: 0.3}\n"), 14, 19,
                       "ceiling.height",
                       "a ceiling must be above the walls (0.2 m high) and the terrain (0.45 m at "
                       "its highest), got 0.3"));
  EXPECT_TRUE(load(kDynamic + terrain + "ceiling: {height: 0.5}\n"));
}

TEST(CeilingErrors, RegionsAreOneShapeOverlappingTheArena) {
  EXPECT_TRUE(hasError(withRegion("{disc: [1, 1]}"), 13, 8, "ceiling.ferromagnetic[0].disc",
                       "unknown key 'disc'; valid: stripe, rectangle, circle, polygon"));
  EXPECT_TRUE(hasError(withRegion("{}"), 13, 7, "ceiling.ferromagnetic[0]",
                       "expected one of stripe, rectangle, circle, polygon"));
  EXPECT_TRUE(hasError(withRegion("{stripe: [3, 4]}"), 13, 16, "ceiling.ferromagnetic[0].stripe",
                       "the stripe does not overlap the arena, which spans x from 0 to 2"));
  EXPECT_TRUE(hasError(withRegion("{rectangle: {min: [3, 0], max: [4, 1]}}"), 13, 19,
                       "ceiling.ferromagnetic[0].rectangle",
                       "the area does not overlap the arena, which spans x from 0 to 2 and y "
                       "from 0 to 1"));
  EXPECT_TRUE(hasError(withRegion("{polygon: [[0, 2], [1, 2], [0.5, 3]]}"), 13, 17,
                       "ceiling.ferromagnetic[0].polygon", "does not overlap the arena"));
  EXPECT_TRUE(hasError(withRegion("{rectangle: {min: [1, 0], max: [0, 1]}}"), 13, 19,
                       "ceiling.ferromagnetic[0].rectangle", "min must be below max in both x and y"));
}

}  // namespace
}  // namespace swarmsim::scenario
