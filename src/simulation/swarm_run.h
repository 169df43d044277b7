#pragma once
// One run of a scenario at the tier of detail it asks for (docs/tiers.md):
// the physics Simulation or the AbstractSimulation (model/tiers.h builds
// the one a scenario asks for). The step loop, the result files and the
// sweeps see only this.
#include <memory>
#include <optional>
#include <string>

#include "common/result.h"
#include "control/registry.h"
#include "simulation/metrics.h"
#include "simulation/prepared_scenario.h"

namespace swarmsim::simulation {

// An observer ended the run before its last control step.
struct EarlyEnd {
  std::string observer;  // its name in the scenario
  std::string reason;
  long step = 0;  // control steps done
};

class SwarmRun {
 public:
  virtual ~SwarmRun() = default;
  virtual void step() = 0;
  virtual long stepsDone() const = 0;
  virtual const Metrics& metrics() const = 0;
  virtual const PreparedScenario& scenario() const = 0;
  // Robots neither removed nor disabled.
  virtual long workingRobots() const = 0;
  // Why the run cannot go on (an event's robots did not fit), once it cannot.
  virtual const std::optional<Diagnostic>& failure() const = 0;
  // Why an observer ended the run, once one has.
  virtual const std::optional<EarlyEnd>& endedEarly() const = 0;

  // At the end, ended early, or unable to go on.
  bool finished() const {
    return stepsDone() >= scenario().definition.control_steps || failure().has_value() ||
           endedEarly().has_value();
  }
  double time() const { return stepsDone() * scenario().definition.world.physics.control_step; }
};


}  // namespace swarmsim::simulation
