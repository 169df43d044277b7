#pragma once
// Tier 2 of the sequential-task experiments (docs/tiers.md): harvesters and
// storers as agents without bodies. An agent travels along the arena's x
// axis at its controller's speeds, between the source's edge, the exchange
// zone and the nest's edge; in the exchange zone, offering harvesters and
// seeking storers pair up in the order they arrived and close the gap
// between them, and each waiting step asks the same SwitchingRule as the
// physics controller whether to switch. No interference: agents never meet
// except to pass prey. Travel is scheduled, not stepped; only waits are.
#include <memory>
#include <optional>
#include <vector>

#include "behaviours/harvester_storer.h"
#include "model/flow_model.h"
#include "simulation/swarm_run.h"

namespace swarmsim::model {

using simulation::EarlyEnd;
using simulation::Metrics;
using simulation::PreparedScenario;

class AbstractSimulation final : public simulation::SwarmRun {
 public:
  // Fails, pointing at `tier`, unless every group runs harvester_storer in an
  // arena with a source, an exchange zone and a nest in that order along x.
  static Result<std::unique_ptr<AbstractSimulation>> create(
      std::shared_ptr<const PreparedScenario> scenario);

  void step() override;
  long stepsDone() const override { return steps_; }
  const Metrics& metrics() const override { return metrics_; }
  const PreparedScenario& scenario() const override { return *scenario_; }
  long workingRobots() const override { return working_; }
  const std::optional<Diagnostic>& failure() const override { return failure_; }
  // Observers need bodies: a scenario with any is refused at this tier.
  const std::optional<EarlyEnd>& endedEarly() const override { return never_; }

 private:
  static inline const std::optional<EarlyEnd> never_;
  enum class State { fetching, bringing, offering, seeking, delivering, returning };
  struct Agent {
    std::size_t group;
    RandomStream random;
    std::unique_ptr<behaviours::SwitchingRule> rule;
    State state = State::fetching;
    bool working = true;
    double x = 0;  // m along the arena, where it is (travelling: where it is going)
  };
  // An agent waiting in the exchange zone; kept apart from Agent, in small
  // arrays walked every step, so that thousands of waits stay cheap.
  struct Waiter {
    long agent;
    long since;   // control step it began to wait: queue order
    long waited;  // t_w, control steps
    double x;     // m
  };
  struct Pair {  // a storer closing in on a harvester
    Waiter harvester, storer;
  };

  AbstractSimulation(std::shared_ptr<const PreparedScenario> scenario, Lane lane);
  void addAgent(std::size_t group, const world::Polygon& region, RandomStream& placement);
  void setState(Agent& agent, State state);
  void travel(long agent, State state, double to);
  void schedule(long step, long agent);
  void arrive(long agent);
  // One waiting step of the switching rule; true when the agent switched.
  bool waitAndMaybeSwitch(Waiter& waiter, int subtask);
  void switchSubtask(const Waiter& waiter, int subtask);
  void handOver(const Pair& pair);
  void requeue(const Waiter& waiter, std::vector<Waiter>& queue);
  void exchange();
  void fire(const scenario::EventDefinition& event);
  void count(const Agent& agent, int sign);

  std::shared_ptr<const PreparedScenario> scenario_;
  Lane lane_;
  double dt_;
  std::vector<behaviours::HarvesterStorerParams> params_;  // per group, as events set them
  std::vector<double> contact_;  // per group: centre distance at which prey passes (m)
  std::vector<Agent> agents_;
  // Unpaired offering harvesters and seeking storers, in the order they
  // arrived; and the pairs meeting.
  std::vector<Waiter> offering_, seeking_;
  std::vector<Pair> pairs_;
  // Per control step, the agents that arrive then, in the order they set
  // off: a ring indexed by step modulo its (power of two) size.
  std::vector<std::vector<long>> arrivals_;
  RandomStream event_random_;
  std::size_t next_event_ = 0;
  long harvesters_ = 0, storers_ = 0, carrying_ = 0, working_ = 0;
  long steps_ = 0;
  Metrics metrics_;
  std::optional<Diagnostic> failure_;
};

}  // namespace swarmsim::model
