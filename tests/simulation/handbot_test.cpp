// The hand-bot in a scenario: a climbing model needs the dynamic level of
// detail; at it, a controller that launches the rope and winds it in is
// lifted off the floor and reads the rope it hangs from.
#include <gtest/gtest.h>

#include <string>

#include "behaviours/builtin_controllers.h"
#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

// Launches the rope and winds it to `length`; tells whether it hangs.
class Climber : public Controller {
 public:
  struct Params {
    double length = 1.5;  // m
  };
  Climber(const Params& p, const ControllerContext&) : p_(p) {}
  void step(const Readings& in, Commands& out) override {
    out.rope_launched = true;
    out.rope_length = p_.length;
    attached_ = in.rope && in.rope->attached;
  }
  ControllerStatus status() const override { return {attached_ ? "hang" : "launch"}; }

 private:
  Params p_;
  bool attached_ = false;
};

plugins::Catalogue& catalogue() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r = behaviours::builtinControllers();
    r.add<Climber, Climber::Params>(
        "climber", "test: launch the rope and wind it in",
        ParamSchema<Climber::Params>().number("length", &Climber::Params::length, "m", 0, 5));
    return r;
  }();
  static plugins::Catalogue catalogue(registry);
  return catalogue;
}

// One hand-bot in a 3 m hall under a 2.5 m ferromagnetic ceiling, for 12 s.
std::string hall(const std::string& group_keys) {
  return "name: hall\nseed: 1\ncontrol_steps: 60\narena: {rectangle: [3, 3]}\n"
         "ceiling: {height: 2.5}\nrobots:\n"
         "  - group: handbots\n"
         "    model: handbot\n"
         "    count: 1\n"
         "    placement: {rectangle: {min: [1, 1], max: [2, 2]}}\n" +
         group_keys + "    controller: {name: climber}\n";
}

Result<std::shared_ptr<const PreparedScenario>> prepareHall(const std::string& group_keys) {
  scenario::LoadOptions options;
  options.catalogue = &catalogue();
  auto definition = scenario::loadScenarioText(hall(group_keys), "hall.yaml", options);
  EXPECT_TRUE(definition.ok()) << formatAll(definition.errors());
  if (!definition) return definition.errors();
  return prepare(std::move(*definition), catalogue());
}

TEST(Handbot, AClimbingModelNeedsTheDynamicLevelOfDetail) {
  const auto prepared = prepareHall("");
  ASSERT_FALSE(prepared.ok());
  ASSERT_EQ(prepared.errors().size(), 1u) << formatAll(prepared.errors());
  EXPECT_EQ(prepared.errors()[0].where.line, 8);  // the group's model
  EXPECT_NE(prepared.errors()[0].message.find("a climbing robot needs level_of_detail: dynamic"),
            std::string::npos)
      << prepared.errors()[0].message;
}

TEST(Handbot, WindingItsRopeLiftsIt) {
  const auto prepared = prepareHall("    level_of_detail: dynamic\n");
  ASSERT_TRUE(prepared.ok()) << formatAll(prepared.errors());
  const auto simulation = testing::runToEnd(*prepared);
  ASSERT_NE(simulation, nullptr);
  const Robot& robot = simulation->robots().front();
  EXPECT_EQ(robot.status.subtask, "hang");
  // 2.14 m of rope wound to 1.5 m at 0.1 m/s: lifted 0.64 m within 7 s.
  EXPECT_NEAR(simulation->world().position(robot.body).z(), 2.5 - 0.36 - 1.5, 0.02);
}

}  // namespace
}  // namespace swarmsim::simulation
