#pragma once
// A sweep: one or more scenarios run over a grid of parameter values, each
// combination repeated, every run with a seed derived from what the run is
// (never from the order runs happen in). See docs/sweeps.md.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/result.h"
#include "plugins/catalogue.h"

namespace swarmsim::experiment {

struct GridAxis {
  std::string parameter;
  std::vector<std::string> values;  // as they are passed to --param
  SourceLocation where;
};

struct SweepScenario {
  std::string file;  // absolute
  std::string name;  // the scenario's own name
};

// One run of the sweep, self-contained: enough to run it anywhere.
struct RunSpec {
  std::string id;  // e.g. "narrow_nest/robots=12,strategy=partitioned/rep-007"; also its folder
  const SweepScenario* scenario = nullptr;
  std::map<std::string, std::string> parameters;  // fixed ones and this run's grid values
  std::vector<std::pair<std::string, std::string>> grid_point;  // in grid order
  long repetition = 0;
  std::uint64_t seed = 0;
};

struct SweepDefinition {
  std::string name;
  std::string file;  // absolute path of the sweep file
  std::string text;  // the file as read
  std::vector<SweepScenario> scenarios;
  std::map<std::string, std::string> parameters;  // the same for every run
  std::vector<GridAxis> grid;
  long repetitions = 1;
  std::uint64_t seed = 1;
  double time_limit = 0;  // s of wall time per run; 0 = none
  long memory_limit = 0;  // MB resident per run; 0 = none
  std::string out;        // default output folder, relative to the working directory
  std::uint64_t hash = 0;  // of every run's id and seed: what identifies the sweep's results

  // Every run: scenarios, then grid points (the last axis varying fastest),
  // then repetitions.
  std::vector<RunSpec> runs() const;
};

// The seed of a run: a mix of the base seed with the scenario's name, the
// run's parameter values (sorted by name) and its repetition.
std::uint64_t runSeed(std::uint64_t base, const std::string& scenario,
                      const std::map<std::string, std::string>& grid_values, long repetition);

// Strict like scenarios; also loads each scenario to check that every grid
// parameter is declared and every value is accepted.
// `catalogue`: where scenarios load their plugins and look up names
// (nullptr = plugins::processCatalogue()).
Result<SweepDefinition> loadSweep(const std::string& file,
                                  plugins::Catalogue* catalogue = nullptr);
// The same from text; `file` names it in errors and anchors its scenario paths.
Result<SweepDefinition> loadSweepText(std::string text, const std::string& file,
                                      plugins::Catalogue* catalogue = nullptr);

}  // namespace swarmsim::experiment
