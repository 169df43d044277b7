#pragma once
// Switching rules: when a robot that waits in the exchange zone gives up its
// subtask and takes the other one. One interface, so that any sequential-task
// controller can be given any rule (docs/controllers.md). Subtasks are 0
// (the first of the sequence, e.g. harvest) and 1 (the second, e.g. store).
#include <vector>

#include "control/random.h"

namespace swarmsim::behaviours {

class SwitchingRule {
 public:
  virtual ~SwitchingRule() = default;
  // Asked once per control step spent waiting in `subtask`; `waited` is t_w,
  // the control steps waited so far. True: switch subtask now.
  virtual bool shouldSwitch(long waited, int subtask) = 0;
  // A wait of `waited` steps in `subtask` ended, by a hand-over or a switch:
  // what rules that learn from experience learn from.
  virtual void waitEnded(long /*waited*/, int /*subtask*/) {}
  // Every control step, waiting or not: the robot spent `dt` seconds in
  // `subtask`. For rules that change with the work done (ReinforcedThreshold).
  virtual void tick(int /*subtask*/, double /*dt*/) {}
  // The robot completed one unit of `subtask`: harvest, prey passed on or
  // delivered itself; store, prey dropped at the nest.
  virtual void unitDone(int /*subtask*/) {}
};

// Switches once t_w exceeds a fixed threshold theta (control steps). With
// theta = 0 a robot switches on its first waiting step: the non-partitioned
// strategy.
class DeterministicThreshold final : public SwitchingRule {
 public:
  explicit DeterministicThreshold(long theta);
  // theta drawn uniformly from {0, ..., theta_max}, one draw from `random`.
  static DeterministicThreshold drawn(long theta_max, RandomStream& random);

  bool shouldSwitch(long waited, int) override { return waited > theta_; }
  long theta() const { return theta_; }  // control steps

 private:
  long theta_;
};

// Where the sigmoid's onset t_s comes from.
enum class Onset {
  fixed,        // a constant (SigmoidParams::onset_steps)
  own_average,  // the running average of the robot's own waits, in both subtasks
  ratio,        // avg(t_w) in the current subtask times r^k, r = avg(t_w') / avg(t_w)
};

struct SigmoidParams {
  double a = 10;             // control steps: the steepness (larger: gentler)
  double c = 5;              // calibration offset: p = 1/2 at t_w = t_s + a c
  Onset onset = Onset::own_average;
  double onset_steps = 100;  // control steps: the fixed onset, and every average's start
  double window = 10;        // waits: running averages weigh the latest wait 1 / window
  double ratio_exponent = 1;  // k of the ratio rule; k = 1 gives t_s = avg(t_w')
};

// The probabilistic sigmoid threshold of E2: each waiting step, switch with
// p(t_w) = 1 / (1 + exp(-((t_w - t_s) / a - c))).
class SigmoidThreshold final : public SwitchingRule {
 public:
  SigmoidThreshold(const SigmoidParams& params, RandomStream& random);

  static double probability(double waited, double onset, double a, double c);
  // t_s for a robot now waiting in `subtask`.
  double onset(int subtask) const;

  bool shouldSwitch(long waited, int subtask) override;
  void waitEnded(long waited, int subtask) override;
  // Takes over the average waits `earlier` learnt (new parameters, same robot).
  void keepExperienceOf(const SigmoidThreshold& earlier);

 private:
  SigmoidParams p_;
  RandomStream* random_;
  double average_[2];  // running average wait per subtask
  double overall_;     // running average wait, both subtasks
};

// The clock of learning and forgetting.
enum class Learning {
  time,     // per second: xi for the task performed, phi for the other (the spec's rule)
  success,  // per unit completed: xi_success for its task, phi_success for the other,
            // so that time spent slowly (stuck on rough ground) teaches nothing
};

struct ReinforcedParams {
  double xi = 0.01;    // 1/s: learning, theta of the task performed falls by xi dt
  double phi = 0.005;  // 1/s: forgetting, theta of the task not performed rises by phi dt
  Learning learning = Learning::time;
  double xi_success = 0.2;     // Learning::success: fall of theta per unit of its task completed
  double phi_success = 0.2;    // Learning::success: rise of theta per unit of the other completed
  double theta_initial = 1;    // every threshold starts here...
  double theta_spread = 0;     // ...or drawn from theta_initial +- theta_spread
  double theta_min = 0.1;      // thresholds clamp to [theta_min, theta_max]
  double theta_max = 10;
  double response_steps = 25;  // control steps: switch hazard T(s) / response_steps per step
  double onset_steps = 100;    // control steps: where both average waits start
  double window = 10;          // waits: averages weigh the latest wait 1 / window
};

// The reinforced response threshold of E4. A robot waiting in one subtask
// takes up the other with response T(s) = s^2 / (s^2 + theta^2), stimulus
// s = t_w / avg(t_w'): its current wait over the average wait it met in the
// other subtask. Each waiting step it switches with probability
// 1 - exp(-T(s) / response_steps). Thresholds learn and forget every step,
// or with Learning::success every unit of work completed.
class ReinforcedThreshold final : public SwitchingRule {
 public:
  ReinforcedThreshold(const ReinforcedParams& params, RandomStream& random);

  static double response(double stimulus, double theta);  // T(s)
  // s of the other subtask, for a robot that has waited `waited` steps in `subtask`.
  double stimulus(long waited, int subtask) const;
  double switchProbability(long waited, int subtask) const;  // per waiting step

  bool shouldSwitch(long waited, int subtask) override;
  void waitEnded(long waited, int subtask) override;
  void tick(int subtask, double dt) override;
  void unitDone(int subtask) override;
  // Takes over the thresholds and average waits `earlier` learnt (new
  // parameters, same robot); thresholds clamp to the new bounds.
  void keepExperienceOf(const ReinforcedThreshold& earlier);

  // For recording only: theta of subtask 0 and 1.
  std::vector<double> thresholds() const { return {theta_[0], theta_[1]}; }
  double averageWait(int subtask) const { return average_[subtask]; }  // control steps

 private:
  void change(int subtask, double by);

  ReinforcedParams p_;
  RandomStream* random_;
  double theta_[2];
  double average_[2];  // running average wait per subtask
};

}  // namespace swarmsim::behaviours
