#pragma once
// The scenario's `events` (docs/scenario.md, "Events"): one entry per action
// in event_reader.cpp's table, each with its key, the further keys it takes
// and its reader.
#include "control/registry.h"
#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace swarmsim::scenario {

// Reads list f into s.events, in the order they fire; needs s's groups,
// control step and length. A set event's parameters are checked by the
// group's controller type in `controllers`.
void readEvents(Reader& r, const Field& f, const ControllerRegistry& controllers, ScenarioDefinition& s);

// Actions on bodies (BodyAction) need tier: physics.
void checkEventsForTier(Reader& r, const ScenarioDefinition& s);

}  // namespace swarmsim::scenario
