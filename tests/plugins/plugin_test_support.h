#pragma once
// Scenarios that use the test plugins (tests/plugins/libraries), written to
// a folder of their own so that relative plugin paths mean something.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "behaviours/builtin_controllers.h"
#include "common/files.h"
#include "plugins/catalogue.h"
#include "simulation/outputs.h"
#include "simulation/run.h"
#include "model/tiers.h"

namespace swarmsim::plugins::testing {

namespace fs = std::filesystem;

class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(fs::temp_directory_path() / ("swarmsim-plugins-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  // Writes `text` to `name` inside; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    fs::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name) << text;
    return (path_ / name).string();
  }

 private:
  fs::path path_;
};

// Three foot-bots of the studies in a 2 m square for `steps` control steps
// of 0.1 s; `plugin` is the scenario's plugins entry, `group` the rest of
// the robot group (its controller), `more` further top-level keys.
inline std::string footbots(const std::string& plugin, const std::string& controller,
                            const std::string& more = "", long steps = 100) {
  return "name: plugin_test\nseed: 7\ncontrol_steps: " + std::to_string(steps) +
         "\nphysics: {control_step: 0.1}\n"
         "plugins: [" + plugin + "]\n"
         "arena: {rectangle: [2, 2]}\n"
         "robots:\n"
         "  - group: walkers\n"
         "    model: footbot_study\n"
         "    count: 3\n"
         "    placement: {rectangle: {min: [0.3, 0.3], max: [1.7, 1.7]}}\n"
         "    controller: " + controller + "\n" + more;
}

}  // namespace swarmsim::plugins::testing
