#pragma once
// The controller and observer types a scenario can name: swarmsim's own
// and those of the plugin libraries loaded (docs/sdk.md). A plugin is
// loaded once and never unloaded: its types' code must outlive every run.
#include <cstdint>
#include <deque>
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
};

class Catalogue {
 public:
  // swarmsim's own controllers; no observers.
  Catalogue();
  // `controllers` and `observers` in place of swarmsim's own (tests).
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
  Result<const LoadedPlugin*> load(const std::string& path, const SourceLocation& where);
  // The plugins of SWARMSIM_PLUGIN_PATH (colon-separated files, or folders
  // whose *.so are all loaded, in name order), then those installed with
  // swarmsim (PREFIX/lib/swarmsim/plugins).
  Result<bool> loadFromEnvironment();

  const ControllerRegistry& controllers() const { return controllers_; }
  const ObserverRegistry& observers() const { return observers_; }
  // In the order they were loaded; an entry never moves once added.
  const std::deque<LoadedPlugin>& plugins() const { return plugins_; }
  // The plugin a type's origin names; nullptr for swarmsim's own.
  const LoadedPlugin* plugin(std::string_view origin) const;

 private:
  Result<bool> merge(const std::string& path, PluginRegistry& registered, const SourceLocation& where);

  ControllerRegistry controllers_;
  ObserverRegistry observers_;
  std::deque<LoadedPlugin> plugins_;
  bool refuse_loading_ = false;
};

// The catalogue of the running program: what the swarmsim program loads
// its --plugin options and SWARMSIM_PLUGIN_PATH into, and what loads that
// name no catalogue use.
Catalogue& processCatalogue();

// "a.so (hash 0123...)": how results and errors name a plugin.
std::string describe(const LoadedPlugin& plugin);

}  // namespace swarmsim::plugins
