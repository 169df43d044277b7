#pragma once
// One run of a scenario. Each control step spells out the data flow:
//   sense   - every robot's sensors read the world (and last step's signals)
//   decide  - every controller turns its readings into commands
//   act     - actuators apply the buffered commands (wheels, LEDs, messages)
//   prey    - pick-ups at sources, drops at nests, hand-overs
//   physics - the world advances one control step
//   observe - metrics see a read-only view
// Because commands are buffered and each robot has its own random streams,
// the order in which robots are processed never changes the result.
#include <memory>
#include <vector>

#include "common/result.h"
#include "control/controller.h"
#include "robots/device.h"
#include "simulation/metrics.h"
#include "simulation/prepared_scenario.h"
#include "world/world.h"

namespace swarmsim::simulation {

struct Robot {
  world::BodyId body;
  const PreparedGroup* group;
  RandomStream sensor_noise;
  RandomStream controller_random;
  std::unique_ptr<Controller> controller;
  robots::ReadingBuffers buffers;
  world::Pose2 sensed_at;  // where this step's readings were taken
  Commands commands;
  ControllerStatus status;
};

class Simulation {
 public:
  // Builds the world and places every robot; fails when a group's robots do
  // not fit in its placement region.
  static Result<std::unique_ptr<Simulation>> create(std::shared_ptr<const PreparedScenario> scenario);

  void step();
  long stepsDone() const { return steps_; }
  bool finished() const { return steps_ >= scenario_->definition.control_steps; }

  const world::World& world() const { return world_; }
  const std::vector<Robot>& robots() const { return robots_; }
  const std::vector<robots::Signals>& signals() const { return signals_; }
  const Metrics& metrics() const { return metrics_; }
  const PreparedScenario& scenario() const { return *scenario_; }

 private:
  explicit Simulation(std::shared_ptr<const PreparedScenario> scenario);
  Result<bool> placeRobots();
  void sense();
  void decide();
  void act();

  std::shared_ptr<const PreparedScenario> scenario_;
  world::World world_;
  std::vector<Robot> robots_;
  std::vector<robots::Signals> signals_;  // indexed by BodyId == robot index
  Metrics metrics_;
  long steps_ = 0;
};

}  // namespace swarmsim::simulation
