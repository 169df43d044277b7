#include "experiment/sweep.h"

#include <cctype>
#include <cstdio>

#include "common/fnv1a.h"
#include "control/random.h"

namespace swarmsim::experiment {

namespace {

// Parameter values go into folder names: anything but [A-Za-z0-9._-] is
// written %XX, so that every value gives a distinct, portable name.
std::string folderSafe(const std::string& value) {
  std::string out;
  for (const unsigned char c : value) {
    if (std::isalnum(c) || c == '.' || c == '_' || c == '-') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out.empty() ? "%20" : out;
}

}  // namespace

std::uint64_t runSeed(std::uint64_t base, const std::string& scenario,
                      const std::map<std::string, std::string>& grid_values, long repetition) {
  std::uint64_t h = fnv1a(scenario);
  for (const auto& [name, value] : grid_values) h = fnv1a("|" + name + "=" + value, h);
  h = fnv1a("|rep=" + std::to_string(repetition), h);
  // Kept below 2^63 so that every seed is also a valid --seed argument.
  return mixSeed(base ^ h) >> 1;
}

std::vector<RunSpec> SweepDefinition::runs() const {
  std::vector<RunSpec> out;
  std::size_t points = 1;
  for (const auto& axis : grid) points *= axis.values.size();
  for (const auto& scenario : scenarios)
    for (std::size_t point = 0; point < points; ++point) {
      RunSpec base;
      base.scenario = &scenario;
      base.parameters = parameters;
      std::map<std::string, std::string> grid_values;
      std::size_t rest = point;
      std::vector<std::pair<std::string, std::string>> reversed;
      for (auto axis = grid.rbegin(); axis != grid.rend(); ++axis) {
        const auto& value = axis->values[rest % axis->values.size()];
        rest /= axis->values.size();
        reversed.emplace_back(axis->parameter, value);
      }
      base.grid_point.assign(reversed.rbegin(), reversed.rend());
      std::string label;
      for (const auto& [name, value] : base.grid_point) {
        base.parameters[name] = value;
        grid_values[name] = value;
        label += (label.empty() ? "" : ",") + name + "=" + folderSafe(value);
      }
      if (label.empty()) label = "default";
      for (long rep = 0; rep < repetitions; ++rep) {
        RunSpec run = base;
        run.repetition = rep;
        run.seed = runSeed(seed, scenario.name, grid_values, rep);
        char tail[32];
        std::snprintf(tail, sizeof tail, "/rep-%03ld", rep);
        run.id = scenario.name + "/" + label + tail;
        out.push_back(std::move(run));
      }
    }
  return out;
}

}  // namespace swarmsim::experiment
