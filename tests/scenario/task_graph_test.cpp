// Task dependency graphs in the scenario (`tasks`): the spec's examples
// (../shared/spec/task-graphs.md) load with their ranks and notation, and
// graphs that are not well formed are located errors.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "scenario/scenario_test_support.h"

namespace swarmsim::scenario {
namespace {

using testing::hasError;
using testing::kMinimal;
using testing::load;
using testing::loadValid;

// kMinimal is 9 lines: `tasks:` is line 10, its first task line 11.
std::string withTasks(const std::string& tasks) { return kMinimal + "tasks:\n" + tasks; }

TEST(TaskGraph, E1IsHarvestThenStoreOfRankOne) {
  const auto s = loadValid(withTasks("  foraging: {sequence: [harvest, store]}\n"));
  EXPECT_EQ(s.tasks.rank(), 1);
  EXPECT_EQ(s.tasks.expression(), "harvest (+) store");
  EXPECT_EQ(s.tasks.subtasks(), (std::vector<std::string>{"harvest", "store"}));
}

TEST(TaskGraph, E5IsBlueAndRedInParallelWithARatio) {
  const auto s = loadValid(withTasks("  foraging: {parallel: [blue, red], ratio: {blue: 2, red: 1}}\n"));
  EXPECT_EQ(s.tasks.rank(), 1);
  EXPECT_EQ(s.tasks.expression(), "blue || red");
  const tasks::Task& mission = s.tasks.tasks[s.tasks.global];
  ASSERT_EQ(mission.constraints.size(), 1u);
  EXPECT_EQ(mission.constraints[0].weights, (std::vector<double>{2, 1}));
}

TEST(TaskGraph, E6IsTwoDeliveryLinesOfRankTwo) {
  // The mission last: a part may name a task defined further down or up.
  const auto s = loadValid(withTasks(R"(  blue_line: {sequence: [collect_blue, transport_blue]}
  red_line: {sequence: [collect_red, transport_red]}
  warehouse: {parallel: [blue_line, red_line], ratio: {blue_line: 1, red_line: 1}}
)"));
  EXPECT_EQ(s.tasks.rank(), 2);
  EXPECT_EQ(s.tasks.tasks[s.tasks.global].name, "warehouse");
  EXPECT_EQ(s.tasks.expression(),
            "(collect_blue (+) transport_blue) || (collect_red (+) transport_red)");
}

TEST(TaskGraph, E7HasInstancesMadeAtRunTimeAndRankThree) {
  const auto s = loadValid(withTasks(R"(  mission: {parallel: [explore, rescue*]}
  rescue: {sequence: [locate, free, transport]}
  free: {parallel: [clear*]}
)"));
  EXPECT_EQ(s.tasks.rank(), 3);
  EXPECT_EQ(s.tasks.expression(), "explore || (locate (+) clear* (+) transport)*");
  const std::string dot = tasks::dot(s.tasks, s.name);
  EXPECT_NE(dot.find("//   free = clear* in parallel  (rank 1)"), std::string::npos) << dot;
  EXPECT_NE(dot.find("label=\"rescue* (rank 2)\""), std::string::npos) << dot;
  EXPECT_NE(dot.find("label=\"clear*\""), std::string::npos) << dot;
}

TEST(TaskGraph, DotWiresSequencesInARowAndParallelPartsSideBySide) {
  const auto s = loadValid(withTasks(R"(  blue_line: {sequence: [collect_blue, transport_blue]}
  red_line: {sequence: [collect_red, transport_red]}
  warehouse: {parallel: [blue_line, red_line], ratio: {blue_line: 2, red_line: 1}}
)"));
  const std::string dot = tasks::dot(s.tasks, s.name);
  const auto id = [&](const std::string& name) {
    for (std::size_t t = 0; t < s.tasks.tasks.size(); ++t)
      if (s.tasks.tasks[t].name == name) return "task" + std::to_string(t);
    return std::string("none");
  };
  for (const std::string& edge :
       {"start -> " + id("collect_blue"), "start -> " + id("collect_red"),
        id("collect_blue") + " -> " + id("transport_blue"),
        id("collect_red") + " -> " + id("transport_red"), id("transport_blue") + " -> end",
        id("transport_red") + " -> end"})
    EXPECT_NE(dot.find("  " + edge + ";"), std::string::npos) << edge << "\n" << dot;
  EXPECT_NE(dot.find("warehouse (rank 2)\\nratio 2 : 1"), std::string::npos) << dot;
  EXPECT_EQ(dot.find("start -> " + id("transport_blue")), std::string::npos);
}

TEST(TaskGraph, ACycleIsLocatedWhereItCloses) {
  const auto result = load(withTasks(R"(  mission: {parallel: [explore, rescue]}
  rescue: {sequence: [locate, free]}
  free: {sequence: [clear, rescue]}
)"));
  EXPECT_TRUE(hasError(result, 13, 28, "tasks.free.sequence[1]",
                       "'rescue' makes a cycle: rescue -> free -> rescue"));
}

TEST(TaskGraph, TwoMissionsAreAnError) {
  const auto result = load(withTasks(R"(  one: {sequence: [harvest, store]}
  two: {parallel: [blue, red]}
)"));
  EXPECT_TRUE(hasError(result, 12, 8, "tasks.two", "'two' is part of no task, nor is 'one'"));
}

TEST(TaskGraph, ATaskIsPartOfOneTaskOnly) {
  const auto result = load(withTasks(R"(  warehouse: {parallel: [blue_line, red_line]}
  blue_line: {sequence: [collect_blue, transport]}
  red_line: {sequence: [collect_red, transport]}
)"));
  EXPECT_TRUE(hasError(result, 13, 38, "tasks.red_line.sequence[1]",
                       "'transport' is already part of 'blue_line'"));
}

TEST(TaskGraph, ARatioOnASequenceIsAnError) {
  const auto result = load(withTasks("  foraging: {sequence: [harvest, store], ratio: {harvest: 1, store: 1}}\n"));
  EXPECT_TRUE(hasError(result, 11, 49, "tasks.foraging.ratio",
                       "a ratio constrains a parallel task; 'foraging' is sequential"));
}

TEST(TaskGraph, ARatioPartMustBePositive) {
  const auto result = load(withTasks("  foraging: {parallel: [blue, red], ratio: {blue: 2, red: 0}}\n"));
  EXPECT_TRUE(hasError(result, 11, 59, "tasks.foraging.ratio.red", "expected a value > 0, got 0"));
  const auto negative = load(withTasks("  foraging: {parallel: [blue, red], ratio: {blue: -1, red: 1}}\n"));
  EXPECT_TRUE(hasError(negative, 11, 51, "tasks.foraging.ratio.blue", "expected a value > 0, got -1"));
}

TEST(TaskGraph, ARatioNamesEveryPartAndNothingElse) {
  const auto missing = load(withTasks("  foraging: {parallel: [blue, red], ratio: {blue: 2}}\n"));
  EXPECT_TRUE(hasError(missing, 11, 44, "tasks.foraging.ratio", "missing: red"));
  const auto stranger = load(withTasks("  foraging: {parallel: [blue, red], ratio: {blue: 2, green: 1, red: 1}}\n"));
  EXPECT_TRUE(hasError(stranger, 11, 54, "tasks.foraging.ratio.green",
                       "'green' is not a part of 'foraging'; its parts: blue, red"));
}

TEST(TaskGraph, ACompositeNeedsTwoPartsOrInstances) {
  const auto result = load(withTasks("  foraging: {sequence: [harvest]}\n"));
  EXPECT_TRUE(hasError(result, 11, 13, "tasks.foraging",
                       "a sequential task needs two parts or more (or one with *"));
}

TEST(TaskGraph, ARoleNoRobotReportsIsLocatedWithTheRolesThereAre) {
  const auto result = load(withTasks("  delivery: {sequence: [collect, transport]}\n"));
  EXPECT_TRUE(hasError(result, 11, 25, "tasks.delivery.sequence[0]",
                       "no robot here works on 'collect': the scenario's controllers (walker) "
                       "report blue, clear, collect_blue, collect_red"));
}

TEST(TaskGraph, ATaskNeedsSequenceOrParallel) {
  const auto result = load(withTasks("  foraging: {parts: [harvest, store]}\n"));
  EXPECT_TRUE(hasError(result, 11, 14, "tasks.foraging.parts", "unknown key"));
  const auto both = load(withTasks("  foraging: {sequence: [harvest, store], parallel: [blue, red]}\n"));
  EXPECT_FALSE(both.ok());
}

// What each part delivered: a sequence what its last subtask finished.
TEST(TaskGraph, ARatioIsReadFromWhatEachLineDelivered) {
  const auto s = loadValid(withTasks(R"(  blue_line: {sequence: [collect_blue, transport_blue]}
  red_line: {sequence: [collect_red, transport_red]}
  warehouse: {parallel: [blue_line, red_line], ratio: {blue_line: 2, red_line: 1}}
)"));
  const tasks::Task& warehouse = s.tasks.tasks[s.tasks.global];
  const auto units = [](std::map<std::string, double> finished) {
    return tasks::Progress{[finished](const std::string& name) {
                             const auto it = finished.find(name);
                             return it == finished.end() ? 0.0 : it->second;
                           },
                           [](const std::string&) { return 0.0; }};
  };
  // Collected but not yet transported counts for nothing.
  const auto none = tasks::readRatio(s.tasks, s.tasks.global, warehouse.constraints[0],
                                     units({{"collect_blue", 5}}));
  EXPECT_TRUE(none.shares.empty());
  EXPECT_FALSE(none.error);
  const auto on_target = tasks::readRatio(s.tasks, s.tasks.global, warehouse.constraints[0],
                                          units({{"collect_blue", 9}, {"transport_blue", 8},
                                                 {"transport_red", 4}}));
  ASSERT_EQ(on_target.shares.size(), 2u);
  EXPECT_DOUBLE_EQ(on_target.shares[0], 2.0 / 3);
  EXPECT_DOUBLE_EQ(*on_target.error, 0);
  // All blue: a third of the deliveries should have been red.
  const auto all_blue = tasks::readRatio(s.tasks, s.tasks.global, warehouse.constraints[0],
                                         units({{"transport_blue", 6}}));
  EXPECT_DOUBLE_EQ(*all_blue.error, 1.0 / 3);
  EXPECT_DOUBLE_EQ(tasks::delivered(s.tasks, s.tasks.global, units({{"transport_blue", 6}, {"transport_red", 2}})), 8);
}

// A line that delivers objects counts what was stored of its type, not
// what its last subtask finished (each porter reports its own unit).
TEST(TaskGraph, ALineThatDeliversObjectsCountsThoseStored) {
  const std::string objects = R"(obstacles:
  - {name: b, size: [0.1, 0.1, 0.1], position: [0.5, 0.5], type: blue}
  - {name: r, size: [0.1, 0.1, 0.1], position: [1.5, 0.5], type: red}
)";
  std::string text = kMinimal;
  text.replace(text.find("    controller:"), 15, "    level_of_detail: dynamic\n    controller:");
  const auto s = loadValid(text + objects + R"(tasks:
  blue_line: {sequence: [collect_blue, transport_blue], delivers: blue}
  red_line: {sequence: [collect_red, transport_red], delivers: red}
  warehouse: {parallel: [blue_line, red_line], ratio: {blue_line: 1, red_line: 1}}
)");
  const tasks::Progress progress{[](const std::string&) { return 30.0; },  // porters' units
                                 [](const std::string& type) { return type == "blue" ? 3.0 : 1.0; }};
  const auto reading = tasks::readRatio(s.tasks, s.tasks.global, s.tasks.tasks[s.tasks.global].constraints[0], progress);
  ASSERT_EQ(reading.shares.size(), 2u);
  EXPECT_DOUBLE_EQ(reading.shares[0], 0.75);
  EXPECT_DOUBLE_EQ(*reading.error, 0.25);
}

TEST(TaskGraph, ATaskDeliversATypeTheObstaclesHave) {
  const auto result = load(withTasks("  line: {sequence: [collect_blue, transport_blue], delivers: blue}\n"));
  EXPECT_TRUE(hasError(result, 11, 62, "tasks.line.delivers", "no obstacle has type 'blue'; the scenario's types: none"));
}

}  // namespace
}  // namespace swarmsim::scenario
