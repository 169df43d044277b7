// Tier 2, `tier: abstract`: the E2 scenarios run as agents without bodies
// (AbstractSimulation), with the physics tier's result files. Checked: it
// is deterministic, conserves robots, settles where tier 1 says, agrees
// with the physics tier on a lone robot's deliveries, travels as fast as
// the controller's speeds allow, and carries out the scenario's events.
#include <gtest/gtest.h>

#include <map>
#include <numeric>

#include "common/json.h"
#include "model/tiers.h"
#include "simulation/outputs.h"
#include "simulation/swarm_run.h"
#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

using testing::prepareFile;
using testing::prepareText;

constexpr long kHour = 18000;  // control steps of 0.2 s

std::string e2(const std::string& arena) {
  return SWARMSIM_SOURCE_DIR "/scenarios/abstract/" + arena + ".yaml";
}

std::unique_ptr<SwarmRun> runTier(const std::string& tier, const std::string& arena,
                                  std::map<std::string, std::string> parameters,
                                  std::uint64_t seed, long steps = kHour) {
  parameters["tier"] = tier;
  auto prepared = prepareFile(e2(arena), parameters, seed, steps);
  if (!prepared) return nullptr;
  auto run = model::buildRun(prepared);
  EXPECT_TRUE(run.ok()) << formatAll(run.errors());
  if (!run) return nullptr;
  while (!(*run)->finished()) (*run)->step();
  EXPECT_FALSE((*run)->failure());
  return std::move(*run);
}

std::unique_ptr<SwarmRun> runAbstract(const std::string& arena,
                                      const std::map<std::string, std::string>& parameters,
                                      std::uint64_t seed, long steps = kHour) {
  return runTier("abstract", arena, parameters, seed, steps);
}

Json metricsOf(const SwarmRun& run) {
  const auto parsed = parseJson(metricsJson(run));
  EXPECT_TRUE(parsed.value) << parsed.error;
  return parsed.value.value_or(Json{});
}

double number(const Json& json, const char* key) {
  const Json* value = json.find(key);
  EXPECT_TRUE(value && value->type == Json::Type::number) << key;
  return value && value->type == Json::Type::number ? value->number : NAN;
}

std::size_t column(const Metrics& m, std::string_view name) {
  const auto& names = m.subtasks();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

long robotsIn(const TimeseriesRow& row) {
  return std::accumulate(row.robots_per_subtask.begin(), row.robots_per_subtask.end(), 0L);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

class BothArenas : public ::testing::TestWithParam<const char*> {};

TEST_P(BothArenas, RunsAnHourAndWritesTheSameResultsAsThePhysicsTier) {
  const auto run = runAbstract(GetParam(), {}, 1);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->stepsDone(), kHour);
  EXPECT_DOUBLE_EQ(run->time(), 3600);
  const Json m = metricsOf(*run);
  ASSERT_TRUE(m.find("tier"));
  EXPECT_EQ(m.find("tier")->text, "abstract");
  EXPECT_EQ(number(m, "robots"), 10);
  EXPECT_EQ(number(m, "robots_working_at_end"), 10);
  EXPECT_GT(number(m, "prey_delivered"), 100);  // measured: 378-405
  EXPECT_EQ(number(m, "interference_steps"), 0);  // agents never meet but to pass prey
  EXPECT_GT(number(m, "prey_passed"), 0);
  EXPECT_GT(number(m, "partition_steps"), 0);
  // The physics tier's timeseries columns, in the same order (the physics
  // tier lists a subtask once a robot reported it: a whole run, so that
  // storers appear).
  const auto physics = runTier("physics", GetParam(), {}, 1);
  ASSERT_TRUE(physics);
  const std::string csv = timeseriesCsv(*run), physics_csv = timeseriesCsv(*physics);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), physics_csv.substr(0, physics_csv.find('\n')));
  EXPECT_EQ(csv.rfind("step,time,harvest,store,carrying,delivered,ratio,storer_share,gathered_share,"
                     "finished_harvest,finished_store\n", 0),
            0u)
      << csv.substr(0, 200);
  // timeseries_every: 5.
  EXPECT_EQ(run->metrics().timeseries().size(), static_cast<std::size_t>(kHour / 5));
}

TEST_P(BothArenas, IsDeterministicPerSeed) {
  const auto a = runAbstract(GetParam(), {}, 7);
  const auto b = runAbstract(GetParam(), {}, 7);
  const auto c = runAbstract(GetParam(), {}, 8);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(metricsJson(*a), metricsJson(*b));
  EXPECT_EQ(timeseriesCsv(*a), timeseriesCsv(*b));
  EXPECT_NE(timeseriesCsv(*a), timeseriesCsv(*c));
  EXPECT_NE(metricsJson(*a), metricsJson(*c));
}

TEST_P(BothArenas, EveryWorkingRobotIsAHarvesterOrAStorerInEveryRow) {
  const auto run = runAbstract(GetParam(), {{"removed", "4"}, {"change_at", "1800"}}, 2);
  ASSERT_TRUE(run);
  const Metrics& m = run->metrics();
  const std::size_t harvest = column(m, "harvest"), store = column(m, "store");
  ASSERT_LT(harvest, m.subtasks().size());
  ASSERT_LT(store, m.subtasks().size());
  ASSERT_EQ(m.subtasks().size(), 2u);
  long previous_delivered = 0;
  for (const auto& row : m.timeseries()) {
    const long working = row.step <= 9000 ? 10 : 6;  // 4 leave before step 9000
    EXPECT_EQ(row.robots_per_subtask[harvest] + row.robots_per_subtask[store], working) << row.step;
    EXPECT_LE(row.carrying, working) << row.step;
    EXPECT_GE(row.carrying, 0) << row.step;
    EXPECT_GE(row.delivered, previous_delivered) << row.step;
    previous_delivered = row.delivered;
  }
}

INSTANTIATE_TEST_SUITE_P(E2, BothArenas, ::testing::Values("symmetric", "asymmetric"));

// Measured (seeds 1-5, N = 10, one hour): storer share 0.479-0.496 in the
// symmetric arena; ratio 0.406-0.422 in the asymmetric one, whose optimum
// r_t is 0.461 (error 0.04-0.055). The margin asked for is 0.1 in both:
// about twice the largest deviation seen.
TEST(AbstractTier, SettlesAtAnEvenSplitInTheSymmetricArena) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto run = runAbstract("symmetric", {}, seed);
    ASSERT_TRUE(run);
    const Json m = metricsOf(*run);
    EXPECT_EQ(number(m, "optimal_ratio"), 1);
    EXPECT_NEAR(number(m, "storer_share"), 0.5, 0.1) << "seed " << seed;
  }
}

TEST(AbstractTier, SettlesNearTheOptimalRatioInTheAsymmetricArena) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto run = runAbstract("asymmetric", {}, seed);
    ASSERT_TRUE(run);
    const Json m = metricsOf(*run);
    const double optimal = number(m, "optimal_ratio");
    EXPECT_NEAR(optimal, 0.461, 0.001);
    EXPECT_NEAR(number(m, "ratio"), optimal, 0.1) << "seed " << seed;
    EXPECT_NEAR(number(m, "ratio_error"), std::abs(number(m, "ratio") - optimal), 1e-12);
    // Fewer storers than harvesters: the store side is the short one.
    EXPECT_LT(number(m, "storer_share"), 0.4) << "seed " << seed;
  }
}

// A lone robot does both subtasks itself. Measured prey in the hour, seeds
// 1-3: symmetric physics 25, 23, 27 (mean 25) vs abstract 26, 26, 26;
// asymmetric physics 25, 26, 26 vs abstract 26, 26, 25. Single seeds differ
// by up to 13 % (23 vs 26), so the means of three seeds are compared.
class LoneRobot : public ::testing::TestWithParam<const char*> {};

TEST_P(LoneRobot, BothTiersDeliverTheSameWithinTenPercent) {
  double physics = 0, abstract = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto p = runTier("physics", GetParam(), {{"robots", "1"}}, seed);
    const auto a = runAbstract(GetParam(), {{"robots", "1"}}, seed);
    ASSERT_TRUE(p && a);
    physics += static_cast<double>(p->metrics().preyDelivered()) / 3;
    abstract += static_cast<double>(a->metrics().preyDelivered()) / 3;
    EXPECT_EQ(a->metrics().preyPassed(), 0);  // nobody to pass to
  }
  EXPECT_GT(physics, 15);
  EXPECT_NEAR(abstract, physics, 0.1 * physics) << "physics " << physics << ", abstract " << abstract;
}

INSTANTIATE_TEST_SUITE_P(E2, LoneRobot, ::testing::Values("symmetric", "asymmetric"));

// The first step whose row shows a delivery, or -1.
long firstDelivery(const SwarmRun& run) {
  for (const auto& row : run.metrics().timeseries())
    if (row.delivered > 0) return row.step;
  return -1;
}

TEST(AbstractTier, TravelTakesAsLongAsTheGeometryAndTheSpeedsSay) {
  // Symmetric arena: at the very least, prey goes from the source's edge
  // (x = 0.5) to the exchange zone (x = 2) at `speed`, then from there
  // (x >= 2) to the nest's edge (x = 4.5): 4 m. At 0.1 m/s that is 40 s =
  // 200 steps; at 0.05 m/s (set before the first step), 400 steps.
  const auto fast = runAbstract("symmetric", {{"robots", "1"}}, 1, 3000);
  ASSERT_TRUE(fast);
  EXPECT_GE(firstDelivery(*fast), 200);
  // A later `set` event is carried out by the agents: speed halves at 0 s.
  auto prepared = prepareFile(e2("symmetric"), {{"robots", "1"}, {"tier", "abstract"}}, 1, 3000);
  ASSERT_TRUE(prepared);
  auto definition = prepared->definition;
  scenario::EventDefinition slow;
  scenario::SetAction set{definition.groups[0].controller.params};
  set.params.push_back({"speed", "0.05"});
  slow.action = set;
  definition.events = {slow};
  auto slow_prepared = model::prepareRun(std::move(definition));
  ASSERT_TRUE(slow_prepared.ok()) << formatAll(slow_prepared.errors());
  auto run = model::buildRun(*slow_prepared);
  ASSERT_TRUE(run.ok()) << formatAll(run.errors());
  while (!(*run)->finished()) (*run)->step();
  EXPECT_GE(firstDelivery(**run), 400);
  ASSERT_GT(firstDelivery(*fast), 0);
  ASSERT_GT(firstDelivery(**run), 0);
  EXPECT_LT(firstDelivery(*fast), firstDelivery(**run));
  EXPECT_LT((*run)->metrics().preyDelivered(), fast->metrics().preyDelivered());
}

TEST(AbstractTier, RemovingFourAtHalfTimeLeavesSixAndStartsASecondSegment) {
  const auto run = runAbstract("asymmetric", {{"removed", "4"}, {"change_at", "1800"}}, 1);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->workingRobots(), 6);
  const Json m = metricsOf(*run);
  EXPECT_EQ(number(m, "robots"), 10);
  EXPECT_EQ(number(m, "robots_working_at_end"), 6);
  const Json* convergence = m.find("convergence");
  ASSERT_TRUE(convergence && convergence->type == Json::Type::array);
  ASSERT_EQ(convergence->items.size(), 2u);
  EXPECT_EQ(number(convergence->items[0], "from"), 0);
  EXPECT_EQ(number(convergence->items[1], "from"), 1800);
  // The six left still settle (measured: 90 s after the change, seed 1).
  EXPECT_GE(number(convergence->items[1], "time"), 90);  // half a window at the earliest
  EXPECT_LT(number(convergence->items[1], "time"), 1800);
  // The rows around the change: step 9000 is before it, 9005 after.
  const auto& rows = run->metrics().timeseries();
  const auto at = [&](long step) {
    return *std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.step == step; });
  };
  EXPECT_EQ(robotsIn(at(9000)), 10);
  EXPECT_EQ(robotsIn(at(9005)), 6);
  // Prey still flows after the change.
  EXPECT_GT(rows.back().delivered, at(9005).delivered + 50);
}

TEST(AbstractTier, DisabledAgentsStopWorkingAndAddedOnesJoin) {
  auto prepared = prepareFile(e2("symmetric"), {{"tier", "abstract"}}, 3, 3000);
  ASSERT_TRUE(prepared);
  auto definition = prepared->definition;
  scenario::EventDefinition disable, add;
  disable.action = scenario::DisableAction{{3, {}}};
  disable.at = 100;
  disable.step = 500;
  add.action = scenario::AddAction{5, definition.groups[0].placement};
  add.at = 200;
  add.step = 1000;
  definition.events = {disable, add};
  auto ready = model::prepareRun(std::move(definition));
  ASSERT_TRUE(ready.ok()) << formatAll(ready.errors());
  auto run = model::buildRun(*ready);
  ASSERT_TRUE(run.ok()) << formatAll(run.errors());
  while (!(*run)->finished()) (*run)->step();
  EXPECT_EQ((*run)->workingRobots(), 12);
  for (const auto& row : (*run)->metrics().timeseries())
    EXPECT_EQ(robotsIn(row), row.step <= 500 ? 10 : row.step <= 1000 ? 7 : 12) << row.step;
  EXPECT_EQ((*run)->metrics().populationChanges(), (std::vector<double>{100, 200}));
}

// The homing test controller, with zones in E2's order along x.
const std::string kHoming = R"(name: homing
tier: abstract
arena: {rectangle: [5, 2]}
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.5]}
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.0, 3.0]}
  - {name: nest, role: nest, ground: 0.25, stripe: [4.5, 5]}
robots:
  - group: couriers
    model: footbot_study
    count: 2
    placement: {stripe: [0, 2]}
    controller: {name: homing}
)";

TEST(AbstractTier, OnlyHarvesterStorerRobotsCanRunAbstract) {
  const auto prepared = prepareText(kHoming);
  ASSERT_TRUE(prepared);
  const auto run = model::buildRun(prepared);
  ASSERT_FALSE(run.ok());
  const Diagnostic& d = run.errors().front();
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 7);
  EXPECT_EQ(d.where.key_path, "tier");
  EXPECT_NE(d.message.find("harvester_storer"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("'couriers' runs 'homing'"), std::string::npos) << d.message;
}

TEST(AbstractTier, NeedsSourceExchangeAndNestInThatOrderAlongX) {
  const auto harvesters = replaced(kHoming, "{name: homing}", "{name: harvester_storer}");
  {
    const auto prepared = prepareText(harvesters);
    ASSERT_TRUE(prepared);
    EXPECT_TRUE(model::buildRun(prepared).ok());
  }
  const auto reversed =
      replaced(replaced(harvesters, "source, ground: 0.0, stripe: [0, 0.5]",
                        "source, ground: 0.0, stripe: [4.5, 5]"),
               "nest, ground: 0.25, stripe: [4.5, 5]", "nest, ground: 0.25, stripe: [0, 0.5]");
  {
    const auto prepared = prepareText(reversed);
    ASSERT_TRUE(prepared);
    const auto run = model::buildRun(prepared);
    ASSERT_FALSE(run.ok());
    EXPECT_EQ(run.errors().front().where.key_path, "tier");
    EXPECT_EQ(run.errors().front().where.line, 2);
    EXPECT_NE(run.errors().front().message.find("in that order along x"), std::string::npos)
        << run.errors().front().message;
  }
  const auto no_exchange = replaced(
      harvesters, "  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.0, 3.0]}\n", "");
  {
    const auto prepared = prepareText(no_exchange);
    ASSERT_TRUE(prepared);
    const auto run = model::buildRun(prepared);
    ASSERT_FALSE(run.ok());
    EXPECT_EQ(run.errors().front().where.key_path, "tier");
    EXPECT_NE(run.errors().front().message.find("a source, an exchange zone and a nest"),
              std::string::npos)
        << run.errors().front().message;
  }
}

}  // namespace
}  // namespace swarmsim::simulation
