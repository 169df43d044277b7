#pragma once
// Runs inline scenarios: load text, prepare with the test controllers plus
// the built-in ones, simulate a number of steps. Any load error fails the
// test with every diagnostic.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "behaviours/builtin_controllers.h"
#include "control/controller.h"
#include "model/tiers.h"
#include "scenario/scenario_loader.h"
#include "simulation/prepared_scenario.h"
#include "simulation/simulation.h"

namespace swarmsim::simulation::testing {

// Turns towards the brightest light sensor and drives; always grabs when
// empty and releases when carrying, so it picks up at a source and delivers
// at a nest on its way.
class Homing : public Controller {
 public:
  struct Params {
    double speed = 0.1;
    double grip = 0;  // > 0: keeps its gripper closed
  };
  Homing(const Params& p, const ControllerContext&) : p_(p) {}
  void step(const Readings& in, Commands& out) override {
    std::size_t brightest = 0;
    for (std::size_t k = 0; k < in.light.size(); ++k)
      if (in.light[k].value > in.light[brightest].value) brightest = k;
    const double bearing = in.light.empty() ? 0 : in.light[brightest].angle;
    const double turn = bearing > 0.1 && bearing < M_PI ? 1 : (bearing > 0.1 ? -1 : 0);
    out.left_wheel_speed = p_.speed * (turn == 0 ? 1 : -turn);
    out.right_wheel_speed = p_.speed * (turn == 0 ? 1 : turn);
    out.prey = in.carrying_prey ? PreyIntent::release : PreyIntent::grab;
    out.gripper_closed = p_.grip > 0;
    obstacle_ = false;
    for (const auto& r : in.proximity) obstacle_ |= r.value > 0;
  }
  ControllerStatus status() const override { return {"homing", obstacle_, false}; }

 private:
  Params p_;
  bool obstacle_ = false;
};

// Holds a hand-bot's arms at their targets: the nose's angle, each hand's
// reach and angle about its arm.
class Reacher : public Controller {
 public:
  struct Params {
    double nose = 0;                             // rad
    double left_reach = 0.2, right_reach = 0.2;  // m
    double left_hand = 0, right_hand = 0;        // rad
  };
  Reacher(const Params& p, const ControllerContext&) : p_(p) {}
  void step(const Readings&, Commands& out) override {
    out.arms.nose = p_.nose;
    out.arms.hands[0] = {p_.left_reach, p_.left_hand, false};
    out.arms.hands[1] = {p_.right_reach, p_.right_hand, false};
  }
  ControllerStatus status() const override { return {"reach"}; }

 private:
  Params p_;
};

inline plugins::Catalogue& testCatalogue() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r = behaviours::builtinControllers();
    r.add<Homing, Homing::Params>(
        "homing", "test: drive to the light",
        ParamSchema<Homing::Params>()
            .number("speed", &Homing::Params::speed, "m/s", 0, 1)
            .number("grip", &Homing::Params::grip, "1", 0, 1));
    using R = Reacher::Params;
    r.add<Reacher, R>("reacher", "test: hold a hand-bot's arms at their targets",
                      ParamSchema<R>()
                          .number("nose", &R::nose, "rad", -2, 2)
                          .number("left_reach", &R::left_reach, "m", 0, 1)
                          .number("right_reach", &R::right_reach, "m", 0, 1)
                          .number("left_hand", &R::left_hand, "rad", -4, 4)
                          .number("right_hand", &R::right_hand, "rad", -4, 4));
    return r;
  }();
  static plugins::Catalogue catalogue(registry);
  return catalogue;
}

inline std::shared_ptr<const PreparedScenario> prepareText(
    const std::string& text, const std::map<std::string, std::string>& parameters = {}) {
  scenario::LoadOptions options;
  options.catalogue = &testCatalogue();
  options.parameters = parameters;
  auto definition =
      scenario::loadScenarioText(text, SWARMSIM_TEST_DATA "/simulation/inline.yaml", options);
  EXPECT_TRUE(definition.ok()) << formatAll(definition.errors());
  if (!definition) return nullptr;
  // As the program prepares a run: with tier 1's prediction in its results.
  auto prepared = model::prepareRun(std::move(*definition), testCatalogue());
  EXPECT_TRUE(prepared.ok()) << formatAll(prepared.errors());
  return prepared ? *prepared : nullptr;
}

inline std::shared_ptr<const PreparedScenario> prepareFile(
    const std::string& file, const std::map<std::string, std::string>& parameters,
    std::uint64_t seed, long control_steps) {
  scenario::LoadOptions options;
  options.parameters = parameters;
  options.seed = seed;
  auto definition = scenario::loadScenario(file, options);
  EXPECT_TRUE(definition.ok()) << formatAll(definition.errors());
  if (!definition) return nullptr;
  definition->control_steps = control_steps;
  auto prepared = model::prepareRun(std::move(*definition));
  EXPECT_TRUE(prepared.ok()) << formatAll(prepared.errors());
  return prepared ? *prepared : nullptr;
}

inline std::unique_ptr<Simulation> runToEnd(std::shared_ptr<const PreparedScenario> scenario) {
  auto simulation = Simulation::create(std::move(scenario));
  EXPECT_TRUE(simulation.ok()) << formatAll(simulation.errors());
  if (!simulation) return nullptr;
  while (!(*simulation)->finished()) (*simulation)->step();
  return std::move(*simulation);
}

// A 2 m corridor: source at the far left, nest at the right, the light
// behind the nest. Two homing couriers start in the source; `steps`
// control steps (default 300).
inline const std::string kCorridor = R"(name: corridor
seed: 5
control_steps: ${steps}
parameters: {steps: 300}
arena: {rectangle: [2, 0.5]}
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.3]}
  - {name: nest, role: nest, ground: 0.25, stripe: [1.7, 2]}
lights:
  - {position: [2.2, 0.25, 0.1]}
robots:
  - group: couriers
    model: sbot
    count: 2
    placement: {stripe: [0, 0.3]}
    controller: {name: homing}
)";

// One hand-bot in a 2 m x 1 m arena, near its middle, holding its arms at
// `targets` (the reacher's parameters, e.g. "{left_reach: 0.35}"), for
// `steps` control steps.
inline std::string handbotBench(const std::string& targets, long steps) {
  return "name: bench\nseed: 2\ncontrol_steps: " + std::to_string(steps) +
         "\narena: {rectangle: [2, 1]}\nrobots:\n"
         "  - {group: handbots, model: handbot, count: 1, level_of_detail: dynamic,\n"
         "     placement: {rectangle: {min: [0.9, 0.45], max: [1.1, 0.55]}},\n"
         "     controller: {name: reacher, params: " +
         targets + "}}\n";
}

inline std::string e1(const std::string& arena) {
  return SWARMSIM_SOURCE_DIR "/scenarios/interference/" + arena + ".yaml";
}

}  // namespace swarmsim::simulation::testing
