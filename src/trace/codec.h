#pragma once
// Readings, commands and statuses as JSON, field by field from the control
// API's own field lists (control/fields.h): what traces hold and what the
// host program reads and writes (docs/sdk.md, "The host protocol").
//
// Numbers are written so that they read back as the same double (%.17g);
// the non-finite ones as the strings "inf", "-inf" and "nan". Colours are
// [r, g, b], range-and-bearing messages 20 hex digits, enumerations their
// names. A reading the robot does not have (an empty list, an unset
// optional, no prey) is left out.
#include <string>

#include "common/diagnostic.h"
#include "common/json.h"
#include "control/controller.h"
#include "control/readings.h"

namespace swarmsim::trace {

std::string readingsJson(const Readings& readings);
std::string commandsJson(const Commands& commands);
std::string statusJson(const ControllerStatus& status);

// Reads `json`, an object of readings as readingsJson writes them, into
// `store` (left out: none of that reading); `prey_type` holds the text
// store.prey_type views. Each error is located at `where` with the key path
// of the value below it (e.g. "readings.proximity[3].value").
Diagnostics readReadings(const Json& json, const SourceLocation& where, ReadingStore& store,
                         std::string& prey_type);

}  // namespace swarmsim::trace
