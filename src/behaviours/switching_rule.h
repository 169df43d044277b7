#pragma once
// Switching rules: when a robot that waits in the exchange zone gives up its
// subtask and takes the other one. One interface, so that any foraging
// controller can be given any rule (docs/controllers.md).
#include "control/random.h"

namespace swarmsim::behaviours {

class SwitchingRule {
 public:
  virtual ~SwitchingRule() = default;
  // Asked once per control step spent waiting; `waited` is t_w, the control
  // steps waited so far. True: switch subtask now.
  virtual bool shouldSwitch(long waited) = 0;
};

// Switches once t_w exceeds a fixed threshold theta (control steps). With
// theta = 0 a robot switches on its first waiting step: the non-partitioned
// strategy.
class DeterministicThreshold final : public SwitchingRule {
 public:
  explicit DeterministicThreshold(long theta);
  // theta drawn uniformly from {0, ..., theta_max}, one draw from `random`.
  static DeterministicThreshold drawn(long theta_max, RandomStream& random);

  bool shouldSwitch(long waited) override { return waited > theta_; }
  long theta() const { return theta_; }  // control steps

 private:
  long theta_;
};

}  // namespace swarmsim::behaviours
