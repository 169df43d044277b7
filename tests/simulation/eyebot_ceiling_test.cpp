// scenarios/robots/eyebot_ceiling.yaml as physical facts: the eye-bot flies
// 3 m, hangs from the ferromagnetic patch with its rotors off at the
// hanging rate of its battery, lets go and lands below; sent under plain
// ceiling it cannot attach and lands instead of falling.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

const std::string kScenario = SWARMSIM_SOURCE_DIR "/scenarios/robots/eyebot_ceiling.yaml";

struct Sample {
  std::string subtask;
  world::Vec3 position;
  world::FlightState flight;
};

std::vector<Sample> fly(const std::map<std::string, std::string>& parameters) {
  auto simulation = Simulation::create(testing::prepareFile(kScenario, parameters, 1, 400));
  EXPECT_TRUE(simulation.ok());
  std::vector<Sample> samples;
  if (!simulation) return samples;
  Simulation& run = **simulation;
  while (!run.finished()) {
    run.step();
    const Robot& robot = run.robots().front();
    samples.push_back({std::string(robot.status.subtask), run.world().position(robot.body),
                       run.world().part<world::FlightControl>(robot.body)->state()});
  }
  return samples;
}

std::vector<Sample> during(const std::vector<Sample>& samples, const std::string& subtask) {
  std::vector<Sample> out;
  for (const auto& s : samples)
    if (s.subtask == subtask) out.push_back(s);
  return out;
}

TEST(EyebotCeiling, FliesThreeMetresHangsWithRotorsOffAndLandsBelow) {
  const auto samples = fly({});
  ASSERT_FALSE(samples.empty());
  // Each manoeuvre in turn, and done within the 80 s.
  std::vector<std::string> order;
  for (const auto& s : samples)
    if (order.empty() || order.back() != s.subtask) order.push_back(s.subtask);
  EXPECT_EQ(order, (std::vector<std::string>{"take_off", "go_to_point", "attach_to_ceiling",
                                             "hang_from_ceiling", "detach_from_ceiling", "land",
                                             "done"}));
  const auto hanging = during(samples, "hang_from_ceiling");
  ASSERT_GE(hanging.size(), 100u);  // 20 s of 0.2 s steps
  const double top_at = 2.5 - 0.566;  // the ceiling less the robot's height
  for (const auto& s : hanging) {
    EXPECT_TRUE(s.flight.attached);
    EXPECT_NEAR(s.position.x(), 1.0 + 3.0, 0.1);
    EXPECT_NEAR(s.position.y(), 1.5, 0.1);
    EXPECT_NEAR(s.position.z(), top_at, 0.02);
  }
  // The rotors have spun down after the first step: only the electronics draw.
  const double seconds = 0.2 * static_cast<double>(hanging.size() - 2);
  EXPECT_NEAR((hanging[1].flight.battery - hanging.back().flight.battery) / seconds, 20, 0.5);
  EXPECT_LT(hanging.back().flight.thrust, 0.01);
  const auto cruising = during(samples, "go_to_point");
  ASSERT_GE(cruising.size(), 10u);
  const double cruise_power = (cruising.front().flight.battery - cruising.back().flight.battery) /
                              (0.2 * static_cast<double>(cruising.size() - 1));
  EXPECT_GT(cruise_power, 115);  // 20 W + 100 W at hover thrust, more while accelerating
  const Sample& last = samples.back();
  EXPECT_EQ(last.subtask, "done");
  EXPECT_FALSE(last.flight.attached);
  EXPECT_LT(last.position.z(), 0.02);
  EXPECT_NEAR(last.position.x(), 4.0, 0.15);
}

TEST(EyebotCeiling, UnderPlainCeilingItGivesUpAndLands) {
  const auto samples = fly({{"distance", "1.0"}});
  ASSERT_FALSE(samples.empty());
  for (const auto& s : samples) EXPECT_FALSE(s.flight.attached);
  double highest = 0;
  for (const auto& s : samples) highest = std::max(highest, s.position.z());
  EXPECT_GT(highest, 2.5 - 0.566 - 0.02);  // it climbed into the ceiling
  const Sample& last = samples.back();
  EXPECT_EQ(last.subtask, "failed");
  EXPECT_LT(last.position.z(), 0.02);
  EXPECT_NEAR(last.position.x(), 2.0, 0.15);
  // It came down under power, not in a fall.
  for (const auto& s : samples) EXPECT_GT(s.flight.velocity.z(), -0.5);
}

// A group of two eye-bots in a 3 m hall under a 2.5 m ceiling;
// `group_keys` go into the group, `params` into its controller's.
std::string hall(const std::string& model, const std::string& group_keys,
                 const std::string& params = "{distance: 0.5}") {
  return "name: hall\nseed: 1\ncontrol_steps: 5\narena: {rectangle: [3, 3]}\n"
         "ceiling: {height: 2.5}\nrobots:\n"
         "  - group: eyebots\n"
         "    model: " + model + "\n"
         "    count: 2\n"
         "    placement: {rectangle: {min: [0.5, 0.5], max: [2.5, 2.5]}}\n" +
         group_keys +
         "    controller: {name: eyebot_ceiling, params: " + params + "}\n";
}

Diagnostics prepareErrors(const std::string& text) {
  auto definition = scenario::loadScenarioText(text, "hall.yaml", {});
  EXPECT_TRUE(definition.ok()) << formatAll(definition.errors());
  if (!definition) return {};
  auto prepared = prepare(std::move(*definition));
  EXPECT_FALSE(prepared.ok());
  return prepared ? Diagnostics{} : prepared.errors();
}

TEST(EyebotCeiling, AFlyingModelNeedsTheDynamicLevelOfDetail) {
  const auto errors = prepareErrors(hall("eyebot", ""));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].where.line, 8);  // the group's model
  EXPECT_NE(errors[0].message.find("a flying robot needs level_of_detail: dynamic"),
            std::string::npos)
      << errors[0].message;
}

TEST(EyebotCeiling, AModelWithoutTheControllersDevicesIsAnErrorAtTheController) {
  const auto errors = prepareErrors(hall("footbot", "    level_of_detail: dynamic\n"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].where.line, 12);  // the controller's name
  EXPECT_NE(errors[0].message.find("controller 'eyebot_ceiling' needs the robot's flight, which"),
            std::string::npos)
      << errors[0].message;
}

// Bad input found before the run: a goal beyond the walls for robots
// whose heading the group sets, a cruise that would hit the ceiling.
TEST(EyebotCeiling, ASetPointOutsideTheArenaIsAnErrorAtItsKey) {
  const auto errors = prepareErrors(
      hall("eyebot", "    heading: 0\n    level_of_detail: dynamic\n", "{distance: 3.0}"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].where.line, 13);
  EXPECT_EQ(errors[0].where.key_path, "robots[0].controller.params.distance");
  EXPECT_NE(errors[0].message.find("would fly to (3.5, 0.5), outside the arena (x 0 to 3, y 0 to 3)"),
            std::string::npos)
      << errors[0].message;
}

TEST(EyebotCeiling, ACruiseAboveTheCeilingIsAnError) {
  const auto errors = prepareErrors(
      hall("eyebot", "    level_of_detail: dynamic\n", "{distance: 0.5, altitude: 2.2}"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("its top would be at 2.766 m, not under the ceiling at 2.5 m"),
            std::string::npos)
      << errors[0].message;
}

TEST(EyebotCeiling, EveryRobotOfAGroupStartsAtItsHeading) {
  auto simulation = Simulation::create(
      testing::prepareText(hall("eyebot", "    heading: 0.5\n    level_of_detail: dynamic\n")));
  ASSERT_TRUE(simulation.ok()) << formatAll(simulation.errors());
  for (const Robot& robot : (*simulation)->robots())
    EXPECT_NEAR((*simulation)->world().pose(robot.body).yaw, 0.5, 1e-9);
}

}  // namespace
}  // namespace swarmsim::simulation
