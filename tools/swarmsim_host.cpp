// swarmsim-host: `swarmsim host` without the simulator, for a robot's own
// computer (docs/sdk.md, "The host protocol").
#include <iostream>
#include <string>
#include <vector>

#include "behaviours/builtin_controllers.h"
#include "plugins/catalogue.h"
#include "trace/host.h"

int main(int argc, char** argv) {
  swarmsim::plugins::setProcessBuiltins(swarmsim::behaviours::builtinControllers());
  return swarmsim::trace::hostMain(std::vector<std::string>(argv + 1, argv + argc), std::cin, std::cout,
                                   std::cerr);
}
