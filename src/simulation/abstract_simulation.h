#pragma once
// Tier 2 of the sequential-task experiments (docs/tiers.md): harvesters and
// storers as agents without bodies. An agent travels along the arena's x
// axis at its controller's speeds, between the source's edge, the exchange
// zone and the nest's edge; in the exchange zone, offering harvesters and
// seeking storers pair up in the order they arrived and close the gap
// between them, and each waiting step asks the same SwitchingRule as the
// physics controller whether to switch. No interference: agents never meet
// except to pass prey. Travel is scheduled, not stepped, so thousands of
// agents run in well under a second an hour.
#include <memory>
#include <optional>
#include <queue>
#include <vector>

#include "behaviours/harvester_storer.h"
#include "simulation/swarm_run.h"

namespace swarmsim::simulation {

class AbstractSimulation final : public SwarmRun {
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

 private:
  enum class State { fetching, bringing, offering, seeking, delivering, returning };
  struct Agent {
    std::size_t group;
    RandomStream random;
    std::unique_ptr<behaviours::SwitchingRule> rule;
    State state = State::fetching;
    bool working = true;
    double x = 0;        // m along the arena
    long waited = 0;     // t_w, control steps
    long partner = -1;   // the agent it is meeting in the exchange zone
  };
  struct Arrival {
    long step;
    long agent;
    bool operator>(const Arrival& o) const { return step != o.step ? step > o.step : agent > o.agent; }
  };
  struct Lane {  // the stretch of x where the subtasks happen
    double source_edge, exchange_near, exchange_far, nest_edge;
  };

  AbstractSimulation(std::shared_ptr<const PreparedScenario> scenario, Lane lane);
  void addAgent(std::size_t group, const world::Polygon& region, RandomStream& placement);
  void travel(long agent, State state, double to);
  void arrive(long agent);
  void startWaiting(long agent, State state);
  void switchSubtask(long agent);
  void handOver(long harvester, long storer);
  void stopWaiting(long agent);
  void meet();
  void fire(const scenario::EventDefinition& event);
  void count(const Agent& agent, int sign);

  std::shared_ptr<const PreparedScenario> scenario_;
  Lane lane_;
  double dt_;
  std::vector<behaviours::HarvesterStorerParams> params_;  // per group, as events set them
  std::vector<double> contact_;  // per group: centre distance at which prey passes (m)
  std::vector<Agent> agents_;
  std::vector<long> waiting_;    // offering and seeking agents, in the order they arrived
  std::priority_queue<Arrival, std::vector<Arrival>, std::greater<>> arrivals_;
  RandomStream event_random_;
  std::size_t next_event_ = 0;
  long harvesters_ = 0, storers_ = 0, carrying_ = 0, working_ = 0;
  long steps_ = 0;
  Metrics metrics_;
  std::optional<Diagnostic> failure_;
};

}  // namespace swarmsim::simulation
