#include "simulation/simulation.h"

#include <cmath>

#include "simulation/prey_handling.h"

namespace swarmsim::simulation {

namespace {

// Independent streams per robot and purpose, derived from the run seed.
enum class Stream : std::uint64_t { placement = 1, sensor_noise = 2, controller = 3 };

std::uint64_t streamSeed(std::uint64_t run_seed, Stream purpose, std::uint64_t robot) {
  return mixSeed(mixSeed(run_seed ^ mixSeed(static_cast<std::uint64_t>(purpose))) + robot);
}

// Rejection sampling inside the region, clear of walls and placed robots.
constexpr int kPlacementAttempts = 100000;

}  // namespace

Simulation::Simulation(std::shared_ptr<const PreparedScenario> scenario)
    : scenario_(std::move(scenario)),
      world_(scenario_->definition.world),
      metrics_(scenario_->definition.world.arena.outline.bounds(),
               scenario_->definition.outputs.interference_cell,
               scenario_->definition.outputs.interference_map,
               scenario_->definition.outputs.timeseries_every) {}

Result<std::unique_ptr<Simulation>> Simulation::create(
    std::shared_ptr<const PreparedScenario> scenario) {
  std::unique_ptr<Simulation> simulation(new Simulation(std::move(scenario)));
  if (auto placed = simulation->placeRobots(); !placed) return placed.errors();
  return simulation;
}

Result<bool> Simulation::placeRobots() {
  const auto& definition = scenario_->definition;
  RandomStream placement(streamSeed(definition.seed, Stream::placement, 0));
  const double control_step = definition.world.physics.control_step;
  for (const PreparedGroup& group : scenario_->groups) {
    const world::Polygon& region = group.definition->placement;
    const world::Box2 box = region.bounds();
    for (long k = 0; k < group.definition->count; ++k) {
      int attempt = 0;
      world::Vec2 at;
      do {
        if (++attempt > kPlacementAttempts)
          return Diagnostic{group.definition->placement_where,
                            "cannot place robot " + std::to_string(k + 1) + " of " +
                                std::to_string(group.definition->count) + " of group '" +
                                group.definition->name +
                                "': the region is too small, full, or outside the arena"};
        at = {placement.uniform(box.min.x(), box.max.x()), placement.uniform(box.min.y(), box.max.y())};
      } while (!region.contains(at) || !world_.isFree(at, group.body.radius));
      const double yaw = placement.uniform(-M_PI, M_PI);
      const auto index = static_cast<std::uint64_t>(robots_.size());
      const world::BodyId body = world_.addWheeledRobot(group.body, {at.x(), at.y(), yaw});
      Robot robot{body,
                  &group,
                  RandomStream(streamSeed(definition.seed, Stream::sensor_noise, index)),
                  RandomStream(streamSeed(definition.seed, Stream::controller, index)),
                  nullptr,
                  {},
                  {},
                  {},
                  {}};
      robots_.push_back(std::move(robot));
    }
  }
  // Controllers are made once robots_ no longer moves: they keep a pointer
  // to their robot's stream.
  for (Robot& robot : robots_) {
    const ControllerContext context{robot.body, control_step, &robot.controller_random};
    robot.controller =
        robot.group->controller->create(robot.group->definition->controller.params, context);
  }
  signals_.assign(robots_.size(), {});
  return true;
}

void Simulation::sense() {
  const double noise = scenario_->definition.sensor_noise;
  for (Robot& robot : robots_) {
    const world::Pose2 pose = robot.sensed_at = world_.pose(robot.body);
    auto& nearby = robot.buffers.nearby;
    nearby.clear();
    world_.bodiesNear({pose.x, pose.y}, robot.group->hardware->sensing_reach, robot.body, nearby);
    const world::Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
    const robots::SensingContext context{world_,  robot.body, pose,  heading, signals_,
                                         nearby,  robot.sensor_noise, noise};
    for (const auto& sensor : robot.group->hardware->sensors) sensor->read(context, robot.buffers);
  }
}

void Simulation::decide() {
  for (Robot& robot : robots_) {
    robot.controller->step(robot.buffers.view(signals_[robot.body].carrying_prey), robot.commands);
    robot.status = robot.controller->status();
  }
}

void Simulation::act() {
  for (Robot& robot : robots_) {
    robots::ActuationContext context{world_, robot.body, signals_[robot.body]};
    for (const auto& actuator : robot.group->hardware->actuators)
      actuator->apply(robot.commands, context);
  }
}

void Simulation::step() {
  sense();
  decide();
  act();
  const PreyEvents prey = handlePrey(world_, signals_, scenario_->definition.handover_distance);
  metrics_.countPreyEvents(prey.delivered, prey.passed);
  world_.step();
  ++steps_;
  metrics_.observe(*this);
}

}  // namespace swarmsim::simulation
