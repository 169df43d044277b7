// Fault events: each changes what the struck robot's controller sees or can
// do, and nothing else. Every test runs the same scenario twice, with the
// fault and without, and compares the two runs robot by robot.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

using testing::prepareText;

// Four foot-bots homing on a light at 0.1 m/s, 3 m away, in a wide empty
// arena; the fault (an item of `events:`) fires at 2 s, before step 10.
std::string withFault(const std::string& fault, const std::string& level_of_detail,
                      const std::string& params) {
  std::string text = R"(name: faults
seed: 3
control_steps: 100
physics: {control_step: 0.2}
arena: {rectangle: [6, 4]}
lights:
  - {position: [5.5, 2, 0.3], intensity: 1.0}
robots:
  - group: footbots
    model: footbot_study
    count: 4
    placement: {stripe: [0.3, 1.5]}
    level_of_detail: )" + level_of_detail + R"(
    controller: {name: homing, params: )" + params + R"(}
)";
  if (!fault.empty()) text += "events:\n  - {at: 2, " + fault + "}\n";
  return text;
}

struct Twins {
  std::unique_ptr<Simulation> faulty, sound;
};

// Both runs stepped to `steps`.
Twins run(const std::string& fault, long steps, const std::string& level_of_detail = "kinematic",
          const std::string& params = "{}") {
  Twins t;
  for (auto* s : {&t.faulty, &t.sound}) {
    auto created = Simulation::create(
        prepareText(withFault(s == &t.faulty ? fault : "", level_of_detail, params)));
    EXPECT_TRUE(created.ok()) << formatAll(created.errors());
    if (!created) return t;
    *s = std::move(*created);
    while ((*s)->stepsDone() < steps) (*s)->step();
  }
  return t;
}

const robots::ReadingBuffers& readings(const Simulation& s, long id) { return s.robots()[id].buffers; }

std::vector<double> lightValues(const Simulation& s, long id) {
  std::vector<double> values;
  for (const auto& r : readings(s, id).light) values.push_back(r.value);
  return values;
}

// Robots other than 1 sense exactly what they sense in the sound run, and
// stand where they stand in it. Checked soon after the fault: later, robot
// 1 moving otherwise changes what the others see (it shades the light) and
// where they can drive.
void expectOthersUntouched(const Twins& t) {
  for (long id : {0, 2, 3}) {
    EXPECT_EQ(lightValues(*t.faulty, id), lightValues(*t.sound, id)) << "robot " << id;
    EXPECT_EQ(t.faulty->world().pose(id).x, t.sound->world().pose(id).x) << "robot " << id;
  }
}

TEST(Faults, AStuckSensorReadsWhatItReadWhenItFailed) {
  // Sensing at step 10 is the first after the fault: robot 1's light ring
  // keeps what it read at step 9, while it drives on towards the light.
  const auto at_fault = run("fault: [1], sensor: light_ring, mode: stuck", 10);
  const auto later = run("fault: [1], sensor: light_ring, mode: stuck", 40);
  ASSERT_TRUE(at_fault.faulty && later.faulty);
  EXPECT_EQ(lightValues(*later.faulty, 1), lightValues(*at_fault.faulty, 1));
  EXPECT_NE(lightValues(*later.sound, 1), lightValues(*at_fault.sound, 1));
  expectOthersUntouched(run("fault: [1], sensor: light_ring, mode: stuck", 12));
}

TEST(Faults, ASilentSensorReadsNothing) {
  const auto t = run("fault: [1], sensor: light_ring, mode: silent", 12);
  ASSERT_TRUE(t.faulty);
  const auto silent = lightValues(*t.faulty, 1);
  ASSERT_EQ(silent.size(), lightValues(*t.sound, 1).size());  // the ring is still there
  for (double v : silent) EXPECT_EQ(v, 0);
  double seen = 0;
  for (double v : lightValues(*t.sound, 1)) seen = std::max(seen, v);
  EXPECT_GT(seen, 0.01);  // the sound run's robot sees the light
  expectOthersUntouched(t);
}

TEST(Faults, ANoisySensorReadsAroundTheTruth) {
  const auto t = run("fault: [1], sensor: light_ring, mode: noisy, noise: 0.8", 11);
  ASSERT_TRUE(t.faulty);
  const auto noisy = lightValues(*t.faulty, 1), sound = lightValues(*t.sound, 1);
  ASSERT_EQ(noisy.size(), sound.size());
  double differs = 0;
  for (std::size_t k = 0; k < noisy.size(); ++k) {
    if (sound[k] == 0) continue;
    EXPECT_LE(std::abs(noisy[k] / sound[k] - 1), 0.8 / (1 - 0.1) + 1e-9);  // 0.1: the scenario's
    differs = std::max(differs, std::abs(noisy[k] / sound[k] - 1));
  }
  EXPECT_GT(differs, 0.2);  // well beyond the scenario's own 10 %
  expectOthersUntouched(t);
}

TEST(Faults, WeakWheelsGiveTheShareOfTheSpeedCommanded) {
  // The step after the fault: both wheels at 30 % of 0.1 m/s, so 30 % of
  // the way (the same turn, slower).
  auto before = run("fault: [1], wheels: 0.3", 10);
  const auto after = run("fault: [1], wheels: 0.3", 11);
  ASSERT_TRUE(before.faulty && after.faulty);
  const auto step = [](const Simulation& from, const Simulation& to) {
    const world::Pose2 a = from.world().pose(1), b = to.world().pose(1);
    return std::hypot(b.x - a.x, b.y - a.y);
  };
  EXPECT_EQ(before.faulty->world().pose(1).x, before.sound->world().pose(1).x);  // same until then
  EXPECT_NEAR(step(*before.sound, *after.sound), 0.02, 1e-3);
  EXPECT_NEAR(step(*before.faulty, *after.faulty), 0.3 * step(*before.sound, *after.sound), 1e-4);
  expectOthersUntouched(after);
}

TEST(Faults, AJammedGripperOpensAndNoLongerCloses) {
  // Every robot keeps commanding its gripper closed; robot 1's opens.
  const auto t = run("fault: [1], gripper: jammed", 20, "dynamic", "{grip: 1}");
  ASSERT_TRUE(t.faulty);
  EXPECT_FALSE(t.faulty->world().part<world::GripperControl>(1)->state().closed);
  EXPECT_TRUE(t.sound->world().part<world::GripperControl>(1)->state().closed);
  for (long id : {0, 2, 3}) EXPECT_TRUE(t.faulty->world().part<world::GripperControl>(id)->state().closed);
  ASSERT_TRUE(readings(*t.faulty, 1).gripper);  // and its own sensor tells it
  EXPECT_NE(readings(*t.faulty, 1).gripper->closed, readings(*t.sound, 1).gripper->closed);
}

// An eye-bot flies to the ceiling and hangs there (scenarios/robots/
// eyebot_ceiling.yaml); its battery empties at 10 s, on the way up.
std::string eyebot(const std::string& events) {
  return R"(name: battery
seed: 1
control_steps: 150
physics: {control_step: 0.2}
arena: {rectangle: [5, 3], wall_height: 0.3}
ceiling:
  height: 2.5
  ferromagnetic:
    - {rectangle: {min: [3.4, 1.0], max: [4.6, 2.0]}}
robots:
  - group: eyebots
    model: eyebot
    count: 1
    placement: {rectangle: {min: [0.95, 1.45], max: [1.05, 1.55]}}
    heading: 0
    level_of_detail: dynamic
    controller: {name: eyebot_ceiling, params: {altitude: 1.0, distance: 3.0, hang_time: 20}}
)" + events;
}

TEST(Faults, AnEmptyBatteryBringsAnEyeBotDown) {
  std::unique_ptr<Simulation> runs[2];
  const std::string texts[2] = {eyebot("events:\n  - {at: 10, fault: [0], battery: empty}\n"), eyebot("")};
  for (int k = 0; k < 2; ++k) {
    auto created = Simulation::create(prepareText(texts[k]));
    ASSERT_TRUE(created.ok()) << formatAll(created.errors());
    runs[k] = std::move(*created);
    while (runs[k]->stepsDone() < 50) runs[k]->step();
    EXPECT_GT(runs[k]->world().position(0).z(), 0.5) << "flying at 10 s";
    while (runs[k]->stepsDone() < 150) runs[k]->step();
  }
  ASSERT_TRUE(readings(*runs[0], 0).battery);
  EXPECT_EQ(*readings(*runs[0], 0).battery, 0);
  EXPECT_GT(*readings(*runs[1], 0).battery, 0);
  EXPECT_LT(runs[0]->world().position(0).z(), 0.05);  // on the floor
  EXPECT_GT(runs[1]->world().position(0).z(), 1.0);   // still up
}

// Found when the scenario is prepared, where the models are known: the
// error is at the event (line 16 of withFault's text).
Diagnostics misfits(const std::string& fault) {
  scenario::LoadOptions options;
  options.catalogue = &testing::testCatalogue();
  auto definition = scenario::loadScenarioText(withFault(fault, "kinematic", "{}"),
                                               SWARMSIM_TEST_DATA "/simulation/inline.yaml", options);
  EXPECT_TRUE(definition.ok()) << formatAll(definition.errors());
  if (!definition) return {};
  auto prepared = prepare(std::move(*definition), testing::testCatalogue());
  return prepared ? Diagnostics{} : prepared.errors();
}

TEST(Faults, AFaultMustNameAPartTheRobotsHave) {
  const auto sensor = misfits("fault: [1], sensor: altimeter, mode: stuck");
  ASSERT_EQ(sensor.size(), 1u);
  EXPECT_EQ(sensor[0].where.line, 16);
  EXPECT_EQ(sensor[0].message,
            "robots of group 'footbots' (footbot_study) have no sensor 'altimeter'; theirs: "
            "proximity_ring, light_ring, ground_sensors, omnidirectional_camera, ground_proximity, "
            "grippable_ring, gripper, traction");
  const auto battery = misfits("fault: 2, group: footbots, battery: empty");
  ASSERT_EQ(battery.size(), 1u);
  EXPECT_NE(battery[0].message.find("have no battery"), std::string::npos) << battery[0].message;
  EXPECT_TRUE(misfits("fault: [3], wheels: 0.5").empty());
}

}  // namespace
}  // namespace swarmsim::simulation
