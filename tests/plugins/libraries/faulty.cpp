// Controllers that fail during a run: one throws, one crashes, one hangs.
#include <swarmsim/control/plugin.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace {

using namespace swarmsim;

struct FaultParams {
  long at_step = 5;  // the step it fails in (1 = the first; 0: when it is made)
  static ParamSchema<FaultParams> schema() {
    return ParamSchema<FaultParams>().integer("at_step", &FaultParams::at_step, "fails then; 0: when made",
                                              0, 100000);
  }
};

enum class Fault { throws, crashes, hangs };

template <Fault kFault>
class Faulty : public Controller {
 public:
  Faulty(const FaultParams& p, const ControllerContext&) : p_(p) {
    if (p_.at_step == 0) fail();
  }
  void step(const Readings&, Commands&) override {
    if (++steps_ >= p_.at_step) fail();
  }
  ControllerStatus status() const override { return {}; }

 private:
  void fail() {
    if constexpr (kFault == Fault::crashes) {
      volatile int* nowhere = nullptr;
      *nowhere = 1;
    } else if constexpr (kFault == Fault::hangs) {
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    } else {
      throw std::runtime_error("the test controller gives up");
    }
  }

  FaultParams p_;
  long steps_ = 0;
};

class ThrowingObserver : public Observer {
 public:
  ThrowingObserver(const FaultParams& p, const ObserverContext&) : p_(p) {}
  void observe(const RunView& run, std::span<double>) override {
    if (run.step >= p_.at_step) throw std::runtime_error("the test observer gives up");
  }
  std::vector<ObserverMetric> metrics() const override { return {}; }

 private:
  FaultParams p_;
};

}  // namespace

SWARMSIM_PLUGIN(registry) {
  registry.add<Faulty<Fault::throws>, FaultParams>("test_thrower", "throws (test plugin)", FaultParams::schema());
  registry.add<Faulty<Fault::crashes>, FaultParams>("test_crasher", "crashes (test plugin)", FaultParams::schema());
  registry.add<Faulty<Fault::hangs>, FaultParams>("test_hanger", "never returns (test plugin)", FaultParams::schema());
  registry.add<ThrowingObserver, FaultParams>("test_throwing_observer", "throws (test plugin)",
                                              FaultParams::schema());
}
