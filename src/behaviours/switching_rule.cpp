#include "behaviours/switching_rule.h"

#include <algorithm>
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

ReinforcedThreshold::ReinforcedThreshold(const ReinforcedParams& params, RandomStream& random)
    : p_(params), random_(&random), average_{params.onset_steps, params.onset_steps} {
  assert(params.theta_min <= params.theta_max && params.response_steps > 0);
  assert(params.window >= 1 && params.onset_steps > 0);
  const double lo = p_.theta_initial - p_.theta_spread, hi = p_.theta_initial + p_.theta_spread;
  for (double& theta : theta_)
    theta = std::clamp(p_.theta_spread > 0 ? random.uniform(lo, hi) : p_.theta_initial,
                       p_.theta_min, p_.theta_max);
}

double ReinforcedThreshold::response(double stimulus, double theta) {
  if (stimulus <= 0) return 0;  // also keeps 0 / 0 out at theta = 0
  return stimulus * stimulus / (stimulus * stimulus + theta * theta);
}

double ReinforcedThreshold::stimulus(long waited, int subtask) const {
  return static_cast<double>(waited) / average_[1 - subtask];
}

// T is read as a hazard of T / response_steps per step, so that the chance of
// switching within a given time does not depend on the control step's length.
double ReinforcedThreshold::switchProbability(long waited, int subtask) const {
  const double t = response(stimulus(waited, subtask), theta_[1 - subtask]);
  return -std::expm1(-t / p_.response_steps);
}

bool ReinforcedThreshold::shouldSwitch(long waited, int subtask) {
  const double u = random_->uniform();
  return u < switchProbability(waited, subtask);
}

void ReinforcedThreshold::waitEnded(long waited, int subtask) {
  if (waited <= 0) return;  // a wait of no step says nothing, and averages must stay > 0
  average_[subtask] += (static_cast<double>(waited) - average_[subtask]) / p_.window;
}

void ReinforcedThreshold::tick(int subtask, double dt) {
  if (p_.learning != Learning::time) return;
  change(subtask, -p_.xi * dt);
  change(1 - subtask, p_.phi * dt);
}

// Forgetting counts units too: were it to count seconds, a robot slowed
// down in a subtask would grow ever more attached to it, since every second
// there raises the other subtask's threshold.
void ReinforcedThreshold::unitDone(int subtask) {
  if (p_.learning != Learning::success) return;
  change(subtask, -p_.xi_success);
  change(1 - subtask, p_.phi_success);
}

void ReinforcedThreshold::keepExperienceOf(const ReinforcedThreshold& earlier) {
  for (int k = 0; k < 2; ++k) {
    theta_[k] = std::clamp(earlier.theta_[k], p_.theta_min, p_.theta_max);
    average_[k] = earlier.average_[k];
  }
}

void ReinforcedThreshold::change(int subtask, double by) {
  theta_[subtask] = std::clamp(theta_[subtask] + by, p_.theta_min, p_.theta_max);
}

}  // namespace swarmsim::behaviours
