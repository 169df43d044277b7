// Physical facts of the flying body (eye-bot): it takes off, holds an
// altitude, flies to a point at its speed limit, falls with its rotors off,
// hangs from a ferromagnetic ceiling by its magnet and nowhere else, and
// drains its battery far faster flying than hanging.
#include <gtest/gtest.h>

#include <cmath>

#include "world/world.h"
#include "world_test_support.h"

namespace swarmsim::world {
namespace {

using testing::eyeBot;
using testing::flyTo;
using testing::stepFor;

constexpr double kCeiling = 2.0;  // m

WorldDefinition hall(bool ferromagnetic = true) {
  WorldDefinition d = testing::squareArena(6);
  d.ceiling.present = true;
  d.ceiling.height = kCeiling;
  d.ceiling.all_ferromagnetic = false;
  if (ferromagnetic) d.ceiling.ferromagnetic.push_back(Polygon::rectangle({0, 0}, {6, 6}));
  d.physics.two_friction_directions = false;  // no dynamic wheeled bodies: as a scenario prepares it
  return d;
}

double tilt(const World& w, BodyId id) { return std::acos((w.orientation(id) * Vec3::UnitZ()).z()); }

TEST(Flight, TakesOffAndHoldsItsAltitudeLevel) {
  World w(hall());
  const BodyId id = w.addRobot(eyeBot(), {3, 3, 0});
  EXPECT_NEAR(w.position(id).z(), 0, 0.01);  // standing on the floor
  w.part<FlightControl>(id)->setTarget(flyTo({3, 3, 1}));
  stepFor(w, 10);
  EXPECT_NEAR(w.position(id).z(), 1, 0.03);
  EXPECT_NEAR(w.part<FlightControl>(id)->state().altitude, 1, 0.03);
  EXPECT_LT(w.part<FlightControl>(id)->state().velocity.norm(), 0.02);
  EXPECT_LT(tilt(w, id), 0.01);
  // Holding it, the rotor carries the weight.
  EXPECT_NEAR(w.part<FlightControl>(id)->state().thrust, 9.81, 0.1);
  stepFor(w, 20);
  EXPECT_NEAR(w.position(id).z(), 1, 0.01);
  EXPECT_NEAR(w.position(id).x(), 3, 0.01);
}

// 3 m at the controller's 0.5 m/s limit: about 6 s plus the approach.
TEST(Flight, FliesToAPointNoFasterThanItsLimitAndTurnsToItsHeading) {
  World w(hall());
  const BodyId id = w.addRobot(eyeBot(), {1, 3, 0});
  w.part<FlightControl>(id)->setTarget(flyTo({1, 3, 1}));
  stepFor(w, 6);
  w.part<FlightControl>(id)->setTarget(flyTo({4, 3, 1}, M_PI / 2));
  double fastest = 0, arrived = -1;
  for (int i = 0; i < 100; ++i) {
    w.step();
    const Vec3 v = w.part<FlightControl>(id)->state().velocity;
    fastest = std::max(fastest, std::hypot(v.x(), v.y()));
    if (arrived < 0 && (w.position(id) - Vec3(4, 3, 1)).norm() < 0.05) arrived = (i + 1) * 0.2;
  }
  EXPECT_LT(fastest, 0.5 * 1.05);
  EXPECT_GT(fastest, 0.45);  // it did reach its cruising speed
  EXPECT_GT(arrived, 6);
  EXPECT_LT(arrived, 12);
  EXPECT_NEAR(w.pose(id).yaw, M_PI / 2, 0.02);
  EXPECT_NEAR(w.position(id).z(), 1, 0.03);
}

TEST(Flight, FallsWithItsRotorsOff) {
  World w(hall());
  const BodyId id = w.addRobot(eyeBot(), {3, 3, 0});
  w.part<FlightControl>(id)->setTarget(flyTo({3, 3, 1.5}));
  stepFor(w, 10);
  w.part<FlightControl>(id)->setTarget(FlightTarget{});
  w.step();  // 0.2 s: the rotor spins down over its 0.1 s lag
  EXPECT_LT(w.position(id).z(), 1.45);
  stepFor(w, 1.0);  // free fall from 1.5 m takes 0.55 s
  EXPECT_LT(w.position(id).z(), 0.02);
}

// Up to the ceiling with the magnet on, then rotors off: it hangs there.
double hangFromCeiling(World& w, BodyId id) {
  w.part<FlightControl>(id)->setMagnet(true);
  w.part<FlightControl>(id)->setTarget(flyTo({3, 3, 1}));
  stepFor(w, 8);
  w.part<FlightControl>(id)->setTarget(flyTo({3, 3, kCeiling}));  // above where its top meets the ceiling
  double waited = 0;
  while (!w.part<FlightControl>(id)->state().attached && waited < 20) {
    w.step();
    waited += 0.2;
  }
  w.part<FlightControl>(id)->setTarget(FlightTarget{});
  return waited;
}

TEST(Flight, HangsFromAFerromagneticCeilingWithItsRotorsOff) {
  World w(hall());
  const BodyId id = w.addRobot(eyeBot(), {3, 3, 0});
  EXPECT_LT(hangFromCeiling(w, id), 20);
  ASSERT_TRUE(w.part<FlightControl>(id)->state().attached);
  stepFor(w, 60);
  EXPECT_TRUE(w.part<FlightControl>(id)->state().attached);
  EXPECT_NEAR(w.position(id).z(), kCeiling - 0.566, 0.02);
  EXPECT_LT(w.part<FlightControl>(id)->state().thrust, 0.01);
  // Switched off, the magnet lets it fall at g: over the first 0.2 s air
  // drag takes 4 % off the drop and the 100 Hz integrator adds 5 %.
  w.part<FlightControl>(id)->setMagnet(false);
  const double hanging_at = w.position(id).z();
  w.step();
  EXPECT_NEAR(hanging_at - w.position(id).z(), 0.5 * 9.81 * 0.2 * 0.2, 0.01);
  stepFor(w, 1.3);
  EXPECT_FALSE(w.part<FlightControl>(id)->state().attached);
  EXPECT_LT(w.position(id).z(), 0.02);
}

TEST(Flight, TheMagnetHoldsNothingWhereTheCeilingIsNotFerromagnetic) {
  World w(hall(/*ferromagnetic=*/false));
  const BodyId id = w.addRobot(eyeBot(), {3, 3, 0});
  hangFromCeiling(w, id);
  EXPECT_FALSE(w.part<FlightControl>(id)->state().attached);
  stepFor(w, 3);
  EXPECT_LT(w.position(id).z(), 0.02);
}

TEST(Flight, AMagnetWeakerThanTheWeightCannotHoldIt) {
  World w(hall());
  BodySpec weak = eyeBot();
  weak.flight.magnet_force = 5;  // N, under its 9.8 N weight
  const BodyId id = w.addRobot(weak, {3, 3, 0});
  hangFromCeiling(w, id);
  stepFor(w, 3);
  EXPECT_FALSE(w.part<FlightControl>(id)->state().attached);
  EXPECT_LT(w.position(id).z(), 0.02);
}

// 120 W flying against 20 W hanging: 20 minutes against 2 hours.
TEST(Flight, FlyingDrainsTheBatterySixTimesFasterThanHanging) {
  World w(hall());
  const BodyId id = w.addRobot(eyeBot(), {3, 3, 0});
  w.part<FlightControl>(id)->setTarget(flyTo({3, 3, 1}));
  stepFor(w, 10);
  const double before_hover = w.part<FlightControl>(id)->state().battery;
  stepFor(w, 10);
  const double hovering = (before_hover - w.part<FlightControl>(id)->state().battery) / 10;  // W
  hangFromCeiling(w, id);
  stepFor(w, 2);  // the rotor spins down
  const double before_hang = w.part<FlightControl>(id)->state().battery;
  stepFor(w, 10);
  const double hanging = (before_hang - w.part<FlightControl>(id)->state().battery) / 10;
  EXPECT_NEAR(hovering, 120, 3);
  EXPECT_NEAR(hanging, 20, 0.5);
  const double capacity = eyeBot().flight.battery;
  EXPECT_NEAR(capacity / hovering / 60, 20, 1);   // minutes of flight
  EXPECT_NEAR(capacity / hanging / 3600, 2, 0.1);  // hours on the ceiling
}

TEST(Flight, AnEmptyBatteryDropsIt) {
  World w(hall());
  BodySpec small = eyeBot();
  small.flight.battery = 1500;  // J: about 12 s at 120 W
  const BodyId id = w.addRobot(small, {3, 3, 0});
  w.part<FlightControl>(id)->setTarget(flyTo({3, 3, 1}));
  stepFor(w, 8);
  EXPECT_NEAR(w.position(id).z(), 1, 0.05);
  stepFor(w, 8);
  EXPECT_EQ(w.part<FlightControl>(id)->state().battery, 0);
  EXPECT_LT(w.position(id).z(), 0.02);
}

TEST(Flight, SameStepsSameFlight) {
  const auto fly = [] {
    World w(hall());
    const BodyId id = w.addRobot(eyeBot(), {1, 1, 0.3});
    w.part<FlightControl>(id)->setTarget(flyTo({4, 5, 1.2}, 2.0));
    stepFor(w, 12);
    return std::make_pair(w.position(id), w.orientation(id).coeffs().eval());
  };
  const auto a = fly(), b = fly();
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
}

// A foot-bot's proximity ring sees a flying body only at its own height.
TEST(Flight, ARobotOnTheFloorSeesAFlyingBodyOnlyWhenItIsLow) {
  World w(hall());
  const BodyId footbot = w.addRobot(testing::sbotBody(), {2.5, 3, 0});
  const BodyId eyebot = w.addRobot(eyeBot(), {3, 3, 0});
  const std::vector<Vec2> ahead{{1, 0}};
  const std::vector<BodyId> candidates{eyebot};
  double distance = 0;
  w.rimRayDistances(footbot, 0.05, ahead, 0.5, candidates, {&distance, 1});
  EXPECT_NEAR(distance, 0.5 - 0.058 - 0.25, 0.01);  // standing on the floor
  w.part<FlightControl>(eyebot)->setTarget(flyTo({3, 3, 1}));
  stepFor(w, 8);
  w.rimRayDistances(footbot, 0.05, ahead, 0.5, candidates, {&distance, 1});
  EXPECT_EQ(distance, 0.5);
}

}  // namespace
}  // namespace swarmsim::world
