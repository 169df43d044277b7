#include "simulation/prepared_scenario.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>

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
    hardware->sensor_noise.push_back(d.noise);
    hardware->sensor_mounts.push_back(d.mount);
    hardware->sensing_reach = std::max(hardware->sensing_reach, hardware->sensors.back()->bodyReach());
  }
  hardware->sensing_reach += hardware->model->body.radius;
  // A sensor on a link may be anywhere on the body, up to its radius out.
  if (std::any_of(hardware->sensor_mounts.begin(), hardware->sensor_mounts.end(),
                  [](const auto& mount) { return mount.has_value(); }))
    hardware->sensing_reach += hardware->model->body.radius;
  for (const auto& d : hardware->model->actuators)
    hardware->actuators.push_back(devices.actuators.find(d.type)->create(d.params));
  return std::shared_ptr<const RobotHardware>(std::move(hardware));
}

// Bullet rigid bodies need a heavier chassis than its wheels, wheels big
// enough for casters below the chassis, and sub-steps short enough to keep
// contacts stable (measured: 10 ms works, 1 s sub-steps blow robots apart).
constexpr double kMaxDynamicSubstep = 0.02;  // s
constexpr double kMinDynamicWheelRadius = 0.005;  // m

// An articulated body whose wheels' motors give `torque` (N m).
std::shared_ptr<const world::ArticulatedSpec> withWheelTorque(const world::ArticulatedSpec& spec, double torque) {
  auto out = std::make_shared<world::ArticulatedSpec>(spec);
  for (const auto* wheels : {&out->left_wheels, &out->right_wheels})
    for (const world::DrivenWheel& w : *wheels) out->joints[w.joint].effort = torque;
  return out;
}

std::optional<std::string> dynamicProblem(const world::BodySpec& body,
                                          const world::PhysicsSettings& physics) {
  const bool wheeled = !body.flight.present && !body.climbing.present && !body.articulated;
  if (wheeled)
    if (auto problem = world::dynamicWheeledProblem(body)) return problem;
  if (wheeled && body.wheel_radius < kMinDynamicWheelRadius)
    return "wheels under " + formatNumber(kMinDynamicWheelRadius) + " m radius";
  const double substep = physics.control_step / physics.substeps;
  if (substep > kMaxDynamicSubstep)
    return "physics sub-steps of " + formatNumber(substep) + " s are too long (at most " +
           formatNumber(kMaxDynamicSubstep) + " s: raise physics.substeps)";
  return std::nullopt;
}

// The first device type the controller names that the model declares
// neither as a sensor nor as an actuator.
std::optional<std::string> missingDevice(const ControllerRegistry::Type& controller,
                                         const robots::RobotModel& model) {
  const auto declared = [&](const std::string& type) {
    for (const auto* devices : {&model.sensors, &model.actuators})
      for (const auto& device : *devices)
        if (device.type == type) return true;
    return false;
  };
  for (const auto& type : controller.devices)
    if (!declared(type)) return type;
  return std::nullopt;
}

// Where a group's robots will work, for its controller's parameter checks.
Surroundings surroundings(const scenario::ScenarioDefinition& d,
                          const scenario::RobotGroupDefinition& group, const world::BodySpec& body,
                          const robots::RobotModel& model) {
  Surroundings s;
  for (const auto* devices : {&model.sensors, &model.actuators})
    for (const auto& device : *devices) s.devices.push_back(device.type);
  const world::Box2 arena = d.world.arena.outline.bounds();
  const world::Box2 start = group.placement.bounds();
  s.min_x = arena.min.x();
  s.min_y = arena.min.y();
  s.max_x = arena.max.x();
  s.max_y = arena.max.y();
  if (d.world.ceiling.present) s.ceiling = d.world.ceiling.height;
  s.robot_height = body.height;
  s.start_min_x = start.min.x();
  s.start_min_y = start.min.y();
  s.start_max_x = start.max.x();
  s.start_max_y = start.max.y();
  s.heading = group.heading;
  return s;
}

// Each misfit at the parameter's key, or at the controller's name when the
// parameter has its default.
void reportMisfits(const ControllerRegistry::Type& type, const scenario::ControllerDefinition& c,
                   const Surroundings& around, Diagnostics& errors) {
  if (!type.misfits) return;
  for (const MisfitParam& m : type.misfits(c.params, around)) {
    const auto given = std::find_if(c.params.begin(), c.params.end(),
                                    [&](const ParamEntry& e) { return e.key == m.name; });
    if (given != c.params.end())
      errors.push_back({c.params_where[static_cast<std::size_t>(given - c.params.begin())], m.message});
    else
      errors.push_back({c.where, m.name + " (its default): " + m.message});
  }
}

// The interference map is dense: bound its memory (8 bytes a cell with the
// counts and the CSV line they become).
constexpr double kMaxMapCells = 5e7;

std::optional<Diagnostic> mapProblem(const scenario::ScenarioDefinition& d) {
  if (!d.outputs.interference_map) return std::nullopt;
  const world::Box2 box = d.world.arena.outline.bounds();
  const double cells = std::ceil((box.max.x() - box.min.x()) / d.outputs.interference_cell) *
                       std::ceil((box.max.y() - box.min.y()) / d.outputs.interference_cell);
  if (cells <= kMaxMapCells) return std::nullopt;
  return Diagnostic{SourceLocation{d.file, 0, 0, "outputs.interference_cell"},
                    "the interference map over this arena would need " + formatNumber(cells) +
                        " cells (at most " + formatNumber(kMaxMapCells) +
                        "): use larger cells or interference_map: false"};
}

// Why robots of `group` cannot have `fault`: the part it breaks is not theirs.
std::optional<std::string> faultMisfit(const scenario::FaultDefinition& fault,
                                       const PreparedGroup& group) {
  using Kind = scenario::FaultDefinition::Kind;
  const std::string robots = "robots of group '" + group.definition->name + "' (" +
                             group.hardware->model->name + ") have ";
  switch (fault.kind) {
    case Kind::sensor: {
      std::vector<std::string> types;
      for (const auto& d : group.hardware->model->sensors)
        if (std::find(types.begin(), types.end(), d.type) == types.end()) types.push_back(d.type);
      if (std::find(types.begin(), types.end(), fault.sensor) != types.end()) return std::nullopt;
      return robots + "no sensor '" + fault.sensor + "'; theirs: " + joinNames(types, ", ");
    }
    case Kind::wheels:
      if (group.body.flight.present || group.body.climbing.present) return robots + "no wheels";
      return std::nullopt;
    case Kind::gripper:
      if (!group.body.gripper.present) return robots + "no gripper";
      return std::nullopt;
    case Kind::battery:
      if (!group.body.flight.present) return robots + "no battery: only flying robots run on one";
      return std::nullopt;
  }
  return std::nullopt;
}

// Every fault event fits each robot it may strike: those it names, or the
// group it draws from. Robot ids number the groups' robots, then those
// that add events bring, in firing order.
void reportFaultMisfits(const PreparedScenario& p, Diagnostics& errors) {
  std::vector<std::size_t> owner;
  for (std::size_t g = 0; g < p.definition.groups.size(); ++g)
    owner.insert(owner.end(), static_cast<std::size_t>(p.definition.groups[g].count), g);
  for (const auto& event : p.definition.events) {
    owner.insert(owner.end(), static_cast<std::size_t>(event.robotsAdded()), event.group);
    const auto* fault = std::get_if<scenario::FaultAction>(&event.action);
    if (!fault) continue;
    std::vector<std::size_t> groups;
    for (long id : fault->robots) groups.push_back(owner.at(static_cast<std::size_t>(id)));
    if (fault->robots.empty()) groups.push_back(event.group);
    for (std::size_t g : groups)
      if (auto misfit = faultMisfit(fault->fault, p.groups[g])) {
        errors.push_back({event.where, *misfit});
        break;
      }
  }
}

}  // namespace

Result<std::shared_ptr<const PreparedScenario>> prepare(scenario::ScenarioDefinition definition,
                                                        const plugins::Catalogue& catalogue,
                                                        std::optional<FlowBalance> flow_balance) {
  const ControllerRegistry& controllers = catalogue.controllers();
  auto prepared = std::make_shared<PreparedScenario>();
  prepared->flow_balance = flow_balance;
  Diagnostics errors;
  // A type of plugin `origin` (empty: swarmsim's own), named at `where`:
  // recorded; refused unless the scenario names the plugin or it is loaded
  // for every scenario (else the scenario would run only after another
  // that names it, in one sweep, and nowhere alone).
  const auto uses = [&](const std::string& origin, const SourceLocation& where, const std::string& what) {
    const plugins::LoadedPlugin* plugin = catalogue.plugin(origin);
    if (!plugin) return true;
    const auto& named = prepared->definition.plugins;
    if (!plugin->for_every_scenario && std::find(named.begin(), named.end(), plugin->path) == named.end()) {
      errors.push_back({where, what + " comes from plugin " + plugin->path +
                                   ", which this scenario does not name: add it to the scenario's "
                                   "plugins, or load it with --plugin"});
      return false;
    }
    const auto& used = prepared->plugins;
    if (std::none_of(used.begin(), used.end(), [&](const auto& p) { return p.path == plugin->path; }))
      prepared->plugins.push_back(*plugin);
    return true;
  };
  prepared->definition = std::move(definition);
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
    if (auto missing = missingDevice(*controller, *hardware->model)) {
      errors.push_back({group.controller.where, "controller '" + group.controller.name +
                                                    "' needs the robot's " + *missing +
                                                    ", which " + group.model + " does not declare"});
      continue;
    }
    world::BodySpec body = hardware->model->body;
    body.level_of_detail = group.level_of_detail;
    if ((body.flight.present || body.climbing.present) &&
        body.level_of_detail != world::LevelOfDetail::dynamic) {
      errors.push_back({group.model_where,
                        std::string(body.flight.present ? "a flying" : "a climbing") +
                            " robot needs level_of_detail: dynamic (kinematic robots drive on "
                            "the floor)"});
      continue;
    }
    if (body.articulated && body.articulated->left_wheels.empty() &&
        body.level_of_detail != world::LevelOfDetail::dynamic) {
      errors.push_back({group.model_where, "model '" + hardware->model->name +
                                               "' has joints but no differential_drive: its joints move at "
                                               "level_of_detail: dynamic only"});
      continue;
    }
    if (body.level_of_detail != world::LevelOfDetail::dynamic &&
        std::any_of(hardware->model->sensors.begin(), hardware->model->sensors.end(),
                    [](const auto& sensor) { return sensor.mount && sensor.mount->part > 0; })) {
      errors.push_back({group.model_where, "model '" + hardware->model->name +
                                               "' has a sensor on a link that moves on a joint: the link moves at "
                                               "level_of_detail: dynamic only"});
      continue;
    }
    if (group.wheel_torque) {
      body.max_wheel_torque = *group.wheel_torque;
      if (body.articulated) body.articulated = withWheelTorque(*body.articulated, *group.wheel_torque);
    }
    if (body.level_of_detail == world::LevelOfDetail::dynamic)
      if (auto problem = dynamicProblem(body, prepared->definition.world.physics)) {
        errors.push_back({group.model_where, "level_of_detail dynamic: " + *problem});
        continue;
      }
    const std::size_t before = errors.size();
    reportMisfits(*controller, group.controller, surroundings(prepared->definition, group, body, *hardware->model),
                  errors);
    if (errors.size() > before) continue;
    if (!uses(controller->origin, group.controller.where, "controller '" + controller->name + "'")) continue;
    prepared->groups.push_back({&group, hardware, controller, body});
  }
  for (const auto& observer : prepared->definition.observers) {
    const auto* type = catalogue.observers().find(observer.type);
    if (!type) {
      errors.push_back({observer.where, "unknown observer '" + observer.type + "'; valid: " +
                                            joinNames(catalogue.observers().names(), ", ")});
      continue;
    }
    if (!uses(type->origin, observer.where, "observer '" + type->name + "'")) continue;
    prepared->observers.push_back({&observer, type});
  }
  // Every robot, those that events add too, is of one of the groups.
  prepared->definition.world.physics.two_friction_directions =
      std::any_of(prepared->groups.begin(), prepared->groups.end(), [](const PreparedGroup& group) {
        const world::BodySpec& body = group.body;
        return body.level_of_detail == world::LevelOfDetail::dynamic && !body.flight.present &&
               !body.climbing.present && !(body.articulated && body.articulated->left_wheels.empty());
      });
  if (auto problem = mapProblem(prepared->definition)) errors.push_back(*problem);
  if (errors.empty()) reportFaultMisfits(*prepared, errors);  // groups line up with the definition's
  if (!errors.empty()) return errors;
  return std::shared_ptr<const PreparedScenario>(std::move(prepared));
}

}  // namespace swarmsim::simulation
