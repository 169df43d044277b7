#include "trace/host.h"

#include <algorithm>
#include <charconv>
#include <istream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>

#include "common/json.h"
#include "control/controller.h"
#include "control/random.h"
#include "plugins/catalogue.h"
#include "trace/codec.h"

namespace swarmsim::trace {

const char* const kHostUsage = R"(usage: swarmsim host [--plugin LIBRARY]... [--controller NAME] [--param KEY=VALUE]...
                     [--seed S] [--robot ID] [--control-step DT]

Runs one controller with no world: reads one control step's readings per
line on standard input, as a JSON object {"readings": {...}}, and writes that
step's commands on standard output, one line {"step": N, "commands": {...},
"status": {...}} each (docs/sdk.md, "The host protocol"). A trace written by
`swarmsim run --trace` is read as it is: its header gives the robot's
controller, parameters, seed and control step, and only robot ID's lines
are run.

  --plugin LIBRARY    load a plugin's controllers (repeatable)
  --controller NAME   the controller to run
  --param KEY=VALUE   one of its parameters (repeatable; over the trace's)
  --seed S            the run's seed: the controller's random stream is
                      robot ID's in a run with that seed (default 1)
  --robot ID          the robot it is (ControllerContext::robot_id; default 0)
  --control-step DT   s between two steps

Exit status: 0 at the end of the input, 1 the controller threw, 2 bad input.
)";

namespace {

struct HostOptions {
  std::vector<std::string> plugins;
  std::optional<std::string> controller;
  std::vector<ParamEntry> params;
  std::optional<std::uint64_t> seed;
  long robot = 0;
  std::optional<double> control_step;
  bool help = false;
};

std::optional<HostOptions> parse(const std::vector<std::string>& args, std::ostream& err) {
  HostOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const auto value = [&]() -> std::optional<std::string> {
      if (i + 1 < args.size()) return args[++i];
      err << "swarmsim host: " << arg << " needs a value\n\n" << kHostUsage;
      return std::nullopt;
    };
    const auto bad = [&](const std::string& message) {
      err << "swarmsim host: " << message << "\n\n" << kHostUsage;
      return std::nullopt;
    };
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--plugin") {
      const auto v = value();
      if (!v) return std::nullopt;
      o.plugins.push_back(*v);
    } else if (arg == "--controller") {
      if (!(o.controller = value())) return std::nullopt;
    } else if (arg == "--param") {
      const auto v = value();
      if (!v) return std::nullopt;
      const auto equals = v->find('=');
      if (equals == std::string::npos || equals == 0) return bad("--param expects KEY=VALUE, got '" + *v + "'");
      o.params.push_back({v->substr(0, equals), v->substr(equals + 1)});
    } else if (arg == "--seed" || arg == "--robot") {
      const auto v = value();
      if (!v) return std::nullopt;
      const auto n = parseInteger(*v);
      if (!n || *n < 0) return bad(arg + " expects a non-negative integer, got '" + *v + "'");
      if (arg == "--seed") o.seed = static_cast<std::uint64_t>(*n);
      else o.robot = *n;
    } else if (arg == "--control-step") {
      const auto v = value();
      if (!v) return std::nullopt;
      const auto dt = parseNumber(*v);
      if (!dt || !(*dt > 0)) return bad("--control-step expects seconds > 0, got '" + *v + "'");
      o.control_step = *dt;
    } else {
      return bad("unexpected argument '" + arg + "'");
    }
  }
  return o;
}

// A JSON scalar as parameter text.
std::string scalarText(const Json& j) {
  if (j.type == Json::Type::boolean) return j.boolean ? "true" : "false";
  return j.text;
}

// A JSON number that is a whole number >= 0.
std::optional<std::uint64_t> wholeNumber(const Json* j) {
  if (!j || j->type != Json::Type::number) return std::nullopt;
  std::uint64_t v = 0;
  const char* end = j->text.data() + j->text.size();
  const auto [ptr, ec] = std::from_chars(j->text.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

// What a trace's header tells of robot `robot`.
struct TracedRobot {
  std::string controller;
  std::string plugin;  // the library it comes from; empty: swarmsim's own
  std::vector<ParamEntry> params;
  std::uint64_t seed = 0;
  double control_step = 0;
};

// The header's entry for `robot`, or why there is none.
std::optional<TracedRobot> fromHeader(const Json& header, long robot, std::string& problem) {
  TracedRobot traced;
  const Json* seed = header.find("seed");
  const Json* step = header.find("control_step");
  const Json* robots = header.find("robots");
  if (!wholeNumber(seed) || !step || !robots || step->type != Json::Type::number ||
      robots->type != Json::Type::array) {
    problem = "a trace header needs seed, control_step and robots";
    return std::nullopt;
  }
  traced.seed = *wholeNumber(seed);
  traced.control_step = step->number;
  for (const Json& r : robots->items) {
    const Json* id = r.find("id");
    if (!id || id->text != std::to_string(robot)) continue;
    const Json* controller = r.find("controller");
    const Json* params = r.find("params");
    if (!controller || controller->type != Json::Type::string || (params && params->type != Json::Type::object)) {
      problem = "the trace header's entry of robot " + std::to_string(robot) + " needs its controller";
      return std::nullopt;
    }
    traced.controller = controller->text;
    if (const Json* plugin = r.find("plugin"); plugin && plugin->type == Json::Type::string)
      traced.plugin = plugin->text;
    if (params)
      for (const auto& [key, value] : params->members) traced.params.push_back({key, scalarText(value)});
    return traced;
  }
  problem = "the trace holds no robot " + std::to_string(robot) + " (give --robot)";
  return std::nullopt;
}

class Host {
 public:
  Host(const ControllerRegistry::Type& type, std::vector<ParamEntry> params, std::uint64_t seed,
       long robot, double control_step)
      : type_(type),
        params_(std::move(params)),
        random_(controllerStreamSeed(seed, static_cast<std::uint64_t>(robot))),
        context_{static_cast<std::uint32_t>(robot), control_step, &random_} {}

  // Builds the controller; an error message when its parameters are bad.
  std::optional<std::string> start() {
    if (auto problem = checked(params_)) return problem;
    try {
      controller_ = type_.create(params_, context_);
    } catch (const std::exception& e) {
      return "the controller '" + type_.name + "' could not be made: " + e.what();
    } catch (...) {
      return "the controller '" + type_.name + "' could not be made: it threw a non-standard exception";
    }
    return std::nullopt;
  }

  // Runs one step; writes its line. An error message when the controller
  // threw (exit 1), with `bad_input` set when the line was at fault (exit 2).
  std::optional<std::string> step(const Json& line, const SourceLocation& where, long number,
                                  std::ostream& out, bool& bad_input) {
    const std::string at_line = where.file + ":" + std::to_string(where.line) + ": ";
    bad_input = true;
    // New parameters before this step: one set, or a list of sets given
    // one after the other (as events do).
    std::vector<std::vector<ParamEntry>> updates;
    if (const Json* params = line.find("params")) {
      const bool list = params->type == Json::Type::array;
      for (const Json& set : list ? params->items : std::vector<Json>{*params}) {
        if (set.type != Json::Type::object) return at_line + "params: expected an object, or a list of them";
        auto& entries = updates.emplace_back();
        for (const auto& [key, value] : set.members) entries.push_back({key, scalarText(value)});
        if (auto problem = checked(entries)) return at_line + *problem;
      }
      if (!updates.empty() && !type_.reconfigure)
        return at_line + "the controller '" + type_.name + "' cannot take new parameters during a run";
    }
    const Json* readings = line.find("readings");
    if (!readings) return at_line + "a line needs \"readings\"";
    SourceLocation at = where;
    at.key_path = "readings";
    if (const auto errors = readReadings(*readings, at, store_, prey_type_); !errors.empty())
      return formatAll(errors);
    bad_input = false;
    ControllerStatus status;
    try {
      for (const auto& entries : updates) type_.reconfigure(*controller_, entries);
      controller_->step(view(store_), commands_);
      status = controller_->status();
    } catch (const std::exception& e) {
      return "the controller '" + type_.name + "' threw at step " + std::to_string(number) + ": " + e.what();
    } catch (...) {
      return "the controller '" + type_.name + "' threw at step " + std::to_string(number) +
             ": a non-standard exception";
    }
    out << "{\"step\": " << number << ", \"commands\": " << commandsJson(commands_)
        << ", \"status\": " << statusJson(status) << "}\n";
    out.flush();
    return std::nullopt;
  }

 private:
  std::optional<std::string> checked(const std::vector<ParamEntry>& entries) const {
    const auto errors = type_.check(entries);
    if (errors.empty()) return std::nullopt;
    std::string text;
    for (const auto& e : errors) text += (text.empty() ? "" : "; ") + entries[e.entry].key + ": " + e.message;
    return "parameters of '" + type_.name + "': " + text;
  }

  const ControllerRegistry::Type& type_;
  std::vector<ParamEntry> params_;
  RandomStream random_;
  ControllerContext context_;
  std::unique_ptr<Controller> controller_;
  ReadingStore store_;
  std::string prey_type_;
  Commands commands_;
};

// Where a line's JSON went wrong, as file:line:column.
std::string parseError(const std::string& file, long line, const std::string& error) {
  const auto at = error.rfind(" at byte ");
  if (at == std::string::npos) return file + ":" + std::to_string(line) + ": " + error;
  const long column = std::stol(error.substr(at + 9)) + 1;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + error.substr(0, at) +
         " (a line holds one JSON object; non-finite numbers are \"inf\", \"-inf\", \"nan\")";
}

}  // namespace

int hostMain(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  const auto options = parse(args, err);
  if (!options) return 2;
  if (options->help) {
    out << kHostUsage;
    return 0;
  }
  plugins::Catalogue& catalogue = plugins::processCatalogue();
  if (const auto loaded = catalogue.loadForEveryScenario(options->plugins); !loaded) {
    err << formatAll(loaded.errors());
    return 2;
  }
  const std::string file = "stdin";
  long line_number = 0;
  std::string line;
  // A trace's header comes first; anything else is the first step.
  std::optional<TracedRobot> traced;
  std::optional<std::string> pending;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const JsonParse parsed = parseJson(line);
    if (parsed.value && parsed.value->type == Json::Type::object && parsed.value->find("swarmsim_trace")) {
      std::string problem;
      traced = fromHeader(*parsed.value, options->robot, problem);
      if (!traced) {
        err << file << ":" << line_number << ": " << problem << "\n";
        return 2;
      }
    } else {
      pending = line;
    }
    break;
  }
  const auto conflict = [&](const char* option, const std::string& given, const std::string& header) {
    err << "swarmsim host: " << option << " " << given << " differs from the trace's " << header
        << " for robot " << options->robot << "; leave it out to replay the trace\n";
    return 2;
  };
  std::string controller_name;
  std::vector<ParamEntry> params;
  std::uint64_t seed = options->seed.value_or(1);
  std::optional<double> control_step = options->control_step;
  if (traced) {
    if (options->controller && *options->controller != traced->controller)
      return conflict("--controller", *options->controller, traced->controller);
    if (options->seed && *options->seed != traced->seed)
      return conflict("--seed", std::to_string(*options->seed), std::to_string(traced->seed));
    if (control_step && *control_step != traced->control_step)
      return conflict("--control-step", formatNumber(*control_step), formatNumber(traced->control_step));
    if (!traced->plugin.empty())
      if (const auto loaded = catalogue.load(traced->plugin, {file, 1, 0, "robots.plugin"}, true); !loaded) {
        err << formatAll(loaded.errors());
        return 2;
      }
    controller_name = traced->controller;
    params = traced->params;
    seed = traced->seed;
    control_step = traced->control_step;
  } else if (options->controller) {
    controller_name = *options->controller;
  }
  for (const ParamEntry& given : options->params) {
    auto it = std::find_if(params.begin(), params.end(), [&](const ParamEntry& p) { return p.key == given.key; });
    if (it != params.end()) it->text = given.text;
    else params.push_back(given);
  }
  if (controller_name.empty()) {
    err << "swarmsim host: give --controller NAME (or feed it a trace)\n\n" << kHostUsage;
    return 2;
  }
  if (!control_step) {
    err << "swarmsim host: give --control-step DT, the s between two steps (or feed it a trace)\n";
    return 2;
  }
  const auto* type = catalogue.controllers().find(controller_name);
  if (!type) {
    err << "swarmsim host: unknown controller '" << controller_name << "'; valid: "
        << joinNames(catalogue.controllers().names(), ", ") << "\n";
    return 2;
  }
  Host host(*type, params, seed, options->robot, *control_step);
  if (auto problem = host.start()) {
    err << "swarmsim host: " << *problem << "\n";
    return 2;
  }
  long step = 0;
  const auto run = [&](const std::string& text) -> int {
    const JsonParse parsed = parseJson(text);
    if (!parsed.value) {
      err << parseError(file, line_number, parsed.error) << "\n";
      return 2;
    }
    const Json& json = *parsed.value;
    if (json.type != Json::Type::object) {
      err << file << ":" << line_number << ": expected an object {\"readings\": {...}}\n";
      return 2;
    }
    for (const auto& [key, value] : json.members)
      if (key != "readings" && key != "robot" && key != "step" && key != "time" && key != "commands" &&
          key != "status" && key != "params") {
        err << file << ":" << line_number << ": " << key
            << ": unknown key; a line holds readings (and, in a trace, robot, step, time, params, "
               "commands and status)\n";
        return 2;
      }
    if (const Json* robot = json.find("robot"); robot && robot->text != std::to_string(options->robot)) {
      if (traced) return 0;  // another robot's line of the trace
      // A driver's line for another robot would get no answer: refused.
      err << file << ":" << line_number << ": robot: this line is robot " << robot->text
          << "'s; the host runs robot " << options->robot << " (--robot)\n";
      return 2;
    }
    const Json* number = json.find("step");
    if (number && !wholeNumber(number)) {
      err << file << ":" << line_number << ": step: expected a whole number, got " << number->text << "\n";
      return 2;
    }
    const long this_step = number ? static_cast<long>(*wholeNumber(number)) : step;
    bool bad_input = false;
    if (auto problem = host.step(json, {file, static_cast<int>(line_number), 0, ""}, this_step, out, bad_input)) {
      err << (bad_input ? "" : "swarmsim host: ") << *problem << (problem->ends_with('\n') ? "" : "\n");
      return bad_input ? 2 : 1;
    }
    step = this_step + 1;
    return 0;
  };
  if (pending)
    if (const int status = run(*pending); status) return status;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (const int status = run(line); status) return status;
  }
  return 0;
}

}  // namespace swarmsim::trace
