#pragma once
// Shared by the sweep tests: the sweep files in tests/data/experiment, fresh
// temporary folders, and a controller registry with a controller that crashes.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "behaviours/builtin_controllers.h"
#include "control/controller.h"
#include "control/registry.h"
#include "experiment/sweep.h"

namespace swarmsim::experiment::testing {

namespace fs = std::filesystem;

inline std::string dataFile(const std::string& name) {
  return SWARMSIM_TEST_DATA "/experiment/" + name;
}

inline std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A folder under the system's temporary folder, named after the test and the
// process; removed when the object goes.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("swarmsim-experiment-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

// Runs are forked from the test process, so they see this flag as it was
// when runSweep started: a test turns crashes off to retry failed runs.
inline bool crashes_enabled = true;

struct CrasherParams {
  bool crash = false;
};

// Calls std::abort() at its robot's 20th control step when `crash` is true.
class Crasher : public Controller {
 public:
  Crasher(const CrasherParams& p, const ControllerContext&) : crash_(p.crash) {}
  void step(const Readings&, Commands&) override {
    if (crash_ && crashes_enabled && ++steps_ == 20) {
      const rlimit no_core{0, 0};
      setrlimit(RLIMIT_CORE, &no_core);
      std::abort();
    }
  }
  ControllerStatus status() const override { return {}; }

 private:
  bool crash_;
  long steps_ = 0;
};

// Every built-in controller and "crasher".
inline plugins::Catalogue& testCatalogue() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r = behaviours::builtinControllers();
    r.add<Crasher, CrasherParams>(
        "crasher", "aborts the process when told to",
        ParamSchema<CrasherParams>().boolean("crash", &CrasherParams::crash, "abort at step 20"));
    return r;
  }();
  static plugins::Catalogue catalogue(registry);
  return catalogue;
}

// Loads a sweep file of tests/data/experiment that must be valid.
inline SweepDefinition loadValid(const std::string& name) {
  auto sweep = loadSweep(dataFile(name), &testCatalogue());
  if (!sweep) {
    ADD_FAILURE() << formatAll(sweep.errors());
    return {};
  }
  return std::move(*sweep);
}

}  // namespace swarmsim::experiment::testing
