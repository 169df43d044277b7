// swarmsim: the command-line program. Thin: parses arguments, calls the
// library, reports. Exit status 0 = success, 1 = a run failed, 2 = bad input
// (command line, scenario, model).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "behaviours/builtin_controllers.h"
#include "robots/device.h"
#include "scenario/scenario_loader.h"
#include "simulation/prepared_scenario.h"
#include "simulation/run.h"
#include "swarmsim/version.h"

namespace {

using namespace swarmsim;

constexpr int kOk = 0, kRunFailed = 1, kBadInput = 2;

const char* kUsage = R"(usage: swarmsim COMMAND [ARGS]

commands:
  run SCENARIO       run a scenario headless and write its results
  validate SCENARIO  check a scenario (and its models) without running it
  list               robot models, sensors, actuators and controllers
  help [COMMAND]     this text, or a command's

swarmsim COMMAND --help gives a command's options.
)";

const char* kRunUsage = R"(usage: swarmsim run SCENARIO [--param NAME=VALUE]... [--seed N] [--out DIR] [--quiet]

Runs SCENARIO to its end and writes into DIR (default results/NAME-seedN):
  metrics.json            P, P/N, T_int, T_part, C, seed, scenario hash, version
  timeseries.csv          robots per subtask, carrying, delivered, per step
  interference_map.csv    obstacle perceptions in cells (docs/outputs.md)
  scenario.resolved.yaml  the scenario with every parameter substituted

  --param NAME=VALUE  override a parameter the scenario declares (repeatable)
  --seed N            override the scenario's seed
  --out DIR           output folder
  --quiet             no progress display
)";

const char* kValidateUsage = R"(usage: swarmsim validate SCENARIO [--param NAME=VALUE]... [--seed N]

Loads SCENARIO, its robot models and controllers, and places its robots;
reports every error with file, line, column and key, and exits 2 if there is
any; runs nothing.
)";

const char* kListUsage = R"(usage: swarmsim list

Lists robot models found in the model path, and every sensor, actuator and
controller type with its parameters and a one-line description.
)";

struct Arguments {
  std::string command;
  std::string scenario;
  std::map<std::string, std::string> parameters;
  std::optional<std::uint64_t> seed;
  std::string out;
  bool quiet = false;
  bool help = false;
};

[[noreturn]] void badUsage(const std::string& message, const char* usage) {
  std::cerr << "swarmsim: " << message << "\n\n" << usage;
  std::exit(kBadInput);
}

const char* usageOf(const std::string& command) {
  if (command == "run") return kRunUsage;
  if (command == "validate") return kValidateUsage;
  if (command == "list") return kListUsage;
  return kUsage;
}

Arguments parseArguments(int argc, char** argv) {
  Arguments a;
  if (argc < 2) badUsage("no command given", kUsage);
  a.command = argv[1];
  if (a.command == "--help" || a.command == "-h" || a.command == "help") {
    a.help = true;
    a.command = argc > 2 ? argv[2] : "";
    return a;
  }
  if (a.command == "--version") return a;
  if (a.command != "run" && a.command != "validate" && a.command != "list")
    badUsage("unknown command '" + a.command + "'", kUsage);
  const char* usage = usageOf(a.command);
  const bool takes_scenario = a.command != "list";
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) badUsage(arg + " needs a value", usage);
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      a.help = true;
    } else if (takes_scenario && arg == "--param") {
      const std::string pair = value();
      const auto equals = pair.find('=');
      if (equals == std::string::npos || equals == 0)
        badUsage("--param expects NAME=VALUE, got '" + pair + "'", usage);
      a.parameters[pair.substr(0, equals)] = pair.substr(equals + 1);
    } else if (takes_scenario && arg == "--seed") {
      const std::string text = value();
      const auto seed = parseInteger(text);
      if (!seed || *seed < 0) badUsage("--seed expects a non-negative integer, got '" + text + "'", usage);
      a.seed = static_cast<std::uint64_t>(*seed);
    } else if (a.command == "run" && arg == "--out") {
      a.out = value();
    } else if (a.command == "run" && arg == "--quiet") {
      a.quiet = true;
    } else if (takes_scenario && !arg.starts_with("-") && a.scenario.empty()) {
      a.scenario = arg;
    } else {
      badUsage("unexpected argument '" + arg + "'", usage);
    }
  }
  if (takes_scenario && a.scenario.empty() && !a.help) badUsage("no scenario file given", usage);
  return a;
}

std::vector<std::string> modelPath() {
  std::vector<std::string> path;
  if (const char* env = std::getenv("SWARMSIM_MODEL_PATH")) {
    std::string all = env;
    for (std::size_t start = 0; start <= all.size();) {
      const auto end = std::min(all.find(':', start), all.size());
      if (end > start) path.push_back(all.substr(start, end - start));
      start = end + 1;
    }
  }
  return path;
}

// Loads, checks and builds the run (models, controllers, robot placement):
// everything that can fail because of the input.
std::unique_ptr<simulation::Simulation> build(const Arguments& a) {
  scenario::LoadOptions options;
  options.parameters = a.parameters;
  options.seed = a.seed;
  options.model_path = modelPath();
  auto definition = scenario::loadScenario(a.scenario, options);
  if (!definition) {
    std::cerr << formatAll(definition.errors());
    return nullptr;
  }
  auto prepared = simulation::prepare(std::move(definition.value()));
  if (!prepared) {
    std::cerr << formatAll(prepared.errors());
    return nullptr;
  }
  auto built = simulation::Simulation::create(prepared.value());
  if (!built) {
    std::cerr << formatAll(built.errors());
    return nullptr;
  }
  return std::move(built.value());
}

class Progress {
 public:
  explicit Progress(bool show) : show_(show), start_(std::chrono::steady_clock::now()) {}
  void operator()(long done, long total) {
    if (!show_) return;
    const double elapsed = seconds();
    if (done < total && elapsed - last_ < 0.2) return;
    last_ = elapsed;
    const double fraction = static_cast<double>(done) / total;
    const int filled = static_cast<int>(fraction * 30);
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r[%-30s] %3.0f%%  step %ld/%ld  %.1f s elapsed, ETA %.1f s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(), 100 * fraction, done,
                 total, elapsed, eta);
    if (done >= total) std::fputc('\n', stderr);
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool show_;
  std::chrono::steady_clock::time_point start_;
  double last_ = -1;
};

int run(const Arguments& a) {
  const auto simulation = build(a);
  if (!simulation) return kBadInput;
  const auto& definition = simulation->scenario().definition;
  const std::string out = a.out.empty() ? "results/" + definition.name + "-seed" +
                                              std::to_string(definition.seed)
                                        : a.out;
  Progress progress(!a.quiet && isatty(STDERR_FILENO));
  simulation::RunOptions options;
  options.output_directory = out;
  options.progress = std::ref(progress);
  const auto result = simulation::runToEnd(*simulation, options);
  if (!result) {
    std::cerr << formatAll(result.errors());
    return kRunFailed;
  }
  if (!a.quiet)
    std::fprintf(stderr, "%s: %ld robots, %ld steps in %.2f s, results in %s\n",
                 definition.name.c_str(), definition.robotCount(), definition.control_steps,
                 progress.seconds(), out.c_str());
  return kOk;
}

int validate(const Arguments& a) {
  const auto simulation = build(a);
  if (!simulation) return kBadInput;
  const auto& d = simulation->scenario().definition;
  std::cout << a.scenario << ": ok (" << d.name << ", " << d.robotCount() << " robots, "
            << d.control_steps << " control steps)\n";
  return kOk;
}

template <class R>
void listTypes(const char* heading, const R& registry) {
  std::cout << heading << ":\n";
  for (const auto& type : registry.types()) {
    std::cout << "  " << type.name << ": " << type.description << "\n";
    for (const auto& p : type.params)
      std::cout << "      " << p.name << " (" << p.type << ", " << p.range_text
                << ", default " << (p.default_text.empty() ? "none" : p.default_text)
                << "): " << p.description << "\n";
  }
}

int list() {
  std::cout << "robot models:\n";
  auto dirs = modelPath();
  dirs.push_back(SWARMSIM_MODEL_DIR);
  for (const auto& dir : dirs) {
    std::error_code error;
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error))
      if (entry.path().extension() == ".urdf") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    for (const auto& name : names) std::cout << "  " << name << "  (" << dir << ")\n";
  }
  const auto devices = robots::builtinDevices();
  listTypes("sensors", devices.sensors);
  listTypes("actuators", devices.actuators);
  listTypes("controllers", behaviours::builtinControllers());
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  const Arguments a = parseArguments(argc, argv);
  if (a.command == "--version") {
    std::cout << "swarmsim " << kVersion << "\n";
    return kOk;
  }
  if (a.help) {
    std::cout << usageOf(a.command);
    return kOk;
  }
  if (a.command == "run") return run(a);
  if (a.command == "validate") return validate(a);
  return list();
}
