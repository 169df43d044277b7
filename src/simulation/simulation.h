#pragma once
// One run of a scenario at the physics tier. Each control step spells out
// the data flow:
//   events  - the scenario's events due now (robots leave, break, join)
//   sense   - every robot's sensors read the world (and last step's signals)
//   decide  - every controller turns its readings into commands
//   act     - actuators apply the buffered commands (wheels, LEDs, messages)
//   prey    - pick-ups at sources, drops at nests, hand-overs
//   physics - the world advances one control step
//   watch   - a body that left the world ends the run with an error
//   observe - metrics see a read-only view
// Because commands are buffered and each robot has its own random streams,
// the order in which robots are processed never changes the result.
#include <memory>
#include <optional>
#include <vector>

#include "common/result.h"
#include "control/controller.h"
#include "control/observer.h"
#include "robots/device.h"
#include "simulation/metrics.h"
#include "simulation/prepared_scenario.h"
#include "simulation/swarm_run.h"
#include "world/world.h"

namespace swarmsim::simulation {

// Robots that events removed or disabled keep their place (and id).
enum class Presence {
  working,
  disabled,  // stands where it broke down, an obstacle, still holding its prey
  removed,   // out of the world; its prey is lost
};

// What fault events broke in a robot (scenario::FaultDefinition).
struct RobotFaults {
  struct Sensor {
    scenario::FaultDefinition::Mode mode;
    double noise;           // noisy
    bool silenced = false;  // silent: its readings were blanked
  };
  // Per sensor of its hardware, in order: how it fails, if it does.
  std::vector<std::optional<Sensor>> sensors;
  double wheel_strength = 1;  // the share of the commanded wheel speeds its motors give
  bool gripper_jammed = false;
  bool inActuation() const { return wheel_strength < 1 || gripper_jammed; }
};

struct Robot {
  world::BodyId body;
  const PreparedGroup* group;
  Presence presence = Presence::working;
  RandomStream sensor_noise;
  RandomStream controller_random;
  std::unique_ptr<Controller> controller;
  robots::ReadingBuffers buffers;
  world::Pose2 sensed_at;  // where this step's readings were taken
  Commands commands;
  ControllerStatus status;
  RobotFaults faults;
  std::string label;  // "the controller 'x' of robot 3 (group 'g')", for errors
};

// An observer of the run and where its columns go in the timeseries.
struct ObserverSlot {
  const PreparedObserver* prepared;
  std::unique_ptr<Observer> instance;
  std::size_t first_column = 0, columns = 0;
  std::string label;  // "the observer 'clusters' (type ...)", for errors
};

// Sees every decision of the robots it is given (swarmsim run --trace):
// what each controller read and what it commanded.
class DecisionRecorder {
 public:
  virtual ~DecisionRecorder() = default;
  virtual void decided(long robot, long step, const Readings& in, const Commands& out,
                       const ControllerStatus& status) = 0;
  // An event gave the robot's controller new parameters before `step`.
  virtual void reconfigured(long robot, long step, const std::vector<ParamEntry>& params) = 0;
};

class Simulation final : public SwarmRun {
 public:
  // Builds the world and places every robot; fails when a group's robots do
  // not fit in its placement region.
  static Result<std::unique_ptr<Simulation>> create(std::shared_ptr<const PreparedScenario> scenario);

  void step() override;
  long stepsDone() const override { return steps_; }
  const Metrics& metrics() const override { return metrics_; }
  const PreparedScenario& scenario() const override { return *scenario_; }
  long workingRobots() const override;
  const std::optional<Diagnostic>& failure() const override { return failure_; }
  const std::optional<EarlyEnd>& endedEarly() const override { return ended_early_; }

  const world::World& world() const { return world_; }
  // Indexed by robot id == BodyId, removed ones included.
  const std::vector<Robot>& robots() const { return robots_; }
  const std::vector<robots::Signals>& signals() const { return signals_; }
  // From now on `recorder` sees the decisions of the robots in `robots`.
  void recordDecisions(DecisionRecorder* recorder, const std::vector<long>& robots);

 private:
  explicit Simulation(std::shared_ptr<const PreparedScenario> scenario);
  // Robot k of the `count` a group or an event places, for errors.
  struct Placing {
    SourceLocation where;
    long k, count;
  };
  // One robot of `group` at a free random spot of `region`.
  Result<bool> addRobot(const PreparedGroup& group, const world::Polygon& region,
                        const Placing& placing, RandomStream& placement);
  void fireEvents();
  void fire(const scenario::EventDefinition& event);
  // `robot` leaves the world: a remove event's, or one the watchdog lost.
  void removeRobot(Robot& robot, RobotFate fate);
  void sense();
  void decide();
  void act();
  void watch();
  // A fault event strikes `robot`: from now on its controller sees or can
  // do less (docs/scenario.md, "Faults").
  void breakPart(Robot& robot, const scenario::FaultDefinition& fault);
  void observe();
  void observeObjects();
  // Whether loose object k, at `at`, lies stored: at rest in a nest zone.
  bool storedAt(std::size_t k, const world::Vec3& at) const;
  // The observers' part of observe(): the run's view, each observer, an
  // early end; at the end, their metrics.
  Result<bool> makeObservers();
  void runObservers();
  void updateView();
  // "at 1.2 s simulated (control step 7)": where a controller is now;
  // "after control step 6 (1.2 s simulated)": where an observer is.
  std::string duringStep() const;
  std::string afterStep() const;
  // A controller or an observer failed: the run fails, saying what, when
  // and why.
  void fail(const std::string& what, const std::string& when, const std::string& why);

  std::shared_ptr<const PreparedScenario> scenario_;
  world::World world_;
  std::vector<Robot> robots_;
  std::vector<robots::Signals> signals_;  // indexed by BodyId == robot index
  std::vector<std::vector<ParamEntry>> group_params_;  // per group, as events set them
  RandomStream event_random_;  // draws of robots to remove or disable
  std::size_t next_event_ = 0;
  Metrics metrics_;
  std::vector<std::size_t> objects_;  // the loose objects' indices in the world's obstacles
  long steps_ = 0;
  std::optional<Diagnostic> failure_;
  std::vector<ObserverSlot> observers_;
  // What observers see, rebuilt in place each step (only with observers).
  std::vector<RobotView> robot_views_;
  std::vector<ObjectView> object_views_;
  std::vector<std::vector<Point2>> zone_outlines_;
  std::vector<ZoneView> zone_views_;
  std::optional<EarlyEnd> ended_early_;
  bool observed_start_ = false;
  DecisionRecorder* recorder_ = nullptr;
  std::vector<bool> recorded_;  // by robot id
};

}  // namespace swarmsim::simulation
