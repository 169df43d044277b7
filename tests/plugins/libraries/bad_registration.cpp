// A plugin whose registration throws.
#include <swarmsim/control/plugin.h>

#include <stdexcept>

SWARMSIM_PLUGIN(registry) {
  (void)registry;
  throw std::runtime_error("no licence for this controller");
}
