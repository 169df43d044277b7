#include "scenario/scenario.h"

namespace swarmsim::scenario {

long ScenarioDefinition::robotCount() const {
  long total = 0;
  for (const auto& group : groups) total += group.count;
  return total;
}

}  // namespace swarmsim::scenario
