// swarmsim-host: `swarmsim host` without the simulator, for a robot's own
// computer (docs/sdk.md, "The host protocol").
#include <iostream>
#include <string>
#include <vector>

#include "trace/host.h"

int main(int argc, char** argv) {
  return swarmsim::trace::hostMain(std::vector<std::string>(argv + 1, argv + argc), std::cin, std::cout,
                                   std::cerr);
}
