#include "behaviours/switching_rule.h"

#include <cassert>
#include <cmath>

namespace swarmsim::behaviours {

DeterministicThreshold::DeterministicThreshold(long theta) : theta_(theta) { assert(theta >= 0); }

DeterministicThreshold DeterministicThreshold::drawn(long theta_max, RandomStream& random) {
  return DeterministicThreshold(static_cast<long>(random.uniformInt(0, theta_max)));
}

SigmoidThreshold::SigmoidThreshold(const SigmoidParams& params, RandomStream& random)
    : p_(params),
      random_(&random),
      average_{params.onset_steps, params.onset_steps},
      overall_(params.onset_steps) {
  assert(params.a > 0 && params.window >= 1 && params.onset_steps > 0);
}

double SigmoidThreshold::probability(double waited, double onset, double a, double c) {
  return 1 / (1 + std::exp(-((waited - onset) / a - c)));
}

double SigmoidThreshold::onset(int subtask) const {
  switch (p_.onset) {
    case Onset::fixed:
      return p_.onset_steps;
    case Onset::own_average:
      return overall_;
    case Onset::ratio: {
      const double current = average_[subtask], other = average_[1 - subtask];
      return current * std::pow(other / current, p_.ratio_exponent);
    }
  }
  return p_.onset_steps;
}

bool SigmoidThreshold::shouldSwitch(long waited, int subtask) {
  const double u = random_->uniform();
  const double onset_steps = onset(subtask);
  // Most waiting steps are far below the threshold: there a cheap upper
  // bound of p, from e^x >= 1 + x + x^2/2 + x^3/6 (x >= 0), decides without
  // exp, and decides exactly as p itself would.
  const double x = -((static_cast<double>(waited) - onset_steps) / p_.a - p_.c);
  if (x > 0.01 && u * (2 + x * (1 + x * (0.5 + x / 6))) >= 1) return false;
  return u < probability(static_cast<double>(waited), onset_steps, p_.a, p_.c);
}

void SigmoidThreshold::waitEnded(long waited, int subtask) {
  if (waited <= 0) return;  // a wait of no step says nothing, and averages must stay > 0
  const double weight = 1 / p_.window;
  average_[subtask] += weight * (static_cast<double>(waited) - average_[subtask]);
  overall_ += weight * (static_cast<double>(waited) - overall_);
}

void SigmoidThreshold::keepExperienceOf(const SigmoidThreshold& earlier) {
  average_[0] = earlier.average_[0];
  average_[1] = earlier.average_[1];
  overall_ = earlier.overall_;
}

}  // namespace swarmsim::behaviours
