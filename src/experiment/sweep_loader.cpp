#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/fnv1a.h"
#include "experiment/sweep.h"
#include "scenario/scenario_loader.h"
#include "scenario/yaml_reader.h"

namespace swarmsim::experiment {

namespace {

namespace fs = std::filesystem;
using scenario::Field;
using scenario::Range;
using scenario::Reader;

// A grid or fixed value must be a scalar: it is what --param would pass.
std::optional<std::string> scalarValue(Reader& r, const Field& f) {
  return r.scalar(f, "a number, string or boolean");
}

std::string numberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return text;
}

// `[a, b, c]` or `{from: 1, to: 40, step: 1}` (both ends included).
// `places`: where each value was given (its item, or the range).
void readAxis(Reader& r, const Field& key, const Field& f, GridAxis& axis,
              std::vector<Field>& places) {
  axis.where = r.where(key);
  const std::size_t errors_before = r.diagnostics().size();
  if (f.node.IsSequence()) {
    for (const auto& item : f.items())
      if (auto v = scalarValue(r, item)) {
        axis.values.push_back(*v);
        places.push_back(item);
      }
  } else if (r.map(f, {"from", "to", "step"}, {"from", "to"})) {
    double from = 0, to = 0, step = 1;
    const bool ok = r.read(f["from"], from) && r.read(f["to"], to);
    r.read(f["step"], step, Range::positive());
    if (!ok) return;
    if (to < from) return r.error(f["to"], "must not be below 'from'");
    const double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > 1e6) return r.error(f, "more than a million values");
    for (long i = 0; i < static_cast<long>(count); ++i) {
      axis.values.push_back(numberText(from + i * step));
      places.push_back(f);
    }
  } else if (!f.node.IsMap()) {
    return r.error(f, "expected a list of values or {from, to, step}");
  }
  // Unless this axis's values were refused already (an earlier axis's error does not count).
  if (axis.values.empty() && r.diagnostics().size() == errors_before)
    r.error(f, "the grid needs at least one value here");
}

// Checks a parameter against every scenario: declared there, and a value the
// scenario accepts (its own error message, placed at the sweep's value).
void checkParameter(Reader& r, const Field& key, const std::string& name,
                    const std::vector<std::pair<std::string, Field>>& values,
                    const std::vector<SweepScenario>& scenarios,
                    const std::map<std::string, scenario::ScenarioDefinition>& defaults,
                    plugins::Catalogue* catalogue) {
  for (const auto& s : scenarios) {
    const auto& declared = defaults.at(s.file).parameters;
    if (!declared.contains(name)) {
      std::vector<std::string> names;
      for (const auto& [n, v] : declared) names.push_back(n);
      return r.error(key, "parameter '" + name + "' is not declared by " + s.file +
                              " (declared: " + (names.empty() ? "none" : joinNames(names, ", ")) + ")");
    }
    for (const auto& [value, where] : values) {
      scenario::LoadOptions options;
      options.parameters = {{name, value}};
      options.model_path = scenario::modelPathFromEnvironment();
      options.catalogue = catalogue;
      auto loaded = scenario::loadScenario(s.file, options);
      if (!loaded) {
        r.error(where, name + "=" + value + " is refused by " + s.file + ": " +
                           loaded.errors().front().format());
        break;
      }
    }
  }
}

}  // namespace

Result<SweepDefinition> loadSweep(const std::string& file, plugins::Catalogue* catalogue) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return fileError(file, "cannot read the sweep file");
  std::stringstream text;
  text << in.rdbuf();
  return loadSweepText(text.str(), file, catalogue);
}

Result<SweepDefinition> loadSweepText(std::string text, const std::string& file,
                                      plugins::Catalogue* catalogue) {
  SweepDefinition sweep;
  sweep.text = std::move(text);
  std::error_code ignored;
  sweep.file = fs::absolute(file, ignored).lexically_normal().string();
  Reader r(file);
  try {
    const YAML::Node root = YAML::Load(sweep.text);
    const Field doc = r.root(root);
    if (!root.IsMap()) {
      r.error(doc, "expected a mapping of sweep keys");
      return r.diagnostics();
    }
    r.map(doc, {"name", "description", "scenarios", "parameters", "grid", "repetitions", "seed",
                "time_limit", "memory_limit", "out"},
          {"name", "scenarios", "repetitions"});
    r.read(doc["name"], sweep.name);
    r.read(doc["repetitions"], sweep.repetitions, {1, 1e6});
    r.read(doc["seed"], sweep.seed, Range::atLeast(0));
    r.read(doc["time_limit"], sweep.time_limit, Range::atLeast(0));
    r.read(doc["memory_limit"], sweep.memory_limit, Range::atLeast(0));
    r.read(doc["out"], sweep.out);

    std::map<std::string, scenario::ScenarioDefinition> defaults;  // by file
    std::set<std::string> names;
    if (r.list(doc["scenarios"])) {
      if (doc["scenarios"].items().empty()) r.error(doc["scenarios"], "expected at least one scenario");
      for (const auto& item : doc["scenarios"].items()) {
        std::string path;
        if (!r.read(item, path)) continue;
        const auto absolute = (fs::path(sweep.file).parent_path() / path).lexically_normal().string();
        scenario::LoadOptions options;
        options.model_path = scenario::modelPathFromEnvironment();
        options.catalogue = catalogue;
        auto loaded = scenario::loadScenario(absolute, options);
        if (!loaded) {
          r.error(item, "scenario " + absolute + " does not load: " + loaded.errors().front().format());
          continue;
        }
        if (!names.insert(loaded->name).second) {
          r.error(item, "a second scenario named '" + loaded->name + "'");
          continue;
        }
        sweep.scenarios.push_back({absolute, loaded->name});
        defaults.emplace(absolute, std::move(loaded.value()));
      }
    } else if (doc["scenarios"].present()) {
      r.error(doc["scenarios"], "expected a list of scenario files");
    }
    if (r.failed()) return r.diagnostics();

    if (r.map(doc["parameters"]))
      for (const auto& [key, value] : doc["parameters"].entries()) {
        const auto v = scalarValue(r, value);
        if (!v) continue;
        sweep.parameters[key.node.Scalar()] = *v;
        checkParameter(r, key, key.node.Scalar(), {{*v, value}}, sweep.scenarios, defaults,
                       catalogue);
      }
    if (r.map(doc["grid"])) {
      if (doc["grid"].entries().empty()) r.error(doc["grid"], "the grid is empty");
      for (const auto& [key, value] : doc["grid"].entries()) {
        GridAxis axis;
        axis.parameter = key.node.Scalar();
        if (sweep.parameters.contains(axis.parameter))
          r.error(key, "'" + axis.parameter + "' is also fixed under 'parameters'");
        std::vector<Field> places;
        readAxis(r, key, value, axis, places);
        std::vector<std::pair<std::string, Field>> checks;
        for (std::size_t i = 0; i < axis.values.size(); ++i) checks.emplace_back(axis.values[i], places[i]);
        if (!axis.values.empty())
          checkParameter(r, key, axis.parameter, checks, sweep.scenarios, defaults, catalogue);
        sweep.grid.push_back(std::move(axis));
      }
    }
  } catch (const YAML::Exception& e) {
    return Diagnostic{{file, e.mark.line + 1, e.mark.column + 1, ""}, e.msg};
  }
  if (r.failed()) return r.diagnostics();
  std::uint64_t h = fnv1a(sweep.name);
  for (const auto& run : sweep.runs())
    h = fnv1a(run.id + "|" + std::to_string(run.seed) + "|" + run.scenario->file, h);
  for (const auto& [name, value] : sweep.parameters) h = fnv1a("|" + name + "=" + value, h);
  sweep.hash = h;
  return sweep;
}

}  // namespace swarmsim::experiment
