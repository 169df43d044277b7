// The ceiling a scenario describes: its height, and which of it is
// ferromagnetic (all of it, given regions, or none).
#include <gtest/gtest.h>

#include "scenario/scenario_test_support.h"

namespace swarmsim::scenario {
namespace {

using testing::kMinimal;
using testing::loadValid;
using testing::testOptions;

TEST(Ceiling, WithoutTheKeyThereIsNone) {
  const auto ceiling = loadValid(kMinimal).world.ceiling;
  EXPECT_FALSE(ceiling.present);
  EXPECT_FALSE(ceiling.ferromagneticAt({1, 0.5}));
}

TEST(Ceiling, WithoutRegionsAllOfItIsFerromagnetic) {
  const auto ceiling = loadValid(kMinimal + "ceiling: {height: 2.5}\n").world.ceiling;
  EXPECT_TRUE(ceiling.present);
  EXPECT_EQ(ceiling.height, 2.5);
  EXPECT_TRUE(ceiling.all_ferromagnetic);
  EXPECT_TRUE(ceiling.ferromagnetic.empty());
  EXPECT_TRUE(ceiling.ferromagneticAt({0.1, 0.1}));
  EXPECT_TRUE(ceiling.ferromagneticAt({1.9, 0.9}));
}

TEST(Ceiling, RegionsAreRectanglesStripesAndPolygons) {
  const auto ceiling = loadValid(kMinimal +
                                 "ceiling:\n"
                                 "  height: 2.5\n"
                                 "  ferromagnetic:\n"
                                 "    - {rectangle: {min: [0.2, 0.2], max: [0.6, 0.8]}}\n"
                                 "    - {stripe: [1.5, 2]}\n"
                                 "    - {polygon: [[1, 0], [1.4, 0], [1.2, 0.4]]}\n")
                           .world.ceiling;
  EXPECT_TRUE(ceiling.present);
  EXPECT_EQ(ceiling.height, 2.5);
  EXPECT_FALSE(ceiling.all_ferromagnetic);
  ASSERT_EQ(ceiling.ferromagnetic.size(), 3u);
  EXPECT_TRUE(ceiling.ferromagneticAt({0.4, 0.5}));   // the rectangle
  EXPECT_TRUE(ceiling.ferromagneticAt({1.8, 0.9}));   // the stripe, across the arena
  EXPECT_TRUE(ceiling.ferromagneticAt({1.2, 0.1}));   // the triangle
  EXPECT_FALSE(ceiling.ferromagneticAt({0.1, 0.5}));  // beside the rectangle
  EXPECT_FALSE(ceiling.ferromagneticAt({1.0, 0.5}));  // between them
  EXPECT_FALSE(ceiling.ferromagneticAt({1.2, 0.8}));  // above the triangle's tip
}

TEST(Ceiling, ACircleRegionIsTheDiscItNames) {
  const auto ceiling = loadValid(kMinimal +
                                 "ceiling:\n"
                                 "  height: 2.5\n"
                                 "  ferromagnetic:\n"
                                 "    - {circle: {centre: [1, 0.5], radius: 0.3}}\n")
                           .world.ceiling;
  ASSERT_EQ(ceiling.ferromagnetic.size(), 1u);
  EXPECT_NEAR(ceiling.ferromagnetic[0].area(), 3.14159265 * 0.09, 0.003 * 0.2827);
  EXPECT_TRUE(ceiling.ferromagneticAt({1, 0.5}));
  EXPECT_TRUE(ceiling.ferromagneticAt({1.29, 0.5}));
  EXPECT_TRUE(ceiling.ferromagneticAt({1.2, 0.7}));    // 0.283 m from the centre
  EXPECT_FALSE(ceiling.ferromagneticAt({1.22, 0.72}));  // 0.311 m
}

TEST(Ceiling, AnEmptyListMakesNoneOfItFerromagnetic) {
  const auto ceiling =
      loadValid(kMinimal + "ceiling: {height: 2.5, ferromagnetic: []}\n").world.ceiling;
  EXPECT_TRUE(ceiling.present);
  EXPECT_FALSE(ceiling.all_ferromagnetic);
  EXPECT_FALSE(ceiling.ferromagneticAt({1, 0.5}));
}

TEST(Ceiling, ValuesTakeParameters) {
  const std::string text = kMinimal +
                           "parameters: {top: 2.5, edge: 0.6}\n"
                           "ceiling:\n"
                           "  height: ${top}\n"
                           "  ferromagnetic: [{rectangle: {min: [0, 0], max: [\"${edge}\", 1]}}]\n";
  const auto s = loadValid(text);
  EXPECT_EQ(s.world.ceiling.height, 2.5);
  EXPECT_TRUE(s.world.ceiling.ferromagneticAt({0.5, 0.5}));
  EXPECT_FALSE(s.world.ceiling.ferromagneticAt({0.7, 0.5}));
  // What was run loads again to the same ceiling.
  EXPECT_EQ(loadValid(s.resolved_yaml).world.ceiling.height, 2.5);
  auto options = testOptions();
  options.parameters = {{"top", "4"}, {"edge", "1.5"}};
  const auto overridden = loadValid(text, options).world.ceiling;
  EXPECT_EQ(overridden.height, 4);
  EXPECT_TRUE(overridden.ferromagneticAt({1.4, 0.5}));
}

}  // namespace
}  // namespace swarmsim::scenario
