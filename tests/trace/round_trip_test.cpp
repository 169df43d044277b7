// The same controller off the simulator: a run's trace fed to the host gives,
// step by step, the very commands the simulated robot issued.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "behaviours/builtin_controllers.h"
#include "common/files.h"
#include "plugins/catalogue.h"
#include "scenario/scenario_loader.h"
#include "simulation/decision_trace.h"
#include "simulation/run.h"
#include "simulation/simulation.h"
#include "trace/host.h"

namespace swarmsim::trace {
namespace {

namespace fs = std::filesystem;

fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() / ("swarmsim-trace-" + name + "-" + std::to_string(getpid()));
}

// Runs `file` for `steps` with robots `ids` traced; the trace's text.
std::string traced(const std::string& file, const std::vector<long>& ids, long steps,
                   const scenario::LoadOptions& options = {}) {
  auto definition = scenario::loadScenario(file, options);
  EXPECT_TRUE(definition.ok()) << formatAll(definition.errors());
  definition->control_steps = steps;
  auto prepared = simulation::prepare(std::move(*definition),
                                      options.catalogue ? *options.catalogue : plugins::processCatalogue());
  EXPECT_TRUE(prepared.ok()) << formatAll(prepared.errors());
  auto simulation = simulation::Simulation::create(*prepared);
  EXPECT_TRUE(simulation.ok());
  const fs::path path = tempFile("run");
  auto trace = simulation::DecisionTrace::create(**simulation, path.string(), ids);
  EXPECT_TRUE(trace.ok());
  simulation::RunOptions run;
  run.output_directory = tempFile("out").string();
  run.observers.push_back(trace->get());
  EXPECT_TRUE(simulation::runToEnd(**simulation, run).ok());
  const std::string text = *readFile(path.string());
  fs::remove(path);
  fs::remove_all(run.output_directory);
  return text;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The text of a line's "commands" object.
std::string commandsOf(const std::string& line) {
  const auto from = line.find("\"commands\": "), to = line.find(", \"status\": ");
  return from == std::string::npos || to == std::string::npos ? "" : line.substr(from, to - from);
}

// Feeds `trace` to the host as robot `robot`, and expects each of its
// lines for that robot answered with the commands the simulation issued.
void expectReplayed(const std::string& trace, long robot, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"--robot", std::to_string(robot)};
  args.insert(args.end(), extra.begin(), extra.end());
  std::istringstream in(trace);
  std::ostringstream out, err;
  ASSERT_EQ(hostMain(args, in, out, err), 0) << err.str();
  std::vector<std::string> recorded;
  for (const auto& line : lines(trace))
    if (line.rfind("{\"robot\": " + std::to_string(robot) + ",", 0) == 0) recorded.push_back(line);
  const auto answered = lines(out.str());
  ASSERT_EQ(answered.size(), recorded.size());
  ASSERT_GT(recorded.size(), 100u);
  for (std::size_t k = 0; k < recorded.size(); ++k) {
    ASSERT_EQ(answered[k].rfind("{\"step\": " + std::to_string(k) + ", ", 0), 0u) << answered[k];
    ASSERT_EQ(commandsOf(answered[k]), commandsOf(recorded[k])) << "step " << k;
    ASSERT_FALSE(commandsOf(answered[k]).empty());
  }
}

TEST(RoundTrip, ABuiltInControllerOnTheHostIssuesTheSimulatedRobotsCommands) {
  // E1's harvester_storer draws from its random stream to switch subtasks.
  const std::string trace =
      traced(SWARMSIM_SOURCE_DIR "/scenarios/interference/narrow_nest.yaml", {1, 3}, 1500);
  const auto all = lines(trace);
  ASSERT_EQ(all.size(), 1 + 2 * 1500u);
  EXPECT_EQ(all[0].rfind("{\"swarmsim_trace\": 1, ", 0), 0u);
  EXPECT_NE(trace.find("\"subtask\": \"store\""), std::string::npos);  // robots switched
  expectReplayed(trace, 3);
  expectReplayed(trace, 1);
}

TEST(RoundTrip, APluginControllerWithNewParametersMidRunReplaysToo) {
  const fs::path dir = tempFile("plugin");
  fs::create_directories(dir);
  const std::string file = (dir / "run.yaml").string();
  std::ofstream(file) << "name: wander\nseed: 11\ncontrol_steps: 300\nphysics: {control_step: 0.1}\n"
                         "plugins: [" TEST_PLUGIN_GOOD "]\narena: {rectangle: [2, 2]}\nrobots:\n"
                         "  - group: walkers\n    model: footbot_study\n    count: 4\n"
                         "    placement: {rectangle: {min: [0.3, 0.3], max: [1.7, 1.7]}}\n"
                         "    controller: {name: test_wanderer, params: {turn_every: 0.5}}\n"
                         "events:\n  - {at: 12, set: {speed: 0.15, turn_every: 1}, group: walkers}\n";
  plugins::Catalogue catalogue{behaviours::builtinControllers()};
  scenario::LoadOptions options;
  options.catalogue = &catalogue;
  const std::string trace = traced(file, {2}, 300, options);
  fs::remove_all(dir);
  EXPECT_NE(trace.find("\"step\": 120, \"time\": 12, \"params\": [{\"turn_every\": \"1\", \"speed\": \"0.15\"}]"),
            std::string::npos);
  expectReplayed(trace, 2, {"--plugin", TEST_PLUGIN_GOOD});
}

// Runs the host over `input`; its exit status and standard error.
std::pair<int, std::string> host(const std::vector<std::string>& args, const std::string& input) {
  std::istringstream in(input);
  std::ostringstream out, err;
  const int status = hostMain(args, in, out, err);
  return {status, err.str()};
}

TEST(Host, ARobotsDriverGivesReadingsAndGetsCommandsLineByLine) {
  std::istringstream in(
      "{\"readings\": {\"proximity\": [{\"angle\": 0, \"value\": 0.9}], \"ground\": [{\"value\": 1}]}}\n\n"
      "{\"readings\": {}}\n");
  std::ostringstream out, err;
  ASSERT_EQ(hostMain({"--controller", "idle", "--control-step", "0.1"}, in, out, err), 0) << err.str();
  const auto answered = lines(out.str());
  ASSERT_EQ(answered.size(), 2u);
  EXPECT_EQ(answered[1].rfind("{\"step\": 1, \"commands\": {\"left_wheel_speed\": 0, ", 0), 0u) << answered[1];
}

TEST(Host, BadInputIsLocatedAndEndsWithStatusTwo) {
  const std::vector<std::string> idle{"--controller", "idle", "--control-step", "0.1"};
  EXPECT_EQ(host(idle, "{\"readings\": {}}\n{\"readings\": {\"battery\": NaN}}\n"),
            std::make_pair(2, std::string("stdin:2:26: unexpected character (a line holds one JSON object; "
                                          "non-finite numbers are \"inf\", \"-inf\", \"nan\")\n")));
  EXPECT_EQ(host(idle, "{\"readings\": {\"battery\": true}}\n"),
            std::make_pair(2, std::string("stdin:1: readings.battery: expected a number (or \"inf\", \"-inf\", "
                                          "\"nan\"), got true\n")));
  EXPECT_EQ(host(idle, "{\"reading\": {}}\n").second,
            "stdin:1: reading: unknown key; a line holds readings (and, in a trace, robot, step, time, params, "
            "commands and status)\n");
  EXPECT_EQ(host(idle, "{}\n").second, "stdin:1: a line needs \"readings\"\n");
  EXPECT_EQ(host({"--controller", "idle"}, "").second,
            "swarmsim host: give --control-step DT, the s between two steps (or feed it a trace)\n");
  EXPECT_EQ(host({"--controller", "nobody", "--control-step", "1"}, "").first, 2);
  EXPECT_EQ(host({"--controller", "harvester_storer", "--control-step", "1", "--param", "theta_max=-1"}, "")
                .second.rfind("swarmsim host: parameters of 'harvester_storer': theta_max: ", 0),
            0u);
  EXPECT_EQ(host({"--plugin", "/no/such.so", "--controller", "idle"}, "").second,
            "command line: --plugin: plugin '/no/such.so' not found (looked for /no/such.so)\n");
}

TEST(Host, ADriversLineForAnotherRobotIsRefused) {
  EXPECT_EQ(host({"--controller", "idle", "--control-step", "0.1", "--robot", "2"},
                 "{\"robot\": 1, \"readings\": {}}\n"),
            std::make_pair(2, std::string("stdin:1: robot: this line is robot 1's; the host runs robot 2 (--robot)\n")));
}

TEST(Host, ATracesHeaderMustAgreeWithTheCommandLine) {
  const std::string header =
      "{\"swarmsim_trace\": 1, \"seed\": 4, \"control_step\": 0.2, \"robots\": [{\"id\": 0, \"controller\": "
      "\"idle\", \"params\": {}}]}\n";
  EXPECT_EQ(host({"--seed", "5"}, header).second,
            "swarmsim host: --seed 5 differs from the trace's 4 for robot 0; leave it out to replay the trace\n");
  EXPECT_EQ(host({"--robot", "2"}, header).second, "stdin:1: the trace holds no robot 2 (give --robot)\n");
  EXPECT_EQ(host({}, header + "{\"robot\": 0, \"readings\": {}}\n").first, 0);
}

TEST(Host, AControllerThatThrowsEndsTheHostWithStatusOne) {
  const auto [status, message] =
      host({"--plugin", TEST_PLUGIN_FAULTY, "--controller", "test_thrower", "--param", "at_step=2",
            "--control-step", "0.1"},
           "{\"readings\": {}}\n{\"readings\": {}}\n{\"readings\": {}}\n");
  EXPECT_EQ(status, 1);
  EXPECT_EQ(message, "swarmsim host: the controller 'test_thrower' threw at step 1: the test controller gives up\n");
}

}  // namespace
}  // namespace swarmsim::trace
