#include "simulation/simulation.h"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "common/overloaded.h"
#include "simulation/crash_guard.h"
#include "simulation/prey_handling.h"
#include "simulation/streams.h"
#include "simulation/watchdog.h"

namespace swarmsim::simulation {

namespace {

// Calls `code`, a controller's or an observer's (named `label`), marked as
// such for the crash guard; what it threw, if it did.
template <class Code>
std::optional<std::string> userCall(const std::string& label, long step, double control_step, Code&& code) {
  try {
    const InUserCode in(label.c_str(), step, control_step);
    code();
    return std::nullopt;
  } catch (const std::exception& e) {
    return std::string(e.what());
  } catch (...) {
    return std::string("a non-standard exception");
  }
}

// The names an observer gives its columns or metrics: each plain
// (plugins::plainName) and none twice; why not, or nothing.
std::optional<std::string> misnamed(const std::vector<std::string>& names, const char* what) {
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (const auto problem = plugins::plainNameProblem(names[k])) return std::string(what) + " " + *problem;
    if (std::find(names.begin(), names.begin() + static_cast<long>(k), names[k]) != names.begin() + static_cast<long>(k))
      return std::string(what) + " '" + names[k] + "' twice";
  }
  return std::nullopt;
}

}  // namespace

Simulation::Simulation(std::shared_ptr<const PreparedScenario> scenario)
    : scenario_(std::move(scenario)),
      world_(scenario_->definition.world),
      event_random_(streamSeed(scenario_->definition.seed, Stream::events, 0)),
      metrics_(scenario_->definition.world.arena.outline.bounds(),
               scenario_->definition.outputs.interference_cell,
               scenario_->definition.outputs.interference_map,
               scenario_->definition.outputs.timeseries_every) {}

Result<std::unique_ptr<Simulation>> Simulation::create(
    std::shared_ptr<const PreparedScenario> scenario) {
  const CrashGuard guard({});  // controllers' and observers' constructors run here
  std::unique_ptr<Simulation> simulation(new Simulation(std::move(scenario)));
  const auto& definition = simulation->scenario_->definition;
  // Controllers keep a pointer to their robot's stream: robots_ never moves.
  simulation->robots_.reserve(static_cast<std::size_t>(definition.robotCapacity()));
  const auto& obstacles = definition.world.obstacles;
  for (std::size_t k = 0; k < obstacles.size(); ++k)
    if (obstacles[k].mass > 0 && simulation->world_.obstacleRole(k) == world::ObstacleRole::object) {
      simulation->objects_.push_back(k);
      simulation->metrics_.addObject(obstacles[k].name, obstacles[k].type,
                                     simulation->world_.obstaclePosition(k));
    }
  RandomStream placement(streamSeed(definition.seed, Stream::placement, 0));
  for (const PreparedGroup& group : simulation->scenario_->groups) {
    simulation->group_params_.push_back(group.definition->controller.params);
    for (long k = 0; k < group.definition->count; ++k)
      if (auto added = simulation->addRobot(group, group.definition->placement,
                                            {group.definition->placement_where, k,
                                             group.definition->count},
                                            placement);
          !added)
        return added.errors();
  }
  if (auto made = simulation->makeObservers(); !made) return made.errors();
  return simulation;
}

Result<bool> Simulation::makeObservers() {
  const auto& definition = scenario_->definition;
  const double dt = definition.world.physics.control_step;
  std::vector<std::string> columns;
  for (const PreparedObserver& observer : scenario_->observers) {
    ObserverSlot& slot = observers_.emplace_back();
    slot.prepared = &observer;
    slot.label = "the observer '" + observer.definition->name + "' (" + observer.type->name +
                 (observer.type->origin.empty() ? "" : " of plugin " + observer.type->origin) + ")";
    const ObserverContext context{dt, definition.control_steps, definition.seed};
    std::vector<std::string> own;
    if (const auto thrown = userCall(slot.label, 0, dt, [&] {
          slot.instance = observer.type->create(observer.definition->params, context);
          own = slot.instance->columns();
        }))
      return Diagnostic{observer.definition->where, slot.label + " could not be made: " + *thrown};
    if (const auto problem = misnamed(own, "gives the timeseries column"))
      return Diagnostic{observer.definition->where, slot.label + " " + *problem};
    slot.first_column = columns.size();
    slot.columns = own.size();
    for (const auto& column : own) columns.push_back(observer.definition->name + "." + column);
  }
  metrics_.observeColumns(std::move(columns));
  if (observers_.empty()) return true;
  for (const auto& zone : definition.world.zones) {
    auto& outline = zone_outlines_.emplace_back();
    for (const auto& p : zone.area.points) outline.push_back({p.x(), p.y()});
  }
  for (std::size_t k = 0; k < definition.world.zones.size(); ++k) {
    const auto& zone = definition.world.zones[k];
    static constexpr std::array<std::string_view, 4> kRoles{"plain", "source", "exchange", "nest"};
    zone_views_.push_back({zone.name, kRoles[static_cast<std::size_t>(zone.role)], zone.ground,
                           zone_outlines_[k]});
  }
  for (std::size_t index : objects_)
    object_views_.push_back({definition.world.obstacles[index].name, definition.world.obstacles[index].type});
  return true;
}

Result<bool> Simulation::addRobot(const PreparedGroup& group, const world::Polygon& region,
                                  const Placing& placing, RandomStream& placement) {
  const auto at = drawPoint(region, placement, [&](const world::Vec2& p) {
    return world_.isFree(p, group.body.radius);
  });
  if (!at)
    return Diagnostic{placing.where, "cannot place robot " + std::to_string(placing.k + 1) + " of " +
                                         std::to_string(placing.count) + " of group '" +
                                         group.definition->name +
                                         "': the region is too small, full, or outside the arena"};
  // Drawn even when the group sets it, so that it moves no other robot.
  const double drawn = placement.uniform(-M_PI, M_PI);
  const double yaw = group.definition->heading.value_or(drawn);
  const auto index = static_cast<std::uint64_t>(robots_.size());
  const world::BodyId body = world_.addRobot(group.body, {at->x(), at->y(), yaw});
  assert(body == robots_.size());  // the watchdog finds robots by body
  Robot& robot = robots_.emplace_back(
      Robot{body, &group, Presence::working,
            RandomStream(streamSeed(scenario_->definition.seed, Stream::sensor_noise, index)),
            RandomStream(streamSeed(scenario_->definition.seed, Stream::controller, index)),
            nullptr, {}, {}, {}, {}, {}, {}});
  const auto group_index = static_cast<std::size_t>(&group - scenario_->groups.data());
  metrics_.addRobot(group_index, true);  // its id: robots_ and the ledger grow together
  const ControllerContext context{body, scenario_->definition.world.physics.control_step,
                                  &robot.controller_random};
  robot.label = "the controller '" + group.controller->name + "' of robot " +
                std::to_string(index) + " (group '" + group.definition->name + "')";
  if (const auto thrown = userCall(robot.label, steps_, context.control_step, [&] {
        robot.controller = group.controller->create(group_params_[group_index], context);
      }))
    return Diagnostic{group.definition->controller.where, robot.label + " could not be made: " + *thrown};
  signals_.emplace_back();
  return true;
}

long Simulation::workingRobots() const {
  long working = 0;
  for (const Robot& robot : robots_) working += robot.presence == Presence::working;
  return working;
}

void Simulation::fireEvents() {
  const auto& events = scenario_->definition.events;
  while (!failure_ && next_event_ < events.size() && events[next_event_].step <= steps_)
    fire(events[next_event_++]);
}

void Simulation::fire(const scenario::EventDefinition& event) {
  const PreparedGroup& group = scenario_->groups[event.group];
  // The robots the event names, or a draw among the group's working ones;
  // not those that left the world since (drawn earlier, or the watchdog's).
  const auto strike = [&](const scenario::StruckRobots& struck) {
    std::vector<Robot*> chosen;
    for (long id : struck.robots) chosen.push_back(&robots_[static_cast<std::size_t>(id)]);
    if (struck.robots.empty()) {
      for (Robot& robot : robots_)
        if (robot.group == &group && robot.presence == Presence::working) chosen.push_back(&robot);
      chosen = drawWithoutReplacement(std::move(chosen), static_cast<std::size_t>(struck.count),
                                      event_random_);
    }
    std::erase_if(chosen, [](const Robot* robot) { return robot->presence == Presence::removed; });
    return chosen;
  };
  std::visit(
      Overloaded{
          [&](const scenario::SetAction& set) {
            group_params_[event.group] = set.params;
            for (Robot& robot : robots_) {
              if (robot.group != &group || robot.presence == Presence::removed) continue;
              if (const auto thrown = userCall(robot.label, steps_, scenario_->definition.world.physics.control_step,
                                               [&] { group.controller->reconfigure(*robot.controller, set.params); }))
                return fail(robot.label + " threw when an event gave it new parameters", duringStep(), *thrown);
              const auto id = static_cast<std::size_t>(&robot - robots_.data());
              if (recorder_ && id < recorded_.size() && recorded_[id])
                recorder_->reconfigured(static_cast<long>(id), steps_, set.params);
            }
          },
          [&](const scenario::AddAction& add) {
            metrics_.populationChanged(world_.time());
            RandomStream placement = additionPlacement(scenario_->definition, event);
            for (long k = 0; k < add.count; ++k)
              if (auto added = addRobot(group, add.placement, {event.where, k, add.count}, placement);
                  !added) {
                failure_ = added.errors().front();
                return;
              }
          },
          [&](const scenario::RemoveAction& remove) {
            metrics_.populationChanged(world_.time());
            for (Robot* robot : strike(remove)) removeRobot(*robot, RobotFate::removed);
          },
          [&](const scenario::DisableAction& disable) {
            metrics_.populationChanged(world_.time());
            for (Robot* robot : strike(disable)) {
              if (robot->presence != Presence::working) continue;  // disabled already
              metrics_.robotStopped(static_cast<long>(robot - robots_.data()), steps_, RobotFate::disabled);
              robot->presence = Presence::disabled;
              world_.setWheelSpeeds(robot->body, 0, 0);
              robots::Signals& signals = signals_[robot->body];
              signals.leds = colours::off;
              signals.prey_intent = PreyIntent::hold;
              signals.broadcasting = false;
            }
          },
          // Robots pushed or broken still work: the population is the same.
          [&](const scenario::PushAction& push) {
            for (Robot* robot : strike(push)) world_.push(robot->body, push.impulse);
          },
          [&](const scenario::FaultAction& fault) {
            for (Robot* robot : strike(fault)) breakPart(*robot, fault.fault);
          },
      },
      event.action);
}

void Simulation::removeRobot(Robot& robot, RobotFate fate) {
  metrics_.robotStopped(static_cast<long>(&robot - robots_.data()), steps_, fate);
  robot.presence = Presence::removed;
  world_.removeBody(robot.body);
  signals_[robot.body] = {};
}

void Simulation::sense() {
  const double noise = scenario_->definition.sensor_noise;
  for (Robot& robot : robots_) {
    if (robot.presence != Presence::working) continue;
    const world::Pose2 pose = robot.sensed_at = world_.pose(robot.body);
    auto& nearby = robot.buffers.nearby;
    nearby.clear();
    world_.bodiesNear({pose.x, pose.y}, robot.group->hardware->sensing_reach, robot.body, nearby);
    const world::Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
    const RobotHardware& hardware = *robot.group->hardware;
    for (std::size_t k = 0; k < hardware.sensors.size(); ++k) {
      const double own = hardware.sensor_noise[k];
      auto* fault = k < robot.faults.sensors.size() && robot.faults.sensors[k]
                        ? &*robot.faults.sensors[k]
                        : nullptr;
      using Mode = scenario::FaultDefinition::Mode;
      const auto& mount = hardware.sensor_mounts[k];
      const world::LinkPose mounted = mount ? robots::mountPose(world_, robot.body, *mount) : world::LinkPose{};
      const robots::SensingContext context{
          world_,  robot.body, pose,   heading, signals_, nearby, robot.sensor_noise,
          fault && fault->mode == Mode::noisy ? fault->noise : std::isnan(own) ? noise : own,
          mount ? &mounted : nullptr};
      if (!fault || fault->mode == Mode::noisy) {
        hardware.sensors[k]->read(context, robot.buffers);
      } else if (fault->mode == Mode::silent && !fault->silenced) {
        robots::silence(*hardware.sensors[k], context, robot.buffers);
        fault->silenced = true;
      }  // else stuck, or silenced already: its readings stay as they are
    }
    const robots::Signals& own = signals_[robot.body];  // the prey holder's own sensor
    robot.buffers.carrying_prey = own.carrying_prey;
    robot.buffers.prey_type = own.prey_type;
  }
}

void Simulation::decide() {
  const double dt = scenario_->definition.world.physics.control_step;
  for (std::size_t id = 0; id < robots_.size(); ++id) {
    Robot& robot = robots_[id];
    if (robot.presence != Presence::working) continue;
    const Readings readings = view(robot.buffers);
    if (const auto thrown = userCall(robot.label, steps_, dt, [&] {
          robot.controller->step(readings, robot.commands);
          robot.status = robot.controller->status();
        }))
      return fail(robot.label + " threw", duringStep(), *thrown);
    if (recorder_ && id < recorded_.size() && recorded_[id])
      recorder_->decided(static_cast<long>(id), steps_, readings, robot.commands, robot.status);
  }
}

void Simulation::recordDecisions(DecisionRecorder* recorder, const std::vector<long>& robots) {
  recorder_ = recorder;
  recorded_.assign(static_cast<std::size_t>(scenario_->definition.robotCapacity()), false);
  for (long id : robots)
    if (id >= 0 && static_cast<std::size_t>(id) < recorded_.size()) recorded_[static_cast<std::size_t>(id)] = true;
}

std::string Simulation::duringStep() const {
  char when[96];
  std::snprintf(when, sizeof when, "at %.1f s simulated (control step %ld)",
                scenario_->definition.world.physics.control_step * static_cast<double>(steps_), steps_ + 1);
  return when;
}

std::string Simulation::afterStep() const {
  if (steps_ == 0) return "before the first control step";
  char when[96];
  std::snprintf(when, sizeof when, "after control step %ld (%.1f s simulated)", steps_, world_.time());
  return when;
}

void Simulation::fail(const std::string& what, const std::string& when, const std::string& why) {
  failure_ = fileError(scenario_->definition.file,
                       "run failed: " + what + " " + when + ": " + why + "; no results written");
}

void Simulation::act() {
  for (Robot& robot : robots_) {
    if (robot.presence != Presence::working) continue;
    robots::ActuationContext context{world_, robot.body, signals_[robot.body]};
    const Commands* commands = &robot.commands;
    Commands broken;
    if (robot.faults.inActuation()) {
      broken = robot.commands;
      broken.left_wheel_speed *= robot.faults.wheel_strength;
      broken.right_wheel_speed *= robot.faults.wheel_strength;
      if (robot.faults.gripper_jammed) broken.gripper_closed = false;
      commands = &broken;
    }
    for (const auto& actuator : robot.group->hardware->actuators) actuator->apply(*commands, context);
  }
}

// An object lies stored when it rests on the ground (its centre no higher
// than half its height, and a centimetre) in a nest zone: dropped there,
// not held over it.
bool Simulation::storedAt(std::size_t k, const world::Vec3& at) const {
  constexpr double kResting = 0.01;  // m
  const world::ZoneDefinition* zone = world_.zoneAt(at.head<2>());
  return zone && zone->role == world::ZoneRole::nest &&
         at.z() - world_.groundHeight(at.head<2>()) <=
             scenario_->definition.world.obstacles[objects_[k]].size.z() / 2 + kResting;
}

void Simulation::observeObjects() {
  for (std::size_t k = 0; k < objects_.size(); ++k) {
    const world::Vec3 at = world_.obstaclePosition(objects_[k]);
    metrics_.objectAt(k, at, storedAt(k, at), world_.time());
  }
}

void Simulation::observe() {
  observeObjects();
  for (std::size_t id = 0; id < robots_.size(); ++id) {
    const Robot& robot = robots_[id];
    if (robot.presence != Presence::working) continue;
    const ControllerStatus& status = robot.status;
    metrics_.countRobot(status.subtask, status.perceives_obstacle, status.in_partition_manoeuvre,
                        signals_[robot.body].carrying_prey, {robot.sensed_at.x, robot.sensed_at.y});
    if (!status.finished.empty()) metrics_.countFinished(status.finished);
    // The status is of the step just done (steps_ - 1); grips as it left
    // them. Only dynamic bodies with a gripper or a ring can be in one.
    const world::BodySpec& body = robot.group->body;
    const bool grips = body.level_of_detail == world::LevelOfDetail::dynamic &&
                       (body.gripper.present || body.ring.present);
    metrics_.countRobotStep(static_cast<long>(id), steps_ - 1, status.subtask,
                            status.switching_over, grips ? sampleGrip(world_, robot.body) : GripSample{});
  }
  if (!observers_.empty()) runObservers();
  if (failure_) return;
  if (finished()) {  // the world keeps each robot's count: summed once, at the end
    double energy = 0;
    for (const Robot& robot : robots_) energy += world_.energyUsed(robot.body);
    metrics_.energySpent(energy);
  }
  metrics_.endStep(steps_, finished());
}

void Simulation::updateView() {
  if (robot_views_.size() < robots_.size()) robot_views_.resize(robots_.size());
  for (std::size_t id = 0; id < robots_.size(); ++id) {
    const Robot& robot = robots_[id];
    RobotView& v = robot_views_[id];
    if (v.model.empty()) {
      const PreparedGroup& group = *robot.group;
      v.id = static_cast<std::uint32_t>(id);
      v.group = group.definition->name;
      v.model = group.hardware->model->name;
      v.controller = group.controller->name;
    }
    v.presence = robot.presence == Presence::working    ? RobotPresence::working
                 : robot.presence == Presence::disabled ? RobotPresence::disabled
                                                        : RobotPresence::removed;
    if (robot.presence == Presence::removed) continue;  // keeps where it left
    const world::Vec3 at = world_.position(robot.body);
    v.x = at.x(), v.y = at.y(), v.z = at.z();
    v.yaw = world_.pose(robot.body).yaw;
    const robots::Signals& signals = signals_[robot.body];
    v.leds = signals.leds;
    v.subtask = robot.status.subtask;
    v.carrying_prey = signals.carrying_prey;
    v.prey_type = signals.prey_type;
    v.held_object = -1;
    const auto* arms = world_.part<world::ArmsControl>(robot.body);
    if (const auto held = arms ? arms->heldObstacle() : std::nullopt)
      for (std::size_t k = 0; k < objects_.size(); ++k)
        if (objects_[k] == *held) v.held_object = static_cast<std::int32_t>(k);
    const auto* gripper = world_.part<world::GripperControl>(robot.body);
    const auto gripped = gripper ? gripper->held() : std::nullopt;
    v.gripped_robot = gripped ? static_cast<std::int32_t>(*gripped) : -1;
  }
  for (std::size_t k = 0; k < object_views_.size(); ++k) {
    const world::Vec3 at = world_.obstaclePosition(objects_[k]);
    ObjectView& v = object_views_[k];
    v.x = at.x(), v.y = at.y(), v.z = at.z();
    v.stored = storedAt(k, at);
  }
}

void Simulation::runObservers() {
  updateView();
  const double dt = scenario_->definition.world.physics.control_step;
  const RunView view{steps_, world_.time(), robot_views_, object_views_, zone_views_,
                     metrics_.preyDelivered()};
  const std::span<double> row = metrics_.observedRow();
  for (ObserverSlot& slot : observers_)
    if (const auto thrown = userCall(slot.label, steps_, dt, [&] {
          slot.instance->observe(view, row.subspan(slot.first_column, slot.columns));
          if (auto reason = slot.instance->stopReason(); reason && !ended_early_)
            ended_early_ = EarlyEnd{slot.prepared->definition->name, std::move(*reason), steps_};
        }))
      return fail(slot.label + " threw", afterStep(), *thrown);
  if (!finished()) return;
  std::vector<ObservedMetric> measured;
  for (ObserverSlot& slot : observers_) {
    std::vector<ObserverMetric> own;
    if (const auto thrown = userCall(slot.label, steps_, dt, [&] { own = slot.instance->metrics(); }))
      return fail(slot.label + " threw when asked for its metrics", afterStep(), *thrown);
    std::vector<std::string> names;
    for (const auto& m : own) names.push_back(m.name);
    if (const auto problem = misnamed(names, "gives the metric"))
      return fail(slot.label + " " + *problem, afterStep(), "metrics.json cannot hold it");
    for (const auto& m : own) measured.push_back({slot.prepared->definition->name + "." + m.name, m.value});
  }
  metrics_.observed(std::move(measured));
}

void Simulation::step() {
  if (steps_ == 0 && !observers_.empty() && !observed_start_) {
    // The run as placed, within the step loop (and under its crash guard
    // and time limit): an observer may end it before the first step.
    observed_start_ = true;
    runObservers();
    if (failure_ || ended_early_) return;
  }
  fireEvents();
  if (failure_) return;
  sense();
  decide();
  if (failure_) return;
  act();
  const PreyEvents prey = handlePrey(world_, signals_, scenario_->definition.handover_distance);
  metrics_.countPreyEvents(prey.delivered, prey.passed);
  world_.step();
  ++steps_;
  watch();
  if (failure_) return;
  observe();
}

void Simulation::breakPart(Robot& robot, const scenario::FaultDefinition& fault) {
  using Kind = scenario::FaultDefinition::Kind;
  switch (fault.kind) {
    case Kind::sensor: {
      const auto& declared = robot.group->hardware->model->sensors;
      robot.faults.sensors.resize(declared.size());
      for (std::size_t k = 0; k < declared.size(); ++k)
        if (declared[k].type == fault.sensor) robot.faults.sensors[k] = {fault.mode, fault.noise};
      break;
    }
    case Kind::wheels:
      robot.faults.wheel_strength = fault.strength;
      break;
    case Kind::gripper:
      robot.faults.gripper_jammed = true;
      break;
    case Kind::battery:
      if (auto* flight = world_.part<world::FlightControl>(robot.body)) flight->emptyBattery();
      break;
  }
}

// Each robot whose body left the world or whose motion the physics lost
// either ends the run (its metrics would be garbage from then on) or, as
// the scenario chooses, leaves the world; either way it is recorded.
void Simulation::watch() {
  const world::WorldDefinition& definition = scenario_->definition.world;
  const world::Box2 arena = definition.arena.outline.bounds();
  std::vector<std::optional<std::string>> causes(robots_.size());
  for (const world::MotionFault& fault : world_.motionFaults())
    causes[fault.body] = fault.cause;  // robots' bodies are added in their order
  for (std::size_t id = 0; id < robots_.size(); ++id) {
    Robot& robot = robots_[id];
    if (robot.presence == Presence::removed) continue;
    if (!causes[id]) causes[id] = outOfWorld(world_.position(robot.body), arena, definition.ceiling);
    if (!causes[id]) continue;
    const PhysicsFault& fault = metrics_.physicsFault(
        {steps_, world_.time(), static_cast<long>(id), robot.group->definition->name, *causes[id]});
    if (scenario_->definition.on_physics_fault == scenario::OnPhysicsFault::stop) {
      failure_ = fileError(scenario_->definition.file, "the physics broke down: " + describe(fault));
      return;
    }
    removeRobot(robot, RobotFate::faulted);
  }
}

}  // namespace swarmsim::simulation
