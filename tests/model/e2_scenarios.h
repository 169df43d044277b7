#pragma once
// The E2 arenas (scenarios/abstract), loaded as a user would, and edits of
// their controller parameters, for the tier 1 tests.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "scenario/scenario_loader.h"

namespace swarmsim::model::testing {

// `parameters` are the scenario's own (robots, a, c, onset, ...).
inline scenario::ScenarioDefinition e2(const std::string& arena,
                                       const std::map<std::string, std::string>& parameters = {}) {
  scenario::LoadOptions options;
  options.parameters = parameters;
  auto s =
      scenario::loadScenario(SWARMSIM_SOURCE_DIR "/scenarios/abstract/" + arena + ".yaml", options);
  EXPECT_TRUE(s.ok()) << formatAll(s.errors());
  return s.value();
}

// Sets a harvester_storer parameter of the first group, as if written in the file.
inline void setControllerParam(scenario::ScenarioDefinition& s, const std::string& key,
                               const std::string& text) {
  auto& params = s.groups[0].controller.params;
  for (auto& entry : params)
    if (entry.key == key) {
      entry.text = text;
      return;
    }
  params.push_back({key, text});
}

}  // namespace swarmsim::model::testing
