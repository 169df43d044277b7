#pragma once
// A trace (swarmsim run --trace IDS FILE): what the chosen robots' controllers
// read and commanded at every control step, as JSON lines
// (docs/sdk.md, "Traces"), which the host program replays off the world.
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "simulation/run.h"
#include "simulation/simulation.h"

namespace swarmsim::simulation {

class DecisionTrace final : public DecisionRecorder, public RunObserver {
 public:
  // Opens `file` and writes its header; `robots` must be robots placed at
  // the start (an event's robots join later).
  static Result<std::unique_ptr<DecisionTrace>> create(Simulation& simulation, const std::string& file,
                                                       const std::vector<long>& robots);

  void decided(long robot, long step, const Readings& in, const Commands& out,
               const ControllerStatus& status) override;
  void reconfigured(long robot, long step, const std::vector<ParamEntry>& params) override;
  Result<bool> observe() override { return true; }
  Result<bool> finish() override;

 private:
  DecisionTrace(std::string file, double control_step) : file_(std::move(file)), control_step_(control_step) {}

  std::string file_;
  double control_step_;
  std::ofstream out_;
  // The parameters events gave each robot, in order, to go with its next line.
  std::map<long, std::vector<std::vector<ParamEntry>>> new_params_;
};

// "0,3,7" or "all" (the robots placed at the start, of `count`): the ids, or
// why not.
Result<std::vector<long>> tracedRobots(const std::string& text, long count);

}  // namespace swarmsim::simulation
