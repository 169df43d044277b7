// Division of labour robot by robot (docs/outputs.md): time per subtask,
// switches, specialisation, t_TSD intervals from a scripted controller,
// time assembled from real grips, and the wheel_torque override.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "behaviours/builtin_controllers.h"
#include "common/json.h"
#include "model/tiers.h"
#include "simulation/outputs.h"
#include "simulation/swarm_run.h"
#include "simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

using testing::prepareFile;

// Stands still. Even robot ids switch subtask every `period` steps
// (harvest first) and report switching_over for the `delay` steps from
// each switch; odd ids harvest all run.
class Scripted : public Controller {
 public:
  struct Params {
    long period = 30;
    long delay = 5;
  };
  Scripted(const Params& p, const ControllerContext& c) : p_(p), switcher_(c.robot_id % 2 == 0) {}
  void step(const Readings&, Commands& out) override {
    out.left_wheel_speed = out.right_wheel_speed = 0;
    if (switcher_ && n_ > 0 && n_ % p_.period == 0) storing_ = !storing_;
    over_ = switcher_ && n_ >= p_.period && n_ % p_.period < p_.delay;
    ++n_;
  }
  ControllerStatus status() const override {
    return {storing_ ? "store" : "harvest", false, false, over_};
  }

 private:
  Params p_;
  bool switcher_;
  long n_ = 0;
  bool storing_ = false, over_ = false;
};

plugins::Catalogue& catalogue() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r = behaviours::builtinControllers();
    r.add<Scripted, Scripted::Params>(
        "scripted", "test: switches at known steps",
        ParamSchema<Scripted::Params>()
            .integer("period", &Scripted::Params::period, "steps", 1, 100000)
            .integer("delay", &Scripted::Params::delay, "steps", 0, 100000));
    return r;
  }();
  static plugins::Catalogue catalogue(registry);
  return catalogue;
}

Result<std::shared_ptr<const PreparedScenario>> prepared(const std::string& text) {
  scenario::LoadOptions options;
  options.catalogue = &catalogue();
  auto definition =
      scenario::loadScenarioText(text, SWARMSIM_TEST_DATA "/simulation/inline.yaml", options);
  if (!definition) return definition.errors();
  return prepare(std::move(*definition), catalogue());
}

std::unique_ptr<SwarmRun> run(std::shared_ptr<const PreparedScenario> scenario) {
  auto built = model::buildRun(std::move(scenario));
  EXPECT_TRUE(built.ok()) << formatAll(built.errors());
  if (!built) return nullptr;
  while (!(*built)->finished()) (*built)->step();
  EXPECT_FALSE((*built)->failure());
  return std::move(*built);
}

// 93 steps of 0.2 s: robot 0 harvests 0-29, stores 30-59, harvests 60-89
// and stores from 90; it switches over in [30, 35), [60, 65) and from 90
// until the run ends. Robot 1 harvests.
const std::string kScripted = R"(name: scripted
seed: 3
control_steps: 93
arena: {rectangle: [2, 1]}
robots:
  - group: switchers
    model: sbot
    count: 2
    placement: {stripe: [0, 1]}
    controller: {name: scripted, params: {period: 30, delay: 5}}
outputs: {division_of_labour: true}
)";

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      fields.push_back(line.substr(start, comma - start));
    fields.push_back(line.substr(start));
    rows.push_back(fields);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto at = std::find(header.begin(), header.end(), name);
  EXPECT_NE(at, header.end()) << name;
  return static_cast<std::size_t>(at - header.begin());
}

DivisionOfLabour labourOf(const SwarmRun& r) {
  return divisionOfLabour(r.metrics().ledger(), r.metrics().subtasks().size(), r.stepsDone(),
                          r.scenario().definition.world.physics.control_step,
                          r.scenario().groups.size());
}

double number(const Json& json, const char* key) {
  const Json* value = json.find(key);
  EXPECT_TRUE(value && value->type == Json::Type::number) << key;
  return value && value->type == Json::Type::number ? value->number : NAN;
}

TEST(DivisionOfLabour, AScriptedSwitcherHasItsKnownTimesSwitchesAndSpecialisation) {
  auto scenario = prepared(kScripted);
  ASSERT_TRUE(scenario.ok()) << formatAll(scenario.errors());
  const auto r = run(*scenario);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->metrics().subtasks(), (std::vector<std::string>{"harvest", "store"}));
  const DivisionOfLabour d = labourOf(*r);
  ASSERT_EQ(d.robots.size(), 2u);
  EXPECT_EQ(d.robots[0].steps, (std::vector<long>{60, 33}));
  EXPECT_EQ(d.robots[1].steps, (std::vector<long>{93, 0}));
  for (const auto& robot : d.robots) EXPECT_EQ(robot.working_steps, 93);
  EXPECT_EQ(d.robots[0].switches, 3);
  EXPECT_EQ(d.robots[1].switches, 0);
  // |f_harvest - f_store|
  EXPECT_NEAR(*d.robots[0].specialisation, 27.0 / 93, 1e-12);
  EXPECT_DOUBLE_EQ(*d.robots[1].specialisation, 1.0);
  EXPECT_NEAR(*d.specialisation_mean, (27.0 / 93 + 1) / 2, 1e-12);
  // I(robot; subtask) / H(subtask) over the steps matrix [[60, 33], [93, 0]].
  const double n = 186, h = 153 / n, s = 33 / n;
  const double mutual = 60 / n * std::log(60 * n / (93 * 153.0)) + 33 / n * std::log(33 * n / (93 * 33.0)) +
                        93 / n * std::log(93 * n / (93 * 153.0));
  EXPECT_NEAR(*d.division_of_labour_index, mutual / -(h * std::log(h) + s * std::log(s)), 1e-12);
  ASSERT_EQ(d.groups.size(), 1u);
  EXPECT_EQ(d.groups[0].robot_steps, 186);
  EXPECT_EQ(d.groups[0].steps, (std::vector<long>{153, 33}));

  const auto rows = csvRows(robotsCsv(*r));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{
                         "robot", "group", "model", "state", "working_steps", "working_seconds",
                         "steps_harvest", "steps_store", "seconds_harvest", "seconds_store",
                         "switches", "specialisation", "assembled_seconds", "grips_made",
                         "grips_broken", "tsd_count", "tsd_mean"}));
  const auto& robot0 = rows[1];
  EXPECT_EQ(robot0[column(rows[0], "group")], "switchers");
  EXPECT_EQ(robot0[column(rows[0], "model")], "sbot");
  EXPECT_EQ(robot0[column(rows[0], "state")], "working");
  EXPECT_NEAR(std::stod(robot0[column(rows[0], "working_seconds")]), 93 * 0.2, 1e-9);
  EXPECT_NEAR(std::stod(robot0[column(rows[0], "seconds_harvest")]), 12, 1e-9);
  EXPECT_NEAR(std::stod(robot0[column(rows[0], "seconds_store")]), 6.6, 1e-9);
  EXPECT_EQ(robot0[column(rows[0], "switches")], "3");
  EXPECT_EQ(robot0[column(rows[0], "assembled_seconds")], "0");  // kinematic: never gripped
  EXPECT_EQ(robot0[column(rows[0], "tsd_count")], "2");
  EXPECT_NEAR(std::stod(robot0[column(rows[0], "tsd_mean")]), 1.0, 1e-9);
  EXPECT_EQ(rows[2][column(rows[0], "tsd_count")], "0");
  EXPECT_EQ(rows[2][column(rows[0], "tsd_mean")], "");
}

TEST(DivisionOfLabour, SwitchOverIntervalsRunFromTrueToFalseAndTheLastIsCutOffByTheEnd) {
  auto scenario = prepared(kScripted);
  ASSERT_TRUE(scenario.ok()) << formatAll(scenario.errors());
  const auto r = run(*scenario);
  ASSERT_TRUE(r);
  const auto rows = csvRows(switchesCsv(*r));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"robot", "group", "start_time", "end_time",
                                               "duration", "from", "to", "complete"}));
  const struct {
    double start, end;
    const char *from, *to, *complete;
  } expected[] = {{6, 7, "harvest", "store", "1"},
                  {12, 13, "store", "harvest", "1"},
                  {18, 18.6, "harvest", "store", "0"}};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& row = rows[k + 1];
    EXPECT_EQ(row[0], "0");
    EXPECT_EQ(row[1], "switchers");
    EXPECT_NEAR(std::stod(row[2]), expected[k].start, 1e-9) << k;
    EXPECT_NEAR(std::stod(row[3]), expected[k].end, 1e-9) << k;
    EXPECT_NEAR(std::stod(row[4]), expected[k].end - expected[k].start, 1e-9) << k;
    EXPECT_EQ(row[5], expected[k].from) << k;
    EXPECT_EQ(row[6], expected[k].to) << k;
    EXPECT_EQ(row[7], expected[k].complete) << k;
  }
  // Only complete intervals count; the cut-off one is tsd_open.
  const auto json = parseJson(metricsJson(*r));
  ASSERT_TRUE(json.value) << json.error;
  EXPECT_EQ(number(*json.value, "tsd_count"), 2);
  EXPECT_EQ(number(*json.value, "tsd_open"), 1);
  EXPECT_NEAR(number(*json.value, "tsd_mean"), 1, 1e-9);
  EXPECT_NEAR(number(*json.value, "tsd_median"), 1, 1e-9);
  EXPECT_NEAR(number(*json.value, "tsd_max"), 1, 1e-9);
  EXPECT_EQ(number(*json.value, "subtask_switches"), 3);
  EXPECT_EQ(number(*json.value, "grips_made"), 0);
  EXPECT_EQ(number(*json.value, "assembled_share"), 0);
  const Json* groups = json.value->find("groups");
  ASSERT_TRUE(groups && groups->items.size() == 1);
  const Json& group = groups->items[0];
  EXPECT_EQ(group.find("group")->text, "switchers");
  EXPECT_EQ(number(group, "robots"), 2);
  EXPECT_NEAR(number(group, "robot_seconds"), 186 * 0.2, 1e-9);
  const Json* shares = group.find("subtask_share");
  ASSERT_TRUE(shares);
  EXPECT_NEAR(number(*shares, "harvest"), 153.0 / 186, 1e-12);
  EXPECT_NEAR(number(*shares, "store"), 33.0 / 186, 1e-12);
  EXPECT_NEAR(number(group, "tsd_mean"), 1, 1e-9);
}

TEST(DivisionOfLabour, ARobotRemovedWhileSwitchingOverEndsItIncompleteAndStopsCounting) {
  // Removed before step 62: it worked 62 steps, switching over since 60.
  auto scenario = prepared(kScripted + "events:\n  - {at: 12.4, remove: [0]}\n");
  ASSERT_TRUE(scenario.ok()) << formatAll(scenario.errors());
  const auto r = run(*scenario);
  ASSERT_TRUE(r);
  const DivisionOfLabour d = labourOf(*r);
  EXPECT_EQ(d.robots[0].fate, RobotFate::removed);
  EXPECT_EQ(d.robots[0].steps, (std::vector<long>{32, 30}));
  EXPECT_EQ(d.robots[0].switches, 2);
  EXPECT_EQ(d.robots[1].working_steps, 93);
  ASSERT_EQ(d.switch_overs.size(), 2u);
  const SwitchOver& cut = d.switch_overs[1];
  EXPECT_EQ(cut.start, 60);
  EXPECT_EQ(cut.end, 62);
  EXPECT_FALSE(cut.complete);
  EXPECT_EQ(r->metrics().subtasks()[cut.to], "harvest");
  EXPECT_EQ(d.tsd_count, 1);
  EXPECT_EQ(d.tsd_open, 1);
  const auto rows = csvRows(robotsCsv(*r));
  EXPECT_EQ(rows[1][column(rows[0], "state")], "removed");
}

// Every robot's steps add up to the run, and summed over robots to the
// timeseries' robots per subtask, at both tiers.
void expectTimesAddUp(const SwarmRun& r) {
  const DivisionOfLabour d = labourOf(r);
  const Metrics& m = r.metrics();
  ASSERT_EQ(d.robots.size(), static_cast<std::size_t>(r.scenario().definition.robotCount()));
  for (const auto& robot : d.robots) EXPECT_EQ(robot.working_steps, r.stepsDone());
  std::vector<long> from_rows(m.subtasks().size(), 0), from_robots(m.subtasks().size(), 0);
  for (const auto& row : m.timeseries())
    for (std::size_t k = 0; k < from_rows.size(); ++k) from_rows[k] += row.robots_per_subtask[k];
  for (const auto& robot : d.robots)
    for (std::size_t k = 0; k < from_robots.size(); ++k) from_robots[k] += robot.steps[k];
  EXPECT_EQ(from_robots, from_rows);
  EXPECT_GT(d.switches, 0);
}

TEST(DivisionOfLabour, PerRobotTimesSumToTheRunAtThePhysicsTier) {
  const auto r = run(prepareFile(testing::e1("narrow_nest"), {{"robots", "10"}}, 4, 1500));
  ASSERT_TRUE(r);
  expectTimesAddUp(*r);
}

TEST(DivisionOfLabour, PerRobotTimesSumToTheRunAtTheAbstractTier) {
  // Every step a timeseries row, so the rows hold every robot-step.
  std::string text;
  {
    std::ifstream in(SWARMSIM_SOURCE_DIR "/scenarios/abstract/symmetric.yaml");
    std::stringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  const auto at = text.find("timeseries_every: 5");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 19, "timeseries_every: 1");
  scenario::LoadOptions options;
  options.parameters = {{"tier", "abstract"}};
  auto definition = scenario::loadScenarioText(
      text, SWARMSIM_SOURCE_DIR "/scenarios/abstract/symmetric.yaml", options);
  ASSERT_TRUE(definition.ok()) << formatAll(definition.errors());
  definition->control_steps = 6000;
  auto scenario = prepare(std::move(*definition));
  ASSERT_TRUE(scenario.ok()) << formatAll(scenario.errors());
  const auto r = run(*scenario);
  ASSERT_TRUE(r);
  expectTimesAddUp(*r);
  // No bodies, no controller statuses: those columns are empty.
  const auto rows = csvRows(robotsCsv(*r));
  for (const char* name : {"assembled_seconds", "grips_made", "tsd_count", "tsd_mean"})
    EXPECT_EQ(rows[1][column(rows[0], name)], "") << name;
  EXPECT_EQ(switchesCsv(*r), "robot,group,start_time,end_time,duration,from,to,complete\n");
}

TEST(DivisionOfLabour, MetricsJsonKeepsItsKeysUnlessTheScenarioAsks) {
  std::string text = kScripted;
  text.erase(text.find("outputs:"));
  auto scenario = prepared(text);
  ASSERT_TRUE(scenario.ok()) << formatAll(scenario.errors());
  const auto r = run(*scenario);
  ASSERT_TRUE(r);
  const std::string json = metricsJson(*r);
  for (const char* key : {"specialisation_mean", "tsd_mean", "groups", "assembled_share"})
    EXPECT_EQ(json.find(key), std::string::npos) << key;
  EXPECT_NE(robotsCsv(*r).find("steps_harvest"), std::string::npos);  // always written
}

// The study foot-bot's body with a ring and a gripper (as in
// tests/world/rough_terrain_test.cpp): a and b, b in reach of a's jaw.
world::BodySpec gripperBody(double break_force) {
  world::BodySpec s;
  s.height = 0.147;
  s.mass = 0.84;
  s.wheel_radius = 0.029;
  s.wheel_separation = 0.095;
  s.wheel_width = 0.014;
  s.no_load_wheel_speed = 0.15;
  s.max_wheel_torque = 0.2;
  s.level_of_detail = world::LevelOfDetail::dynamic;
  s.ring = {true, 0.06, 0.1, 0.012};
  s.gripper.present = true;
  s.gripper.reach = 0.071;
  s.gripper.height = 0.1;
  s.gripper.break_force = break_force;
  return s;
}

TEST(DivisionOfLabour, TimeAssembledAndGripsComeFromTheWorldsGrips) {
  world::WorldDefinition definition;
  definition.arena.outline = world::Polygon::rectangle({0, 0}, {3, 3});
  world::World w(definition);
  const world::BodyId a = w.addRobot(gripperBody(2), {1.0, 1.5, 0});
  const world::BodyId b = w.addRobot(gripperBody(50), {1.0 + 0.071 + 0.06, 1.5, 0});
  Metrics m(definition.arena.outline.bounds(), 0.01, false, 1);
  ASSERT_EQ(m.addRobot(0, true), 0);
  ASSERT_EQ(m.addRobot(0, true), 1);
  long step = 0;
  const auto advance = [&](int steps) {
    for (int i = 0; i < steps; ++i, ++step) {
      w.step();
      for (const world::BodyId id : {a, b})
        m.countRobotStep(id, step, "harvest", false, sampleGrip(w, id));
      m.endStep(step + 1, false);
    }
  };
  advance(1);  // settle on the floor
  w.part<world::GripperControl>(a)->setClosed(true);
  ASSERT_TRUE(w.part<world::GripperControl>(a)->state().gripping);
  advance(10);  // held 10 steps
  w.part<world::GripperControl>(a)->setClosed(false);
  advance(5);
  w.part<world::GripperControl>(a)->setClosed(true);
  ASSERT_TRUE(w.part<world::GripperControl>(a)->state().gripping);
  w.setWheelSpeeds(b, 0.1, 0.1);  // pulls harder than a's 2 N grip holds
  long held = 0;  // steps it held before the step it broke in
  for (bool broke = false; !broke;) {
    advance(1);
    broke = sampleGrip(w, a).broke;
    held += !broke;
    ASSERT_LT(step, 60) << "the grip never broke";
  }
  advance(3);
  const DivisionOfLabour d = divisionOfLabour(m.ledger(), m.subtasks().size(), step, 0.2, 1);
  EXPECT_EQ(d.robots[0].grips_made, 2);
  EXPECT_EQ(d.robots[0].grips_broken, 1);
  EXPECT_EQ(d.robots[1].grips_made, 0);  // held, not holding
  EXPECT_EQ(d.robots[1].grips_broken, 0);
  // Both count as assembled while either holds the other.
  EXPECT_EQ(d.robots[0].assembled_steps, 10 + held);
  EXPECT_EQ(d.robots[1].assembled_steps, 10 + held);
  EXPECT_NEAR(*d.assembled_share, (10.0 + held) / step, 1e-12);
}

TEST(DivisionOfLabour, AGripMadeAndBrokenInOneStepCountsAsBoth) {
  RobotLedger ledger;
  ledger.add(0, true);
  ledger.grips(0, {false, false, true, std::nullopt});
  EXPECT_EQ(ledger.records()[0].grips_made, 1);
  EXPECT_EQ(ledger.records()[0].grips_broken, 1);
  EXPECT_EQ(ledger.records()[0].assembled_steps, 0);
  ledger.grips(0, {true, false, false, 1u});
  ledger.grips(0, {true, false, false, 1u});
  ledger.grips(0, {true, true, false, 2u});  // let go of 1 and took 2 between samples
  EXPECT_EQ(ledger.records()[0].grips_made, 3);
  EXPECT_EQ(ledger.records()[0].assembled_steps, 3);
}

TEST(DivisionOfLabour, SpecialisationAndTheDivisionOfLabourIndexAtTheirBounds) {
  EXPECT_DOUBLE_EQ(*specialisation({50, 50}, 2), 0);
  EXPECT_DOUBLE_EQ(*specialisation({0, 80}, 2), 1);
  EXPECT_DOUBLE_EQ(*specialisation({75, 25}, 2), 0.5);
  EXPECT_DOUBLE_EQ(*specialisation({10, 10, 10}, 3), 0);
  EXPECT_DOUBLE_EQ(*specialisation({0, 9, 0}, 3), 1);
  EXPECT_FALSE(specialisation({10}, 1));
  EXPECT_FALSE(specialisation({0, 0}, 2));
  // Each robot on one subtask: 1; all alike: 0; one subtask only: none.
  EXPECT_DOUBLE_EQ(*divisionOfLabourIndex({{10, 0}, {0, 30}}), 1);
  EXPECT_NEAR(*divisionOfLabourIndex({{10, 30}, {5, 15}}), 0, 1e-12);
  EXPECT_FALSE(divisionOfLabourIndex({{10, 0}, {20, 0}}));
}

// E4's weak and strong robots of one URDF: the group's wheel_torque
// replaces the model's wheel effort, for that group only.
TEST(WheelTorque, TheGroupsOverrideReachesTheBodySpec) {
  const std::string text = R"(name: weak_and_strong
arena: {rectangle: [2, 1]}
robots:
  - group: weak
    model: footbot
    count: 1
    placement: {stripe: [0, 1]}
    level_of_detail: dynamic
    wheel_torque: 0.06
    controller: {name: scripted}
  - group: strong
    model: footbot
    count: 1
    placement: {stripe: [0, 1]}
    level_of_detail: dynamic
    controller: {name: scripted}
)";
  auto scenario = prepared(text);
  ASSERT_TRUE(scenario.ok()) << formatAll(scenario.errors());
  const auto& groups = (*scenario)->groups;
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].body.max_wheel_torque, 0.06);
  EXPECT_EQ(groups[1].body.max_wheel_torque, groups[1].hardware->model->body.max_wheel_torque);
  EXPECT_NE(groups[1].body.max_wheel_torque, 0.06);
  auto simulation = Simulation::create(*scenario);
  ASSERT_TRUE(simulation.ok()) << formatAll(simulation.errors());
  EXPECT_EQ((*simulation)->world().spec(0).max_wheel_torque, 0.06);
}

}  // namespace
}  // namespace swarmsim::simulation
