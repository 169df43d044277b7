// The terrain and obstacles a scenario describes: each terrain type read
// into the world's definition, procedural bumps sampled, PNG height maps
// read the right way up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "scenario/terrain_reader.h"
#include "scenario/terrain_test_support.h"
#include "world/terrain.h"

namespace swarmsim::scenario {
namespace {

using testing::kDynamic;
using testing::loadValid;
using testing::tempFile;
using testing::testOptions;
using testing::writeGreyPng;
using testing::writePng;
using world::Vec2;

world::TerrainDefinition terrainOf(const std::string& items) {
  return loadValid(kDynamic + "terrain:\n" + items).world.terrain;
}

world::HeightField bumpsField(const std::string& keys) {
  const auto terrain = terrainOf("  - {type: bumps, " + keys + "}\n");
  EXPECT_EQ(terrain.height_fields.size(), 1u);
  return terrain.height_fields.empty() ? world::HeightField{} : terrain.height_fields[0];
}

TEST(Terrain, StepsRampsAndTroughsAreBoxes) {
  const auto terrain = terrainOf(
      "  - {type: step, rectangle: {min: [1.2, 0.1], max: [1.5, 0.5]}, height: 0.03}\n"
      "  - {type: ramp, stripe: [0.5, 1.0], from: 0, to: 0.03}\n"
      "  - {type: ramp, stripe: [0.5, 1.0], from: 0.01, to: 0, along: y}\n"
      "  - {type: trough, stripe: [1.6, 1.67], depth: 0.05}\n");
  ASSERT_EQ(terrain.steps.size(), 1u);
  EXPECT_EQ(terrain.steps[0].area.min, Vec2(1.2, 0.1));
  EXPECT_EQ(terrain.steps[0].area.max, Vec2(1.5, 0.5));
  EXPECT_EQ(terrain.steps[0].height, 0.03);
  ASSERT_EQ(terrain.ramps.size(), 2u);
  // A stripe spans the arena's whole extent in y.
  EXPECT_EQ(terrain.ramps[0].area.min, Vec2(0.5, 0));
  EXPECT_EQ(terrain.ramps[0].area.max, Vec2(1.0, 1));
  EXPECT_TRUE(terrain.ramps[0].along_x);
  EXPECT_EQ(terrain.ramps[0].from, 0);
  EXPECT_EQ(terrain.ramps[0].to, 0.03);
  EXPECT_FALSE(terrain.ramps[1].along_x);
  EXPECT_EQ(terrain.ramps[1].from, 0.01);
  ASSERT_EQ(terrain.troughs.size(), 1u);
  EXPECT_EQ(terrain.troughs[0].area.min, Vec2(1.6, 0));
  EXPECT_EQ(terrain.troughs[0].area.max, Vec2(1.67, 1));
  EXPECT_EQ(terrain.troughs[0].depth, 0.05);
  EXPECT_TRUE(terrain.height_fields.empty());
  // The ramp's `from` is at its low side.
  EXPECT_NEAR(world::groundHeight(terrain, {0.75, 0.5}), 0.015, 1e-12);
  EXPECT_NEAR(world::groundHeight(terrain, {1.63, 0.5}), -0.05, 1e-12);
}

TEST(Terrain, BumpsAreSampledOverTheirAreaWithinTheAmplitude) {
  const auto field = bumpsField("stripe: [0.5, 1.5], amplitude: 0.02, wavelength: 0.12, seed: 3");
  // Default spacing: min(0.01, wavelength / 4); samples on the edges included.
  EXPECT_EQ(field.origin, Vec2(0.5, 0));
  EXPECT_DOUBLE_EQ(field.spacing, 0.01);
  EXPECT_EQ(field.columns, 101);
  EXPECT_EQ(field.rows, 101);
  ASSERT_EQ(field.heights.size(), 101u * 101u);
  const auto [low, high] = std::minmax_element(field.heights.begin(), field.heights.end());
  EXPECT_GE(*low, 0.0f);
  EXPECT_LE(*high, 0.02f);
  EXPECT_GT(*high, 0.01f) << "value noise should reach well up into the amplitude";
}

TEST(Terrain, BumpsTaperToTheFloorAtTheirEdges) {
  const double amplitude = 0.02, wavelength = 0.12, spacing = 0.01;
  const auto field = bumpsField("rectangle: {min: [0.2, 0.2], max: [1.2, 0.8]}, amplitude: 0.02, "
                                "wavelength: 0.12, spacing: 0.01");
  ASSERT_EQ(field.columns, 101);
  ASSERT_EQ(field.rows, 61);
  const auto at = [&](int column, int row) { return field.heights[row * field.columns + column]; };
  // One sample in from an edge the taper is smoothstep(spacing / (wavelength / 2)).
  const double t = spacing / (wavelength / 2), first = amplitude * t * t * (3 - 2 * t);
  for (int column = 0; column < field.columns; ++column) {
    EXPECT_EQ(at(column, 0), 0.0f);
    EXPECT_EQ(at(column, field.rows - 1), 0.0f);
    EXPECT_LE(at(column, 1), first + 1e-9);
    EXPECT_LE(at(column, field.rows - 2), first + 1e-9);
  }
  for (int row = 0; row < field.rows; ++row) {
    EXPECT_EQ(at(0, row), 0.0f);
    EXPECT_EQ(at(field.columns - 1, row), 0.0f);
    EXPECT_LE(at(1, row), first + 1e-9);
  }
  // Further in than wavelength / 2, nothing is tapered: some samples come near the amplitude.
  float inner = 0;
  for (int row = 6; row < field.rows - 6; ++row)
    for (int column = 6; column < field.columns - 6; ++column) inner = std::max(inner, at(column, row));
  EXPECT_GT(inner, 0.5 * amplitude);
}

TEST(Terrain, BumpsAreDeterministicFromTheirSeed) {
  const std::string keys = "stripe: [0, 1], amplitude: 0.02, wavelength: 0.1, spacing: 0.02, seed: ";
  const auto a = bumpsField(keys + "3"), same = bumpsField(keys + "3"), other = bumpsField(keys + "4");
  EXPECT_EQ(a.heights, same.heights);
  ASSERT_EQ(a.heights.size(), other.heights.size());
  EXPECT_NE(a.heights, other.heights);
  // Without a seed: seed 1.
  EXPECT_EQ(bumpsField("stripe: [0, 1], amplitude: 0.02, wavelength: 0.1, spacing: 0.02").heights,
            bumpsField(keys + "1").heights);
  // The loader samples as sampleBumps does, which gives the same values on
  // every platform: these are pinned, so that a change of generator shows.
  Bumps bumps;
  bumps.amplitude = 1;
  bumps.wavelength = 0.1;
  bumps.spacing = 0.02;
  bumps.seed = 3;
  const auto direct = sampleBumps({{0, 0}, {1, 1}}, bumps);
  EXPECT_EQ(direct.columns, a.columns);
  for (std::size_t k = 0; k < a.heights.size(); ++k)
    EXPECT_FLOAT_EQ(a.heights[k], static_cast<float>(0.02 * direct.heights[k]));
  const auto at = [&](int column, int row) { return direct.heights[row * direct.columns + column]; };
  EXPECT_FLOAT_EQ(at(5, 5), 0.158890083f);  // a lattice node, wavelength / spacing samples in
  EXPECT_FLOAT_EQ(at(10, 10), 0.758081019f);
  EXPECT_FLOAT_EQ(at(25, 25), 0.655943394f);
  EXPECT_FLOAT_EQ(at(13, 7), 0.553793311f);
}

TEST(Terrain, BumpsSpacingIsAdjustedToSpanTheAreaExactlyInX) {
  // 1.003 m / 0.01 m: 100 intervals of 0.01003 m. In y, 1 m / 0.01003 m
  // rounds to 100 intervals too, so the field reaches y = 1.003.
  const auto field = bumpsField("rectangle: {min: [0, 0], max: [1.003, 1]}, amplitude: 0.01, "
                                "wavelength: 0.1, spacing: 0.01");
  EXPECT_EQ(field.columns, 101);
  EXPECT_EQ(field.rows, 101);
  EXPECT_DOUBLE_EQ(field.spacing, 0.01003);
  EXPECT_DOUBLE_EQ(field.bounds().max.x(), 1.003);
  EXPECT_DOUBLE_EQ(field.bounds().max.y(), 1.003);
  // A short wavelength makes the default spacing a quarter of it.
  EXPECT_DOUBLE_EQ(bumpsField("stripe: [0, 1], amplitude: 0.01, wavelength: 0.02").spacing, 0.005);
}

// A height map 3 pixels wide, 2 high: the top row is the highest y.
TEST(Terrain, HeightMapTopRowIsTheHighestY) {
  const std::string image = tempFile("sixteen.png");
  writeGreyPng(image, 3, 2, {0, 32768, 65535, 100, 200, 300}, true);
  const auto terrain = terrainOf("  - {type: heightmap, image: " + image +
                                 ", origin: [1, 0.2], metres_per_pixel: 0.1, height_scale: 0.03}\n");
  std::remove(image.c_str());
  ASSERT_EQ(terrain.height_fields.size(), 1u);
  const auto& field = terrain.height_fields[0];
  EXPECT_EQ(field.origin, Vec2(1, 0.2));
  EXPECT_EQ(field.spacing, 0.1);
  EXPECT_EQ(field.columns, 3);
  EXPECT_EQ(field.rows, 2);
  const auto height = [](double value) { return static_cast<float>(value * 0.03 / 65535); };
  const std::vector<float> expected{height(100), height(200), height(300),
                                    0,           height(32768), height(65535)};
  EXPECT_EQ(field.heights, expected);
  // The picture's top right corner is the field's highest x and y.
  EXPECT_NEAR(world::groundHeight(terrain, {1.2, 0.3}), 0.03, 1e-7);
  EXPECT_NEAR(world::groundHeight(terrain, {1.0, 0.3}), 0, 1e-7);
}

TEST(Terrain, HeightMapPathIsRelativeToTheScenarioFile) {
  const std::string image = tempFile("eight.png");
  writeGreyPng(image, 2, 2, {255, 51, 0, 102}, false);
  const std::string name = image.substr(image.rfind('/') + 1);
  std::string text = kDynamic + "terrain:\n  - {type: heightmap, image: " + name +
                     ", metres_per_pixel: 0.5, height_scale: 0.01}\n";
  text.replace(text.find("tiny.urdf"), 9, SWARMSIM_TEST_DATA "/scenario/tiny.urdf");
  const auto result = loadScenarioText(text, ::testing::TempDir() + "scenario.yaml", testOptions());
  std::remove(image.c_str());
  ASSERT_TRUE(result) << formatAll(result.errors());
  const auto& field = result->world.terrain.height_fields.at(0);
  EXPECT_EQ(field.origin, Vec2(0, 0));  // the default
  const auto height = [](double value) { return static_cast<float>(value * 0.01 / 255); };
  EXPECT_EQ(field.heights, (std::vector<float>{0, height(102), height(255), height(51)}));
}

TEST(Terrain, ColourAndAlphaHeightMapsAreReadAsGrey) {
  const std::string rgb = tempFile("rgb.png"), ga = tempFile("ga.png");
  // A grey pixel keeps its value; a coloured one becomes its luminance.
  writePng(rgb, 2, 2, PNG_FORMAT_RGB,
           std::vector<std::uint8_t>{255, 255, 255, 255, 0, 0, 0, 0, 0, 0, 0, 255}.data());
  writePng(ga, 2, 2, PNG_FORMAT_GA, std::vector<std::uint8_t>{255, 0, 51, 255, 0, 9, 0, 200}.data());
  const auto terrain = terrainOf(
      "  - {type: heightmap, image: " + rgb + ", metres_per_pixel: 0.5, height_scale: 1}\n"
      "  - {type: heightmap, image: " + ga + ", metres_per_pixel: 0.5, height_scale: 1}\n");
  std::remove(rgb.c_str());
  std::remove(ga.c_str());
  ASSERT_EQ(terrain.height_fields.size(), 2u);
  // Bottom row first: black, blue (0.0722 * 255 = 18.4, stored as 18); then white, red (54).
  const auto height = [](double value) { return static_cast<float>(value / 255); };
  EXPECT_EQ(terrain.height_fields[0].heights, (std::vector<float>{0, height(18), 1, height(54)}));
  // Alpha is dropped.
  EXPECT_EQ(terrain.height_fields[1].heights, (std::vector<float>{0, 0, 1, height(51)}));
}

TEST(Terrain, ObstaclesAreBoxesOrCylinders) {
  const auto s = loadValid(
      kDynamic +
      "obstacles:\n"
      "  - {name: crate, shape: box, size: [0.1, 0.2, 0.1], position: [1, 0.5], yaw: 0.3, "
      "mass: 0.3, friction: 0.4, colour: [0.6, 0.4, 0.2]}\n"
      "  - {shape: cylinder, diameter: 0.1, height: 0.15, position: [1.5, 0.5], mass: 0}\n"
      "  - {size: [0.05, 0.05, 0.05], position: [0.3, 0.3]}\n");
  ASSERT_EQ(s.world.obstacles.size(), 3u);
  const auto& crate = s.world.obstacles[0];
  EXPECT_EQ(crate.name, "crate");
  EXPECT_FALSE(crate.cylinder);
  EXPECT_EQ(crate.size, world::Vec3(0.1, 0.2, 0.1));
  EXPECT_EQ(crate.position, Vec2(1, 0.5));
  EXPECT_EQ(crate.yaw, 0.3);
  EXPECT_EQ(crate.mass, 0.3);
  EXPECT_EQ(crate.friction, 0.4);
  ASSERT_TRUE(crate.colour);
  EXPECT_EQ(*crate.colour, world::Vec3(0.6, 0.4, 0.2));
  const auto& post = s.world.obstacles[1];
  EXPECT_EQ(post.name, "obstacle1");
  EXPECT_TRUE(post.cylinder);
  EXPECT_EQ(post.size, world::Vec3(0.1, 0.1, 0.15));
  EXPECT_EQ(post.mass, 0);
  const auto& plain = s.world.obstacles[2];
  EXPECT_EQ(plain.name, "obstacle2");
  EXPECT_FALSE(plain.cylinder);
  EXPECT_EQ(plain.yaw, 0);
  EXPECT_EQ(plain.mass, 0.5);
  EXPECT_EQ(plain.friction, 0.5);
  EXPECT_FALSE(plain.colour);
  EXPECT_TRUE(s.world.terrain.empty());
}

TEST(Terrain, DynamicRobotsMayBeAParameter) {
  std::string text = kDynamic + "parameters: {lod: kinematic}\n"
                                "terrain:\n  - {type: step, stripe: [1, 1.2], height: 0.02}\n";
  text.replace(text.find("level_of_detail: dynamic"), 24, "level_of_detail: ${lod}");
  auto options = testOptions();
  options.parameters = {{"lod", "dynamic"}};
  EXPECT_EQ(loadValid(text, options).world.terrain.steps.size(), 1u);
}

}  // namespace
}  // namespace swarmsim::scenario
