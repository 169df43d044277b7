// Bad terrain and obstacles give diagnostics at the right line, column and
// key path. The documents are kDynamic (10 lines) with one list appended:
// its first item is on line 12 and starts at column 5.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "scenario/terrain_reader.h"
#include "scenario/terrain_test_support.h"

namespace swarmsim::scenario {
namespace {

using testing::hasError;
using testing::kDynamic;
using testing::kMinimal;
using testing::load;
using testing::tempFile;
using testing::writeGreyPng;

Result<ScenarioDefinition> withTerrain(const std::string& item) {
  return load(kDynamic + "terrain:\n  - " + item + "\n");
}

Result<ScenarioDefinition> withObstacle(const std::string& item) {
  return load(kDynamic + "obstacles:\n  - " + item + "\n");
}

TEST(TerrainErrors, TypeIsRequiredAndKnown) {
  EXPECT_TRUE(hasError(withTerrain("{type: hill, stripe: [0, 1]}"), 12, 12, "terrain[0].type",
                       "unknown value 'hill'; valid: bumps, heightmap, step, ramp, trough"));
  EXPECT_TRUE(hasError(withTerrain("{stripe: [0, 1], height: 0.02}"), 12, 5, "terrain[0].type",
                       "missing required key 'type'"));
  EXPECT_TRUE(hasError(load(kDynamic + "terrain: {type: step}\n"), 11, 10, "terrain",
                       "expected a list, got a mapping"));
}

TEST(TerrainErrors, KeysAreThoseOfTheType) {
  EXPECT_TRUE(hasError(withTerrain("{type: step, stripe: [0, 1], height: 0.02, amplitude: 1}"), 12,
                       48, "terrain[0].amplitude",
                       "unknown key 'amplitude'; valid: type, stripe, rectangle, height"));
  EXPECT_TRUE(hasError(withTerrain("{type: step, stripe: [0, 1]}"), 12, 5, "terrain[0].height",
                       "missing required key 'height'"));
  EXPECT_TRUE(hasError(withTerrain("{type: bumps, stripe: [0, 1], amplitude: 0.01}"), 12, 5,
                       "terrain[0].wavelength", "missing required key 'wavelength'"));
  EXPECT_TRUE(hasError(withTerrain("{type: heightmap, image: a.png, metres_per_pixel: 0.01, "
                                   "height_scale: 0.1, stripe: [0, 1]}"),
                       12, 80, "terrain[0].stripe",
                       "unknown key 'stripe'; valid: type, image, origin, metres_per_pixel, "
                       "height_scale"));
  EXPECT_TRUE(hasError(withTerrain("{type: ramp, stripe: [0, 1], from: 0, to: 0.1, along: z}"), 12,
                       59, "terrain[0].along", "unknown value 'z'; valid: x, y"));
}

TEST(TerrainErrors, AreasAreStripesOrRectanglesOverlappingTheArena) {
  EXPECT_TRUE(hasError(withTerrain("{type: step, polygon: [[0, 0], [1, 0], [0, 1]], height: 0.02}"),
                       12, 18, "terrain[0].polygon",
                       "terrain areas are axis-aligned rectangles: use stripe or rectangle"));
  EXPECT_TRUE(hasError(withTerrain("{type: step, height: 0.02}"), 12, 5, "terrain[0]",
                       "expected one of stripe, rectangle"));
  EXPECT_TRUE(hasError(withTerrain("{type: trough, stripe: [3, 4], depth: 0.02}"), 12, 28,
                       "terrain[0].stripe",
                       "the area does not overlap the arena, which spans x from 0 to 2 and y "
                       "from 0 to 1"));
  EXPECT_TRUE(hasError(
      withTerrain("{type: step, rectangle: {min: [0, 1], max: [1, 2]}, height: 0.02}"), 12, 29,
      "terrain[0].rectangle", "does not overlap the arena"));
  EXPECT_TRUE(hasError(
      withTerrain("{type: step, rectangle: {min: [1, 0], max: [0, 1]}, height: 0.02}"), 12, 29,
      "terrain[0].rectangle", "min must be below max in both x and y"));
  EXPECT_TRUE(hasError(withTerrain("{type: ramp, stripe: [1, 0.5], from: 0, to: 0.1}"), 12, 26,
                       "terrain[0].stripe", "x_from must be below x_to"));
}

TEST(TerrainErrors, ValuesAreInRange) {
  EXPECT_TRUE(hasError(withTerrain("{type: step, stripe: [0, 1], height: 0}"), 12, 42,
                       "terrain[0].height", "expected a value in (0, 1], got 0"));
  EXPECT_TRUE(hasError(withTerrain("{type: trough, stripe: [0, 1], depth: 0.6}"), 12, 43,
                       "terrain[0].depth", "expected a value in (0, 0.5], got 0.6"));
  EXPECT_TRUE(hasError(withTerrain("{type: ramp, stripe: [0, 1], from: -0.1, to: 0.1}"), 12, 40,
                       "terrain[0].from", "expected a value in [0, 1], got -0.1"));
  const std::string bumps = "{type: bumps, stripe: [0, 1], ";
  EXPECT_TRUE(hasError(withTerrain(bumps + "amplitude: -1, wavelength: 0.1}"), 12, 46,
                       "terrain[0].amplitude", "expected a value in [0, 1], got -1"));
  EXPECT_TRUE(hasError(withTerrain(bumps + "amplitude: 0.01, wavelength: 0}"), 12, 64,
                       "terrain[0].wavelength", "expected a value > 0, got 0"));
  EXPECT_TRUE(hasError(withTerrain(bumps + "amplitude: 0.01, wavelength: 0.1, spacing: 0.001}"),
                       12, 78, "terrain[0].spacing", "expected a value in [0.002, 1], got 0.001"));
  EXPECT_TRUE(hasError(withTerrain(bumps + "amplitude: 0.01, wavelength: 0.1, seed: -1}"), 12, 75,
                       "terrain[0].seed", "expected a value >= 0, got -1"));
  const std::string map = "{type: heightmap, image: a.png, ";
  EXPECT_TRUE(hasError(withTerrain(map + "metres_per_pixel: 0.0001, height_scale: 0.1}"), 12, 55,
                       "terrain[0].metres_per_pixel", "expected a value in [0.001, 1], got 0.0001"));
  EXPECT_TRUE(hasError(withTerrain(map + "metres_per_pixel: 0.01, height_scale: -1}"), 12, 75,
                       "terrain[0].height_scale", "expected a value in [0, 1], got -1"));
}

TEST(TerrainErrors, HeightFieldsHaveAtMostFourMillionSamples) {
  // 10 m x 10 m at 2 mm: 5001 x 5001 samples.
  const std::string text =
      "name: big\narena: {rectangle: [10, 10]}\nrobots:\n"
      "  - {group: a, model: tiny.urdf, count: 1, placement: {stripe: [0, 1]}, "
      "level_of_detail: dynamic, controller: {name: walker}}\n"
      "terrain:\n"
      "  - {type: bumps, stripe: [0, 10], amplitude: 0.01, wavelength: 0.1, spacing: 0.002}\n"
      "  - {type: bumps, stripe: [0, 10], amplitude: 0.01, wavelength: 0.008}\n";
  const auto result = load(text);
  EXPECT_TRUE(hasError(result, 6, 79, "terrain[0].spacing",
                       "the bumps would need 25010001 samples, more than the 4000000 a height "
                       "field may have: use a coarser spacing (at least 0.0051 m over this area) "
                       "or a smaller area"));
  // The default spacing (here the 2 mm minimum) is the item's.
  EXPECT_TRUE(hasError(result, 7, 5, "terrain[1]", "use a coarser spacing"));
  EXPECT_EQ(result.errors().size(), 2u) << formatAll(result.errors());
}

TEST(TerrainErrors, HeightMapImageMustBeAReadablePngOfTwoByTwoPixels) {
  const std::string keys = ", metres_per_pixel: 0.01, height_scale: 0.1}";
  const std::string absent = tempFile("absent.png");
  EXPECT_TRUE(hasError(withTerrain("{type: heightmap, image: " + absent + keys), 12, 30,
                       "terrain[0].image",
                       "cannot use the height map " + absent + ": cannot open it: No such file"));
  const std::string text = tempFile("text.png");
  std::ofstream(text) << "not an image\n";
  EXPECT_TRUE(hasError(withTerrain("{type: heightmap, image: " + text + keys), 12, 30,
                       "terrain[0].image", ": not a readable PNG image: "));
  const std::string thin = tempFile("thin.png");
  writeGreyPng(thin, 1, 3, {0, 1, 2}, false);
  EXPECT_TRUE(hasError(withTerrain("{type: heightmap, image: " + thin + keys), 12, 30,
                       "terrain[0].image", "a height map needs at least 2 x 2 pixels; " + thin +
                                               " has 1 x 3"));
  const std::string huge = tempFile("huge.png");
  writeGreyPng(huge, 2001, 2000, std::vector<std::uint16_t>(2001 * 2000, 0), false);
  EXPECT_TRUE(hasError(withTerrain("{type: heightmap, image: " + huge + keys), 12, 30,
                       "terrain[0].image",
                       ": it has 2001 x 2000 pixels, more than 4000000, the most samples a height "
                       "field may have: scale the image down and raise metres_per_pixel to match"));
  const std::string outside = tempFile("outside.png");
  writeGreyPng(outside, 2, 2, {0, 1, 2, 3}, false);
  EXPECT_TRUE(hasError(withTerrain("{type: heightmap, image: " + outside +
                                   ", origin: [5, 0], metres_per_pixel: 0.01, height_scale: 0.1}"),
                       12, 40 + static_cast<int>(outside.size()), "terrain[0].origin",
                       "does not overlap the arena"));
  for (const auto& file : {text, thin, huge, outside}) std::remove(file.c_str());
}

TEST(TerrainErrors, ObstaclesAreChecked) {
  EXPECT_TRUE(hasError(withObstacle("{shape: sphere, size: [1, 1, 1], position: [1, 0.5]}"), 12,
                       13, "obstacles[0].shape", "unknown value 'sphere'; valid: box, cylinder"));
  EXPECT_TRUE(hasError(withObstacle("{position: [1, 0.5]}"), 12, 5, "obstacles[0].size",
                       "missing required key 'size'"));
  EXPECT_TRUE(hasError(withObstacle("{shape: cylinder, size: [1, 1, 1], diameter: 0.1, height: 0.1, "
                                    "position: [1, 0.5]}"),
                       12, 23, "obstacles[0].size",
                       "unknown key 'size'; valid: name, shape, position, on, yaw, mass, friction, "
                       "colour, type, diameter, height"));
  EXPECT_TRUE(hasError(withObstacle("{shape: cylinder, diameter: 0.1, position: [1, 0.5]}"), 12, 5,
                       "obstacles[0].height", "missing required key 'height'"));
  EXPECT_TRUE(hasError(withObstacle("{size: [0.1, 0, 0.1], position: [1, 0.5]}"), 12, 18,
                       "obstacles[0].size[1]", "expected a value > 0, got 0"));
  EXPECT_TRUE(hasError(withObstacle("{size: [0.1, 0.1, 0.1], position: [2.5, 0.5]}"), 12, 39,
                       "obstacles[0].position", "the obstacle's centre must be inside the arena"));
  EXPECT_TRUE(hasError(withObstacle("{size: [0.1, 0.1, 0.1], position: [1, 0.5], mass: -1}"), 12,
                       55, "obstacles[0].mass", "expected a value >= 0, got -1"));
  EXPECT_TRUE(hasError(withObstacle("{size: [0.1, 0.1, 0.1], position: [1, 0.5], friction: -1}"),
                       12, 59, "obstacles[0].friction", "expected a value >= 0, got -1"));
  EXPECT_TRUE(hasError(withObstacle("{size: [0.1, 0.1, 0.1], position: [1, 0.5], colour: [2, 0, 0]}"),
                       12, 58, "obstacles[0].colour[0]", "expected a value in [0, 1], got 2"));
  const auto names = load(kDynamic +
                          "obstacles:\n"
                          "  - {size: [0.1, 0.1, 0.1], position: [1, 0.5]}\n"
                          "  - {name: obstacle0, size: [0.1, 0.1, 0.1], position: [1, 0.5]}\n");
  EXPECT_TRUE(hasError(names, 13, 12, "obstacles[1].name",
                       "name 'obstacle0' is already used by obstacles[0]"));
}

TEST(TerrainErrors, TerrainAndObstaclesNeedDynamicRobots) {
  const std::string step = "terrain:\n  - {type: step, stripe: [1, 1.2], height: 0.02}\n";
  // kMinimal's group has no level_of_detail: kinematic by default.
  EXPECT_TRUE(hasError(load(kMinimal + step), 5, 5, "robots[0]",
                       "the scenario has terrain, which needs level_of_detail: dynamic (the default "
                       "is kinematic; kinematic robots move on a flat floor and pass through "
                       "obstacles)"));
  std::string kinematic = kDynamic + step;
  kinematic.replace(kinematic.find("dynamic"), 7, "kinematic");
  EXPECT_TRUE(hasError(load(kinematic), 9, 22, "robots[0].level_of_detail",
                       "the scenario has terrain, which needs level_of_detail: dynamic (kinematic"));
  const std::string box = "obstacles:\n  - {size: [0.1, 0.1, 0.1], position: [1, 0.5]}\n";
  EXPECT_TRUE(hasError(load(kMinimal + box), 5, 5, "robots[0]",
                       "the scenario has obstacles, which need level_of_detail: dynamic"));
  EXPECT_TRUE(hasError(load(kMinimal + step + box), 5, 5, "robots[0]",
                       "the scenario has terrain and obstacles, which need level_of_detail"));
  // A parameter is checked at its final value.
  std::string parameter = kDynamic + "parameters: {lod: kinematic}\n" + step;
  parameter.replace(parameter.find("dynamic"), 7, "${lod}");
  EXPECT_TRUE(
      hasError(load(parameter), 9, 22, "robots[0].level_of_detail", "needs level_of_detail"));
  EXPECT_TRUE(hasError(load(kDynamic + "tier: abstract\n" + step), 13, 3, "terrain",
                       "the scenario has terrain, which needs tier: physics (the abstract tier "
                       "has no bodies)"));
  EXPECT_TRUE(hasError(load(kDynamic + "tier: abstract\n" + box), 13, 3, "obstacles",
                       "the scenario has obstacles, which need tier: physics"));
  // Without terrain, kinematic robots are fine; so is an empty list.
  EXPECT_TRUE(load(kMinimal + "terrain: []\nobstacles: []\n"));
}

}  // namespace
}  // namespace swarmsim::scenario
