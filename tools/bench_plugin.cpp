// swarmsim_bench's plugin (docs/benchmarks.md, "Plugins"): harvester_storer
// compiled into a plugin library from the same sources, as a user's
// controller would be, to time it against the one built into swarmsim; and
// an observer that reads every robot's pose each step, to time observing.
#include <swarmsim/control/plugin.h>

#include <cmath>

#include "behaviours/harvester_storer.h"

namespace {

using namespace swarmsim;

// The robots' mean position and heading, each step.
class PoseReader final : public Observer {
 public:
  struct Params {};
  PoseReader(const Params&, const ObserverContext&) {}
  std::vector<std::string> columns() const override { return {"mean_x", "mean_y"}; }
  void observe(const RunView& run, std::span<double> row) override {
    double x = 0, y = 0, heading = 0;
    long working = 0;
    for (const RobotView& robot : run.robots) {
      if (robot.presence != RobotPresence::working) continue;
      x += robot.x, y += robot.y, heading += std::cos(robot.yaw);
      ++working;
    }
    const double n = working > 0 ? static_cast<double>(working) : 1;
    row[0] = x / n;
    row[1] = y / n;
    alignment_ += heading / n;
    ++steps_;
  }
  std::vector<ObserverMetric> metrics() const override {
    return {{"mean_heading_cosine", alignment_ / static_cast<double>(steps_)}};
  }

 private:
  double alignment_ = 0;
  long steps_ = 0;
};

}  // namespace

SWARMSIM_PLUGIN(registry) {
  using behaviours::HarvesterStorer, behaviours::HarvesterStorerParams;
  registry.add<HarvesterStorer, HarvesterStorerParams>(
      "plugin_harvester_storer", "harvester_storer built as a plugin (swarmsim_bench)",
      HarvesterStorerParams::schema());
  registry.add<PoseReader, PoseReader::Params>("bench_pose_reader",
                                               "reads every robot's pose each step (swarmsim_bench)",
                                               ParamSchema<PoseReader::Params>());
}
