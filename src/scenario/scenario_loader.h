#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "plugins/catalogue.h"
#include "scenario/scenario.h"

namespace swarmsim::scenario {

struct LoadOptions {
  std::map<std::string, std::string> parameters;  // --param name=value
  std::optional<std::uint64_t> seed;              // --seed
  // Directories searched for a `model: NAME` that is not a path.
  std::vector<std::string> model_path;
  // Where the scenario's plugins are loaded and its controller and
  // observer names looked up; nullptr = plugins::processCatalogue().
  plugins::Catalogue* catalogue = nullptr;
};

// The directories in SWARMSIM_MODEL_PATH (colon-separated), in order.
std::vector<std::string> modelPathFromEnvironment();

// Parses and validates a scenario file strictly: unknown keys, wrong types,
// out-of-range values, undefined parameters and unknown controller names are
// errors located at file, line, column and key path.
Result<ScenarioDefinition> loadScenario(const std::string& file, const LoadOptions& options);
// Same, from text (tests); `file` is used for error messages and for
// resolving relative model paths.
Result<ScenarioDefinition> loadScenarioText(const std::string& text, const std::string& file,
                                            const LoadOptions& options);

}  // namespace swarmsim::scenario
