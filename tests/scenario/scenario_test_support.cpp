#include "scenario/scenario_test_support.h"

#include <array>
#include <string_view>

#include "control/controller.h"

namespace swarmsim::scenario::testing {

namespace {

struct WalkerParams {
  double theta_max = 500;
  std::string strategy = "partitioned";
};

class Walker : public Controller {
 public:
  // Every role the task graph tests name: the spec's examples'.
  static constexpr std::array<std::string_view, 12> kSubtasks{
      "harvest", "store",          "blue",        "red",    "collect_blue", "transport_blue",
      "collect_red", "transport_red", "explore", "locate", "clear",        "transport"};
  Walker(const WalkerParams&, const ControllerContext&) {}
  void step(const Readings&, Commands&) override {}
  ControllerStatus status() const override { return {}; }
};

}  // namespace

plugins::Catalogue& testCatalogue() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r;
    r.add<Walker, WalkerParams>(
        "walker", "walks nowhere",
        ParamSchema<WalkerParams>()
            .number("theta_max", &WalkerParams::theta_max, "patience, control steps", 0, 1000)
            .choice("strategy", &WalkerParams::strategy, {"partitioned", "non_partitioned"},
                    "task partitioning"));
    return r;
  }();
  static plugins::Catalogue catalogue(registry);
  return catalogue;
}

LoadOptions testOptions() {
  LoadOptions options;
  options.catalogue = &testCatalogue();
  return options;
}

Result<ScenarioDefinition> load(const std::string& text, const LoadOptions& options) {
  return loadScenarioText(text, kScenarioFile, options);
}

ScenarioDefinition loadValid(const std::string& text, const LoadOptions& options) {
  auto result = load(text, options);
  if (!result) {
    ADD_FAILURE() << formatAll(result.errors());
    return {};
  }
  return std::move(*result);
}

::testing::AssertionResult hasError(const Result<ScenarioDefinition>& result, int line,
                                    int column, const std::string& key_path,
                                    const std::string& text) {
  if (result) return ::testing::AssertionFailure() << "the scenario loaded";
  for (const auto& d : result.errors())
    if (d.where.line == line && d.where.column == column && d.where.key_path == key_path &&
        d.message.find(text) != std::string::npos)
      return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "no error at " << line << ":" << column << " " << key_path << " containing '"
         << text << "'; got:\n"
         << formatAll(result.errors());
}

}  // namespace swarmsim::scenario::testing
