#include "simulation/prepared_scenario.h"

#include <algorithm>
#include <map>

#include "robots/model_loader.h"

namespace swarmsim::simulation {

namespace {

Result<std::shared_ptr<const RobotHardware>> buildHardware(const std::string& file,
                                                           const SourceLocation& named_at) {
  const auto devices = robots::builtinDevices();
  auto model = robots::loadRobotModel(file, devices);
  if (!model) {
    Diagnostics errors{{named_at, "cannot load robot model " + file}};
    errors.insert(errors.end(), model.errors().begin(), model.errors().end());
    return errors;
  }
  auto hardware = std::make_shared<RobotHardware>();
  hardware->model = std::make_shared<const robots::RobotModel>(std::move(model.value()));
  for (const auto& d : hardware->model->sensors) {
    hardware->sensors.push_back(devices.sensors.find(d.type)->create(d.params));
    hardware->sensing_reach = std::max(hardware->sensing_reach, hardware->sensors.back()->bodyReach());
  }
  hardware->sensing_reach += hardware->model->body.radius;
  for (const auto& d : hardware->model->actuators)
    hardware->actuators.push_back(devices.actuators.find(d.type)->create(d.params));
  return std::shared_ptr<const RobotHardware>(std::move(hardware));
}

}  // namespace

Result<std::shared_ptr<const PreparedScenario>> prepare(scenario::ScenarioDefinition definition,
                                                        const ControllerRegistry& controllers) {
  auto prepared = std::make_shared<PreparedScenario>();
  prepared->definition = std::move(definition);
  Diagnostics errors;
  std::map<std::string, std::shared_ptr<const RobotHardware>> by_file;
  for (const auto& group : prepared->definition.groups) {
    auto& hardware = by_file[group.model];
    if (!hardware) {
      auto built = buildHardware(group.model, group.model_where);
      if (!built) {
        errors.insert(errors.end(), built.errors().begin(), built.errors().end());
        continue;
      }
      hardware = built.value();
    }
    const auto* controller = controllers.find(group.controller.name);
    if (!controller) {
      errors.push_back({group.controller.where,
                        "unknown controller '" + group.controller.name + "'; valid: " +
                            joinNames(controllers.names(), ", ")});
      continue;
    }
    world::WheeledBodySpec body = hardware->model->body;
    body.level_of_detail = group.level_of_detail;
    prepared->groups.push_back({&group, hardware, controller, body});
  }
  if (!errors.empty()) return errors;
  return std::shared_ptr<const PreparedScenario>(std::move(prepared));
}

}  // namespace swarmsim::simulation
