// Each built-in sensor against known geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "sensor_bench.h"

namespace swarmsim::robots {
namespace {

using testing::Bench;
using testing::makeSensor;
using world::BodyId;
using world::Polygon;
using world::WorldDefinition;

WorldDefinition square(double side) {
  WorldDefinition d;
  d.arena.outline = Polygon::rectangle({0, 0}, {side, side});
  return d;
}

TEST(ProximityRing, AWallAtAKnownDistanceGivesTheDocumentedReading) {
  Bench bench(square(2));
  const BodyId robot = bench.add(2 - 0.058 - 0.05, 1, 0);  // 5 cm from the wall
  const auto sensor = makeSensor("proximity_ring", {{"count", "4"}, {"range", "0.15"}});
  const auto r = bench.read(*sensor, robot);
  ASSERT_EQ(r.proximity.size(), 4u);
  EXPECT_NEAR(r.proximity[0].value, 1 - 0.05 / 0.15, 1e-9);  // front
  EXPECT_EQ(r.proximity[1].value, 0);                        // left: nothing
  EXPECT_NEAR(r.proximity[1].angle, M_PI / 2, 1e-12);
}

TEST(ProximityRing, NoiseStaysWithinTenPercentOfTheReading) {
  Bench bench(square(2));
  bench.noise = 0.1;
  const BodyId robot = bench.add(2 - 0.058 - 0.075, 1, 0);
  const auto sensor = makeSensor("proximity_ring", {{"count", "1"}, {"range", "0.15"}});
  double sum = 0;
  const int samples = 2000;
  for (int i = 0; i < samples; ++i) {
    const double v = bench.read(*sensor, robot).proximity[0].value;
    ASSERT_GE(v, 0.5 * 0.9 - 1e-12);
    ASSERT_LE(v, 0.5 * 1.1 + 1e-12);
    sum += v;
  }
  EXPECT_NEAR(sum / samples, 0.5, 0.005);
}

TEST(LightRing, ALightBehindTheRobotReadsOnTheRearSensors) {
  WorldDefinition d = square(4);
  d.lights.push_back({{0.5, 2, 0.1}, 1.0});
  Bench bench(d);
  const BodyId robot = bench.add(2, 2, 0);  // facing +x, light behind
  const auto sensor = makeSensor("light_ring", {{"count", "8"}, {"range", "5"}, {"height", "0.1"}});
  const auto r = bench.read(*sensor, robot);
  ASSERT_EQ(r.light.size(), 8u);
  EXPECT_EQ(r.light[0].value, 0);  // front
  EXPECT_EQ(r.light[2].value, 0);  // left: at 90 deg, grazing
  EXPECT_GT(r.light[4].value, 0);  // rear
  const double d_rear = 2 - 0.058 - 0.5;
  EXPECT_NEAR(r.light[4].value, 1.0 / (1 + d_rear * d_rear), 1e-9);
  EXPECT_GT(r.light[4].value, r.light[3].value);
}

TEST(LightRing, ALightBeyondRangeIsNotSensed) {
  WorldDefinition d = square(8);
  d.lights.push_back({{7.9, 1, 0.1}, 1.0});
  Bench bench(d);
  const BodyId robot = bench.add(1, 1, 0);
  const auto sensor = makeSensor("light_ring", {{"range", "5"}});
  for (const auto& reading : bench.read(*sensor, robot).light) EXPECT_EQ(reading.value, 0);
}

TEST(GroundSensors, ReadTheZoneUnderThem) {
  WorldDefinition d = square(2);
  d.zones.push_back({"nest", world::ZoneRole::nest, 0.25, Polygon::rectangle({1, 0}, {2, 2}), {}, ""});
  Bench bench(d);
  const BodyId robot = bench.add(1, 1, 0);  // front sensors over the nest, rear ones not
  const auto sensor = makeSensor("ground_sensors", {{"count", "4"}, {"offset", "0.04"}});
  const auto r = bench.read(*sensor, robot);
  ASSERT_EQ(r.ground.size(), 4u);
  EXPECT_EQ(r.ground[0].value, 0.25);  // front-left
  EXPECT_EQ(r.ground[1].value, 1.0);   // rear-left
  EXPECT_EQ(r.ground[2].value, 1.0);   // rear-right
  EXPECT_EQ(r.ground[3].value, 0.25);  // front-right
}

TEST(OmnidirectionalCamera, SeesLitRobotsInRangeWithAngleAndDistance) {
  Bench bench(square(4));
  const BodyId me = bench.add(2, 2, M_PI / 2);
  const BodyId lit = bench.add(2.3, 2, 0);
  bench.add(1.8, 2, 0);                      // unlit: invisible
  const BodyId far = bench.add(2, 3, 0);     // 1 m away: out of range
  bench.signals[lit].leds = colours::red;
  bench.signals[far].leds = colours::blue;
  const auto sensor = makeSensor("omnidirectional_camera", {{"range", "0.6"}});
  const auto r = bench.read(*sensor, me);
  ASSERT_EQ(r.camera.size(), 1u);
  EXPECT_EQ(r.camera[0].colour, colours::red);
  EXPECT_NEAR(r.camera[0].angle, -M_PI / 2, 1e-12);  // to the right of a robot facing +y
  EXPECT_NEAR(r.camera[0].distance, 0.3, 1e-12);
}

TEST(OmnidirectionalCamera, WallsBlockTheView) {
  WorldDefinition d;
  d.arena.outline = Polygon{{{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}};  // an L
  Bench bench(d);
  const BodyId me = bench.add(0.8, 0.8, 0);
  const BodyId hidden = bench.add(1.1, 1.5, 0);   // around the inner corner
  const BodyId visible = bench.add(1.5, 0.8, 0);  // same corridor
  bench.signals[hidden].leds = colours::red;
  bench.signals[visible].leds = colours::green;
  const auto sensor = makeSensor("omnidirectional_camera", {{"range", "1.0"}});
  const auto r = bench.read(*sensor, me);
  ASSERT_EQ(r.camera.size(), 1u);
  EXPECT_EQ(r.camera[0].colour, colours::green);
}

TEST(RangeAndBearing, ReceivesEmittersInLineOfSightWithTheirMessages) {
  WorldDefinition d;
  d.arena.outline = Polygon{{{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 2}, {0, 2}}};  // an L
  Bench bench(d);
  const BodyId me = bench.add(1, 1, 0);
  const BodyId friendly = bench.add(1, 1.5, 0);
  const BodyId hidden = bench.add(3, 3.5, 0);  // behind the inner corner
  const auto emitter = testing::makeActuator("range_and_bearing", {});
  for (BodyId b : {friendly, hidden}) {
    Commands c;
    c.send_message = true;
    c.message[0] = static_cast<std::uint8_t>(40 + b);
    bench.apply(*emitter, b, c);
  }
  const auto sensor = makeSensor("range_and_bearing", {{"range", "3"}});
  const auto r = bench.read(*sensor, me);
  ASSERT_EQ(r.range_and_bearing.size(), 1u);
  EXPECT_NEAR(r.range_and_bearing[0].range, 0.5, 1e-12);  // receiver and emitter equally high
  EXPECT_NEAR(r.range_and_bearing[0].bearing, M_PI / 2, 1e-12);
  EXPECT_EQ(r.range_and_bearing[0].elevation, 0);
  EXPECT_EQ(r.range_and_bearing[0].data[0], 40 + friendly);
}

TEST(DeviceRegistry, RejectsBadParametersWithAClearMessage) {
  const auto* ring = builtinDevices().sensors.find("proximity_ring");
  ASSERT_NE(ring, nullptr);
  const auto errors = ring->check({{"count", "0"}, {"colour", "red"}, {"range", "abc"}});
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_NE(errors[0].message.find("outside"), std::string::npos);
  EXPECT_NE(errors[1].message.find("unknown parameter 'colour'"), std::string::npos);
  EXPECT_NE(errors[2].message.find("expected a number"), std::string::npos);
}

}  // namespace
}  // namespace swarmsim::robots
