#pragma once
// Shared by the scenario tests: a registry with one test controller, and
// loading inline scenario text as if it were a file beside the test models.
#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario_loader.h"

namespace swarmsim::scenario::testing {

// Not on disk: relative model paths resolve beside it, in tests/data/scenario.
inline const std::string kScenarioFile = SWARMSIM_TEST_DATA "/scenario/inline.yaml";

// A minimal valid scenario; line 7 is `count`, line 9 the controller.
inline const std::string kMinimal = R"(name: minimal
arena:
  rectangle: [2, 1]
robots:
  - group: walkers
    model: tiny.urdf
    count: 3
    placement: {stripe: [0, 0.5]}
    controller: {name: walker}
)";

// "walker": theta_max (number, [0, 1000]) and strategy (partitioned | non_partitioned);
// it reports the subtasks of the spec's task graphs (harvest, store, blue,
// red, collect_blue, transport_blue, collect_red, transport_red, explore,
// locate, clear, transport).
plugins::Catalogue& testCatalogue();
LoadOptions testOptions();

Result<ScenarioDefinition> load(const std::string& text, const LoadOptions& options = testOptions());
// Loads text that must be valid; a failure reports every diagnostic.
ScenarioDefinition loadValid(const std::string& text, const LoadOptions& options = testOptions());

// Success when one diagnostic has this place and its message contains `text`.
::testing::AssertionResult hasError(const Result<ScenarioDefinition>& result, int line,
                                    int column, const std::string& key_path,
                                    const std::string& text);

}  // namespace swarmsim::scenario::testing
