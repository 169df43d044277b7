#include "scenario/scenario.h"

namespace swarmsim::scenario {

long ScenarioDefinition::robotCount() const {
  long total = 0;
  for (const auto& group : groups) total += group.count;
  return total;
}

long ScenarioDefinition::robotCapacity() const {
  long total = robotCount();
  for (const auto& event : events)
    if (event.action == EventDefinition::Action::add) total += event.count;
  return total;
}

}  // namespace swarmsim::scenario
