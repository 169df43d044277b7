#pragma once
// Scenario parameters: defaults declared in the `parameters` block,
// overridden from the command line (--param name=value), substituted for
// every ${name} in the document's values.
#include <map>
#include <string>

#include "scenario/yaml_reader.h"

namespace swarmsim::scenario {

using ParameterValues = std::map<std::string, std::string>;

// The block's defaults with `overrides` applied; overriding an undeclared
// parameter is an error located on the command line.
ParameterValues readParameters(Reader& r, const Field& block, const ParameterValues& overrides);

// Replaces every ${name} in the values of `document`, except in its
// parameters block; an undefined name is an error at its scalar.
void substituteParameters(Reader& r, const Field& document, const ParameterValues& values);

}  // namespace swarmsim::scenario
