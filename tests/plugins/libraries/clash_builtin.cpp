// A plugin whose controller takes a built-in controller's name.
#include <swarmsim/control/plugin.h>

namespace {
struct NoParams {};
class Idle : public swarmsim::Controller {
 public:
  Idle(const NoParams&, const swarmsim::ControllerContext&) {}
  void step(const swarmsim::Readings&, swarmsim::Commands&) override {}
  swarmsim::ControllerStatus status() const override { return {}; }
};
}  // namespace

SWARMSIM_PLUGIN(registry) {
  registry.add<Idle, NoParams>(CONTROLLER_NAME, "clashes (test plugin)", swarmsim::ParamSchema<NoParams>());
}
