// Scenario events (`events:`): every mistake is refused at load with its
// file, line, column and key path; a valid list comes out in firing order.
// The documents are kMinimal (9 lines, 3 walkers, which cannot be
// reconfigured) plus kRun (lines 10-12: a 20 s run at 0.2 s a step, then
// `events:`), so the first event is on line 13 and the n-th on line 12 + n.
#include <gtest/gtest.h>

#include <tuple>
#include <variant>
#include <vector>

#include "common/overloaded.h"
#include "scenario/scenario_test_support.h"

namespace swarmsim::scenario {
namespace {

using testing::hasError;
using testing::kMinimal;
using testing::kScenarioFile;
using testing::load;
using testing::loadValid;

// What an event does, by the key that names its action.
std::string actionOf(const EventDefinition& e) {
  return std::visit(Overloaded{[](const RemoveAction&) { return "remove"; },
                               [](const DisableAction&) { return "disable"; },
                               [](const AddAction&) { return "add"; },
                               [](const SetAction&) { return "set"; },
                               [](const PushAction&) { return "push"; },
                               [](const FaultAction&) { return "fault"; }},
                    e.action);
}

// How many robots it draws or adds.
long countOf(const EventDefinition& e) {
  return std::visit(Overloaded{[](const StruckRobots& struck) { return struck.count; },
                               [](const AddAction& add) { return add.count; },
                               [](const SetAction&) { return 0L; }},
                    e.action);
}

const std::string kRun = "control_steps: 100\nphysics: {control_step: 0.2}\nevents:\n";

std::string withEvents(const std::string& items) { return kMinimal + kRun + items; }

// Two groups of walkers (3 and 2 robots); `events:` is on line 17.
std::string twoGroups(const std::string& items) {
  return kMinimal +
         "  - group: runners\n"
         "    model: tiny.urdf\n"
         "    count: 2\n"
         "    placement: {stripe: [1, 1.5]}\n"
         "    controller: {name: walker}\n" +
         kRun + items;
}

// Harvester_storer robots (the built-in controllers: it can be
// reconfigured); `events:` is on line 13, the first event on line 14.
const std::string kHarvesters = R"(name: harvesters
control_steps: 100
arena:
  rectangle: [2, 1]
robots:
  - group: footbots
    model: tiny.urdf
    count: 4
    placement: {stripe: [0, 0.5]}
    controller:
      name: harvester_storer
      params: {speed: 0.1, switching: sigmoid}
events:
)";

Result<ScenarioDefinition> loadBuiltin(const std::string& text) {
  LoadOptions options;  // no registry: the built-in controllers
  return loadScenarioText(text, kScenarioFile, options);
}

// --- errors -----------------------------------------------------------------

TEST(EventErrors, APushNeedsAnImpulseAndOnlyAPushHasOne) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, push: [1]}\n")), 13, 5, "events[0]",
                       "a 'push' event needs an 'impulse' [x, y, z] in N s"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, remove: 1, impulse: [1, 0, 0]}\n")), 13, 33,
                       "events[0].impulse", "only a 'push' event has an 'impulse'"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, push: [1], impulse: [1, 0]}\n")), 13, 33,
                       "events[0].impulse", ""));
  const auto pushed = load(withEvents("  - {at: 5, push: 2, impulse: [0, 0, 3]}\n"));
  ASSERT_TRUE(pushed.ok()) << formatAll(pushed.errors());
  const auto& push = std::get<PushAction>(pushed->events[0].action);
  EXPECT_EQ(push.count, 2);
  EXPECT_EQ(push.impulse, world::Vec3(0, 0, 3));
}

// A pushed robot goes on working: it can be pushed again, or removed.
TEST(EventErrors, PushedRobotsStillWork) {
  EXPECT_TRUE(load(withEvents("  - {at: 5, push: 3, impulse: [1, 0, 0]}\n"
                              "  - {at: 6, push: [2], impulse: [1, 0, 0]}\n"
                              "  - {at: 7, remove: 3}\n"))
                  .ok());
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, remove: [2]}\n"
                                      "  - {at: 6, push: [2], impulse: [1, 0, 0]}\n")),
                       14, 20, "events[1].push[0]", "robot 2 is already removed or disabled by then"));
}

TEST(EventErrors, AFaultBreaksExactlyOnePart) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, fault: [1]}\n")), 13, 5, "events[0]",
                       "expected one of sensor, wheels, gripper, battery"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, fault: [1], wheels: 0.5, gripper: jammed}\n")),
                       13, 47, "events[0].gripper", "give only one of"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, fault: [1], sensor: light_ring}\n")), 13, 5,
                       "events[0]", "a sensor fault needs a 'mode': stuck, noisy or silent"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, fault: [1], sensor: light_ring, mode: stuck, noise: 0.5}\n")),
                       13, 65, "events[0].noise", "only a noisy sensor has a 'noise'"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, fault: [1], wheels: 1.5}\n")), 13, 33,
                       "events[0].wheels", "[0, 1]"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, fault: [1], gripper: broken}\n")), 13, 34,
                       "events[0].gripper", "unknown value 'broken'; valid: jammed"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, fault: [1], wheels: 0.5, mode: stuck}\n")), 13,
                       44, "events[0].mode", "only a sensor fault has a 'mode'"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, remove: 1, battery: empty}\n")), 13, 33,
                       "events[0].battery", "only a 'fault' event has a 'battery'"));
  const auto noisy = load(withEvents("  - {at: 5, fault: 2, sensor: light_ring, mode: noisy, noise: 0.3}\n"));
  ASSERT_TRUE(noisy.ok()) << formatAll(noisy.errors());
  const FaultDefinition& fault = std::get<FaultAction>(noisy->events[0].action).fault;
  EXPECT_EQ(fault.kind, FaultDefinition::Kind::sensor);
  EXPECT_EQ(fault.sensor, "light_ring");
  EXPECT_EQ(fault.mode, FaultDefinition::Mode::noisy);
  EXPECT_EQ(fault.noise, 0.3);
  EXPECT_EQ(countOf(noisy->events[0]), 2);
}

TEST(EventErrors, TheWatchdogsChoiceIsStopOrRemove) {
  const auto chosen = load(kMinimal + "physics: {on_fault: remove}\n");
  ASSERT_TRUE(chosen.ok()) << formatAll(chosen.errors());
  EXPECT_EQ(chosen->on_physics_fault, OnPhysicsFault::remove);
  EXPECT_EQ(load(kMinimal)->on_physics_fault, OnPhysicsFault::stop);
  EXPECT_TRUE(hasError(load(kMinimal + "physics: {on_fault: ignore}\n"), 10, 21,
                       "physics.on_fault", "unknown value 'ignore'; valid: stop, remove"));
  // The old spelling: a disabled robot stays in the world, this one leaves it.
  const auto old = load(kMinimal + "physics: {on_fault: disable}\n");
  ASSERT_FALSE(old);
  EXPECT_EQ(old.errors()[0].format(),
            kScenarioFile + ":10:21: physics.on_fault: 'disable' is now called 'remove' (the robot leaves the world)");
}

TEST(EventErrors, AnEventAfterTheEndOfTheRunIsLocatedAtItsTime) {
  const auto result = load(withEvents("  - {at: 30, remove: 1}\n"));
  EXPECT_TRUE(hasError(result, 13, 10, "events[0].at", "the run ends at 20 s"));
  ASSERT_FALSE(result);
  EXPECT_EQ(result.errors()[0].format(),
            kScenarioFile +
                ":13:10: events[0].at: must come before the run ends at 20 s (the last control "
                "step starts at 19.8 s)");
  // The last step of the run (step 99 of 0-99) is still in it; the end
  // itself is not, nor a time that rounds to it.
  EXPECT_TRUE(load(withEvents("  - {at: 19.8, remove: 1}\n")).ok());
  EXPECT_FALSE(load(withEvents("  - {at: 20, remove: 1}\n")).ok());
  EXPECT_FALSE(load(withEvents("  - {at: 19.95, remove: 1}\n")).ok());
}

TEST(EventErrors, RemovingMoreRobotsThanTheGroupHasIsRefused) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 10, remove: 5}\n")), 13, 22, "events[0].remove",
                       "cannot remove 5 robots: group 'walkers' has 3 working at 10 s"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 10, disable: 4}\n")), 13, 23,
                       "events[0].disable",
                       "cannot disable 4 robots: group 'walkers' has 3 working at 10 s"));
  EXPECT_TRUE(load(withEvents("  - {at: 10, remove: 3}\n")).ok());
}

TEST(EventErrors, TheRobotsWorkingAreCountedFromEarlierEvents) {
  // By 10 s only one walker is left.
  const auto result = load(withEvents("  - {at: 5, remove: 2}\n"
                                      "  - {at: 10, disable: 2}\n"));
  EXPECT_TRUE(hasError(result, 14, 23, "events[1].disable",
                       "cannot disable 2 robots: group 'walkers' has 1 working at 10 s"));
  ASSERT_FALSE(result);
  EXPECT_EQ(result.errors().size(), 1u) << formatAll(result.errors());
  // Robots that join count as working from then on.
  EXPECT_TRUE(load(withEvents("  - {at: 5, add: 2}\n"
                              "  - {at: 10, remove: 5}\n"))
                  .ok());
}

TEST(EventErrors, EventsWrittenOutOfOrderAreCountedInTimeOrder) {
  // Written first, fires second: by 10 s only one walker is left.
  const auto result = load(withEvents("  - {at: 10, disable: 2}\n"
                                      "  - {at: 5, remove: 2}\n"));
  EXPECT_TRUE(hasError(result, 13, 23, "events[0].disable",
                       "cannot disable 2 robots: group 'walkers' has 1 working at 10 s"));
  // Robots that join count as working from then on, whatever the file order.
  const auto joined = load(withEvents("  - {at: 10, remove: 5}\n"
                                      "  - {at: 5, add: 2}\n"));
  ASSERT_TRUE(joined.ok()) << formatAll(joined.errors());
  ASSERT_EQ(joined->events.size(), 2u);
  EXPECT_EQ(actionOf(joined->events[0]), "add");
  EXPECT_EQ(actionOf(joined->events[1]), "remove");
  EXPECT_EQ(countOf(joined->events[1]), 5);
}

TEST(EventErrors, RobotIdsMustExistByThen) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, remove: [1, 3]}\n")), 13, 25,
                       "events[0].remove[1]", "no robot 3 at 5 s (ids 0 to 2)"));
  // Robot 4 exists once two have joined, not before.
  EXPECT_TRUE(load(withEvents("  - {at: 5, add: 2}\n  - {at: 10, disable: [4]}\n")).ok());
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 2, disable: [4]}\n  - {at: 5, add: 2}\n")), 13,
                       23, "events[0].disable[0]", "no robot 4 at 2 s (ids 0 to 2)"));
  // At the same time, in file order: the robots join, then one is removed.
  EXPECT_TRUE(load(withEvents("  - {at: 5, add: 2}\n  - {at: 5, remove: [3]}\n")).ok());
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, remove: [3]}\n  - {at: 5, add: 2}\n")), 13,
                       22, "events[0].remove[0]", "no robot 3 at 5 s (ids 0 to 2)"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 5, remove: [-1]}\n")), 13, 22,
                       "events[0].remove[0]", ">= 0"));
}

TEST(EventErrors, ARobotCanBeNamedOnlyOnce) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, disable: [1]}\n  - {at: 2, remove: [1]}\n")),
                       14, 22, "events[1].remove[0]",
                       "robot 1 is already removed or disabled by then"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, remove: [2, 2]}\n")), 13, 25,
                       "events[0].remove[1]", "robot 2 is already removed or disabled by then"));
}

TEST(EventErrors, RobotsNamedByIdAreNotCountedTwice) {
  // After [0, 1] are gone, one walker is left for a draw.
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, remove: [0, 1]}\n  - {at: 2, remove: 2}\n")),
                       14, 21, "events[1].remove",
                       "cannot remove 2 robots: group 'walkers' has 1 working at 2 s"));
  EXPECT_TRUE(load(withEvents("  - {at: 1, remove: [0, 1]}\n  - {at: 2, remove: 1}\n")).ok());
}

TEST(EventErrors, AnUnknownGroupIsLocatedAtItsName) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, remove: 1, group: runners}\n")), 13, 31,
                       "events[0].group", "no robot group 'runners'"));
}

TEST(EventErrors, SeveralGroupsNeedTheGroupNamed) {
  EXPECT_TRUE(hasError(load(twoGroups("  - {at: 1, remove: 1}\n")), 18, 5, "events[0]",
                       "say which 'group' (the scenario has several)"));
  EXPECT_TRUE(hasError(load(twoGroups("  - {at: 1, remove: 3, group: runners}\n")), 18, 21,
                       "events[0].remove",
                       "cannot remove 3 robots: group 'runners' has 2 working at 1 s"));
  const auto s = loadValid(twoGroups("  - {at: 1, remove: 2, group: runners}\n"
                                     "  - {at: 1, remove: [0, 1]}\n"));
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].group, 1u);
  EXPECT_EQ(countOf(s.events[0]), 2);
  EXPECT_EQ(std::get<RemoveAction>(s.events[1].action).robots, (std::vector<long>{0, 1}));
  // Runners were drawn: naming one after that could name one already gone.
  EXPECT_TRUE(hasError(load(twoGroups("  - {at: 1, remove: 1, group: runners}\n"
                                      "  - {at: 2, remove: [4]}\n")),
                       19, 22, "events[1].remove[0]",
                       "robots of group 'runners' were drawn at random by an earlier event"));
  // Named first, drawn after: the draw takes only robots still working.
  EXPECT_TRUE(load(twoGroups("  - {at: 1, remove: [4]}\n"
                             "  - {at: 2, remove: 1, group: runners}\n"))
                  .ok());
  EXPECT_TRUE(hasError(load(twoGroups("  - {at: 1, remove: [0], group: runners}\n")), 18, 33,
                       "events[0].group", "robots named by id need no group"));
}

TEST(EventErrors, PlacementBelongsToAddEventsOnly) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, remove: 1, placement: {stripe: [0, 1]}}\n")),
                       13, 35, "events[0].placement", "only an 'add' event has a 'placement'"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, add: 1, placement: {stripe: [3, 4]}}\n")), 13,
                       41, "events[0].placement.stripe", "does not overlap the arena"));
}

TEST(EventErrors, AnEventDoesExactlyOneThing) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1}\n")), 13, 5, "events[0]",
                       "expected one of remove, disable, add, set, push, fault"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, remove: 1, add: 1}\n")), 13, 29,
                       "events[0].add", "give only one of remove, disable, add, set, push, fault; 'remove' is given already"));
  EXPECT_TRUE(hasError(load(withEvents("  - {remove: 1}\n")), 13, 5, "events[0].at",
                       "missing required key 'at'"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: -1, remove: 1}\n")), 13, 10, "events[0].at",
                       ">= 0"));
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, kill: 1}\n")), 13, 13, "events[0].kill",
                       "unknown key 'kill'"));
}

TEST(EventErrors, AControllerThatCannotBeReconfiguredRefusesSet) {
  EXPECT_TRUE(hasError(load(withEvents("  - {at: 1, set: {theta_max: 10}}\n")), 13, 18,
                       "events[0].set",
                       "controller 'walker' cannot change its parameters during a run"));
}

TEST(EventErrors, ABadParameterInSetIsLocatedAtItsKey) {
  const auto result = loadBuiltin(kHarvesters + "  - {at: 1, set: {speed: 5, sped: 0.1}}\n");
  EXPECT_TRUE(hasError(result, 14, 19, "events[0].set.speed",
                       "parameter 'speed': value 5 is outside [0.01, 1]"));
  EXPECT_TRUE(hasError(result, 14, 29, "events[0].set.sped", "unknown parameter 'sped'"));
  EXPECT_TRUE(hasError(loadBuiltin(kHarvesters + "  - {at: 1, set: {switching: random}}\n"), 14,
                       19, "events[0].set.switching", "unknown value 'random'"));
}

// --- valid lists ------------------------------------------------------------

TEST(EventLists, AValidListLoadsWithStepsAndWhatEachDoes) {
  const auto s = loadValid(withEvents("  - {at: 1.25, remove: 1}\n"
                                      "  - {at: 1.35, disable: 1}\n"
                                      "  - {at: 12, add: 2, placement: {stripe: [1, 2]}}\n"
                                      "  - {at: 12, disable: 1}\n"
                                      "  - {at: 12, remove: 1}\n"));
  ASSERT_EQ(s.events.size(), 5u);
  // step = round(at / 0.2): 6.25 -> 6, 6.75 -> 7.
  const std::vector<std::pair<std::string, long>> expected{
      {"remove", 6}, {"disable", 7}, {"add", 60}, {"disable", 60}, {"remove", 60}};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(actionOf(s.events[k]), expected[k].first) << k;
    EXPECT_EQ(s.events[k].step, expected[k].second) << k;
    EXPECT_EQ(s.events[k].where.line, static_cast<int>(13 + k)) << k;
  }
  EXPECT_DOUBLE_EQ(s.events[0].at, 1.25);
  EXPECT_EQ(countOf(s.events[0]), 1);
  EXPECT_TRUE(std::get<RemoveAction>(s.events[0].action).robots.empty());
  EXPECT_EQ(countOf(s.events[2]), 2);
  const auto& placement = std::get<AddAction>(s.events[2].action).placement;
  EXPECT_TRUE(placement.contains({1.5, 0.5}));
  EXPECT_FALSE(placement.contains({0.25, 0.5}));
  EXPECT_EQ(countOf(s.events[3]), 1);
  EXPECT_EQ(s.robotCount(), 3);
  EXPECT_EQ(s.robotCapacity(), 5);
}

TEST(EventLists, EventsWrittenOutOfOrderComeSortedByStep) {
  const auto s = loadValid(withEvents("  - {at: 12, add: 2, placement: {stripe: [1, 2]}}\n"
                                      "  - {at: 1.25, remove: 1}\n"
                                      "  - {at: 12, disable: 1}\n"
                                      "  - {at: 1.35, disable: 1}\n"
                                      "  - {at: 12, remove: 1}\n"));
  ASSERT_EQ(s.events.size(), 5u);
  // By step; at the same step, in file order; each keeps where it was written.
  const std::vector<std::tuple<std::string, long, int>> expected{
      {"remove", 6, 14}, {"disable", 7, 16}, {"add", 60, 13}, {"disable", 60, 15}, {"remove", 60, 17}};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(actionOf(s.events[k]), std::get<0>(expected[k])) << k;
    EXPECT_EQ(s.events[k].step, std::get<1>(expected[k])) << k;
    EXPECT_EQ(s.events[k].where.line, std::get<2>(expected[k])) << k;
  }
  EXPECT_EQ(countOf(s.events[2]), 2);
  EXPECT_EQ(countOf(s.events[3]), 1);
  // The document as written, not rewritten by the sort.
  EXPECT_EQ(s.resolved_yaml.find('&'), std::string::npos) << s.resolved_yaml;
  EXPECT_NE(s.resolved_yaml.find("{at: 12, add: 2"), std::string::npos) << s.resolved_yaml;
  // Parameter changes build on each other in firing order too.
  const auto set = loadBuiltin(kHarvesters + "  - {at: 2, set: {speed: 0.05}}\n"
                                             "  - {at: 1, set: {a: 30}}\n");
  ASSERT_TRUE(set.ok()) << formatAll(set.errors());
  ASSERT_EQ(set->events.size(), 2u);
  EXPECT_EQ(set->events[0].step, 5);
  EXPECT_EQ(set->events[1].step, 10);
  bool slower = false;
  for (const auto& p : std::get<SetAction>(set->events[1].action).params)
    slower |= p.key == "speed" && p.text == "0.05";
  EXPECT_TRUE(slower);
}

TEST(EventLists, ThreeEventsInTimeOrderAllLoad) {
  const auto s = loadValid(withEvents("  - {at: 1, remove: 1}\n"
                                      "  - {at: 2, add: 2}\n"
                                      "  - {at: 3, disable: 1}\n"));
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(actionOf(s.events[0]), "remove");
  EXPECT_EQ(countOf(s.events[0]), 1);
  EXPECT_EQ(actionOf(s.events[1]), "add");
  EXPECT_EQ(countOf(s.events[1]), 2);
  EXPECT_EQ(actionOf(s.events[2]), "disable");
  EXPECT_EQ(countOf(s.events[2]), 1);
  EXPECT_EQ(s.resolved_yaml.find('&'), std::string::npos) << s.resolved_yaml;
}

TEST(EventLists, AnAddEventWithoutPlacementUsesTheGroupsPlacement) {
  const auto s = loadValid(withEvents("  - {at: 1, add: 2}\n"));
  ASSERT_EQ(s.events.size(), 1u);
  const auto& placement = std::get<AddAction>(s.events[0].action).placement;
  EXPECT_TRUE(placement.contains({0.25, 0.5}));
  EXPECT_FALSE(placement.contains({1.0, 0.5}));
  EXPECT_EQ(s.events[0].group, 0u);
}

TEST(EventLists, ACountOfZeroIsNoEvent) {
  for (const char* item : {"  - {at: 1, remove: 0}\n", "  - {at: 1, disable: 0}\n",
                           "  - {at: 1, add: 0}\n", "  - {at: 1, remove: []}\n"}) {
    const auto s = loadValid(withEvents(item));
    EXPECT_TRUE(s.events.empty()) << item;
    EXPECT_EQ(s.robotCapacity(), 3) << item;
  }
  // Not even when it would be after the end (the E2 scenarios' default).
  EXPECT_TRUE(loadValid(withEvents("  - {at: 1800, remove: 0}\n")).events.empty());
}

TEST(EventLists, ParameterSubstitutionReachesEvents) {
  const auto s = loadValid(withEvents("  - {at: \"${when}\", remove: \"${gone}\"}\n") +
                           "parameters: {when: 4, gone: 2}\n");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].step, 20);
  EXPECT_EQ(countOf(s.events[0]), 2);
}

TEST(EventLists, SetEventsCarryTheGroupsWholeParameterList) {
  const auto result = loadBuiltin(kHarvesters + "  - {at: 1, set: {a: 30}}\n"
                                                "  - {at: 2, set: {speed: 0.05}}\n");
  ASSERT_TRUE(result.ok()) << formatAll(result.errors());
  const auto& events = result->events;
  ASSERT_EQ(events.size(), 2u);
  const auto value = [](const EventDefinition& e, const std::string& key) -> std::string {
    for (const auto& p : std::get<SetAction>(e.action).params)
      if (p.key == key) return p.text;
    return "(absent)";
  };
  // Fires first: the group's own parameters with a changed.
  EXPECT_EQ(value(events[0], "a"), "30");
  EXPECT_EQ(value(events[0], "speed"), "0.1");
  EXPECT_EQ(value(events[0], "switching"), "sigmoid");
  // Fires second: builds on the first.
  EXPECT_EQ(value(events[1], "a"), "30");
  EXPECT_EQ(value(events[1], "speed"), "0.05");
  EXPECT_EQ(value(events[1], "switching"), "sigmoid");
}

}  // namespace
}  // namespace swarmsim::scenario
