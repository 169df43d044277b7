#include "simulation/decision_trace.h"

#include "common/json.h"
#include "swarmsim/version.h"
#include "trace/codec.h"

namespace swarmsim::simulation {
namespace {

std::string paramsJson(const std::vector<ParamEntry>& params) {
  std::string out = "{";
  for (std::size_t k = 0; k < params.size(); ++k)
    out += (k ? ", " : "") + jsonQuoted(params[k].key) + ": " + jsonQuoted(params[k].text);
  return out + "}";
}

}  // namespace

Result<std::vector<long>> tracedRobots(const std::string& text, long count) {
  const SourceLocation where{"command line", 0, 0, "--trace"};
  std::vector<long> ids;
  if (text == "all") {
    for (long id = 0; id < count; ++id) ids.push_back(id);
    return ids;
  }
  for (std::size_t start = 0; start <= text.size();) {
    const auto end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    const auto id = parseInteger(item);
    if (!id || *id < 0)
      return Diagnostic{where, "expected robot ids separated by commas (e.g. 0,3) or all, got '" + text + "'"};
    if (*id >= count)
      return Diagnostic{where, "robot " + item + " is not in the run at its start (robots 0 to " +
                                   std::to_string(count - 1) + " are)"};
    ids.push_back(*id);
  }
  return ids;
}

Result<std::unique_ptr<DecisionTrace>> DecisionTrace::create(Simulation& simulation, const std::string& file,
                                                             const std::vector<long>& robots) {
  const auto& definition = simulation.scenario().definition;
  std::unique_ptr<DecisionTrace> trace(new DecisionTrace(file, definition.world.physics.control_step));
  trace->out_.open(file, std::ios::binary | std::ios::trunc);
  if (!trace->out_) return Diagnostic{{"command line", 0, 0, "--trace"}, "cannot write the trace file " + file};
  auto& out = trace->out_;
  out << "{\"swarmsim_trace\": 1, \"swarmsim\": " << jsonQuoted(kVersion) << ", \"scenario\": "
      << jsonQuoted(definition.file) << ", \"seed\": " << definition.seed
      << ", \"control_step\": " << jsonNumber(definition.world.physics.control_step) << ", \"robots\": [";
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const Robot& robot = simulation.robots()[static_cast<std::size_t>(robots[k])];
    const auto& controller = *robot.group->controller;
    out << (k ? ", " : "") << "{\"id\": " << robots[k] << ", \"group\": "
        << jsonQuoted(robot.group->definition->name) << ", \"controller\": " << jsonQuoted(controller.name)
        << ", \"plugin\": " << jsonQuoted(controller.origin)
        << ", \"params\": " << paramsJson(robot.group->definition->controller.params) << "}";
  }
  out << "]}\n";
  simulation.recordDecisions(trace.get(), robots);
  return trace;
}

void DecisionTrace::decided(long robot, long step, const Readings& in, const Commands& commands,
                            const ControllerStatus& status) {
  out_ << "{\"robot\": " << robot << ", \"step\": " << step
       << ", \"time\": " << jsonNumber(static_cast<double>(step) * control_step_);
  if (const auto changed = new_params_.find(robot); changed != new_params_.end()) {
    out_ << ", \"params\": [";
    for (std::size_t k = 0; k < changed->second.size(); ++k) out_ << (k ? ", " : "") << paramsJson(changed->second[k]);
    out_ << "]";
    new_params_.erase(changed);
  }
  out_ << ", \"readings\": " << trace::readingsJson(in) << ", \"commands\": " << trace::commandsJson(commands)
       << ", \"status\": " << trace::statusJson(status) << "}\n";
}

void DecisionTrace::reconfigured(long robot, long, const std::vector<ParamEntry>& params) {
  new_params_[robot].push_back(params);
}

Result<bool> DecisionTrace::finish() {
  out_.flush();
  if (!out_) return fileError(file_, "cannot write the trace (disk full?)");
  out_.close();
  return true;
}

}  // namespace swarmsim::simulation
