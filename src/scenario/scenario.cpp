#include "scenario/scenario.h"

namespace swarmsim::scenario {

long ScenarioDefinition::robotCount() const {
  long total = 0;
  for (const auto& group : groups) total += group.count;
  return total;
}

long ScenarioDefinition::robotCapacity() const {
  long total = robotCount();
  for (const auto& event : events) total += event.robotsAdded();
  return total;
}

long EventDefinition::robotsAdded() const {
  const auto* add = std::get_if<AddAction>(&action);
  return add ? add->count : 0;
}

}  // namespace swarmsim::scenario
