#include "behaviours/switching_rule.h"

#include <cassert>

namespace swarmsim::behaviours {

DeterministicThreshold::DeterministicThreshold(long theta) : theta_(theta) { assert(theta >= 0); }

DeterministicThreshold DeterministicThreshold::drawn(long theta_max, RandomStream& random) {
  return DeterministicThreshold(static_cast<long>(random.uniformInt(0, theta_max)));
}

}  // namespace swarmsim::behaviours
