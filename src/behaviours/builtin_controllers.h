#pragma once
#include "control/registry.h"

namespace swarmsim::behaviours {

// Every controller shipped with swarmsim, registered by name.
const ControllerRegistry& builtinControllers();

}  // namespace swarmsim::behaviours
