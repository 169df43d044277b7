#pragma once
// The controller and observer types a scenario can name: swarmsim's own
// and those of the plugin libraries loaded (docs/sdk.md). A plugin is
// loaded once and never unloaded: its types' code must outlive every run.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.h"
#include "common/result.h"
#include "control/plugin.h"
#include "control/registry.h"

namespace swarmsim::plugins {

// A plugin library loaded into the process.
struct LoadedPlugin {
  std::string path;          // absolute and canonical
  std::uint64_t hash = 0;    // FNV-1a of the file's bytes when it was loaded
  std::string built_against;  // the swarmsim version in its stamp, e.g. "0.2.0"
  std::vector<std::string> controllers, observers;  // the names it registered
  // Loaded for every scenario (--plugin, SWARMSIM_PLUGIN_PATH, the
  // installed folder), not by one scenario's `plugins` list.
  bool for_every_scenario = false;
};

class Catalogue {
 public:
  // The built-in types: what the program assembling swarmsim gives, e.g.
  // behaviours::builtinControllers(); this library knows no controller.
  explicit Catalogue(const ControllerRegistry& controllers,
                     const ObserverRegistry& observers = ObserverRegistry{});
  Catalogue(const Catalogue&) = delete;
  Catalogue& operator=(const Catalogue&) = delete;

  // From now on every load fails (fuzzers: a scenario must not make them
  // load the libraries it names).
  void refuseLoading() { refuse_loading_ = true; }

  // Loads the plugin library at `path` and adds the types it registers;
  // a library loaded before is not loaded again. Every error names `where`
  // (the scenario key, the command-line option or the environment variable
  // that gave the path); nothing is added then.
  Result<const LoadedPlugin*> load(const std::string& path, const SourceLocation& where,
                                   bool for_every_scenario = false);
  // For every scenario: the plugins of SWARMSIM_PLUGIN_PATH (colon-separated
  // files, or folders whose libraries are loaded in name order), those
  // installed with swarmsim (PREFIX/lib/swarmsim/plugins), then `paths`
  // (the command line's --plugin). In a folder, a library without
  // swarmsim's entry point is left alone: it may be a plugin's own
  // dependency.
  Result<bool> loadForEveryScenario(const std::vector<std::string>& paths = {});

  const ControllerRegistry& controllers() const { return controllers_; }
  const ObserverRegistry& observers() const { return observers_; }
  // In the order they were loaded; an entry never moves once added.
  const std::deque<LoadedPlugin>& plugins() const { return plugins_; }
  // The plugin a type's origin names; nullptr for swarmsim's own.
  const LoadedPlugin* plugin(std::string_view origin) const;

 private:
  // `in_folder`: a library without the entry point is skipped, not an error.
  Result<const LoadedPlugin*> load(const std::string& path, const SourceLocation& where,
                                   bool for_every_scenario, bool in_folder);
  Result<bool> merge(const std::string& path, PluginRegistry& registered, const SourceLocation& where);

  ControllerRegistry controllers_;
  ObserverRegistry observers_;
  std::deque<LoadedPlugin> plugins_;
  bool refuse_loading_ = false;
};

// The catalogue of the running program: what the swarmsim program loads
// its --plugin options and SWARMSIM_PLUGIN_PATH into, and what loads that
// name no catalogue use. Its built-in types are those the program gives
// setProcessBuiltins() once, before the first processCatalogue(); a
// second setProcessBuiltins() or a processCatalogue() before it is a
// programming error and aborts, saying so.
void setProcessBuiltins(const ControllerRegistry& controllers,
                        const ObserverRegistry& observers = ObserverRegistry{});
Catalogue& processCatalogue();

// Why `name` cannot name a controller or observer type, or an observer's
// column or metric, or nothing when it can: names go as they are into YAML,
// CSV headers and JSON keys, so they are letters, digits, '_', '-' and '.'.
std::optional<std::string> plainNameProblem(std::string_view name);

// "a.so (hash 0123...)": how results and errors name a plugin.
std::string describe(const LoadedPlugin& plugin);

}  // namespace swarmsim::plugins
