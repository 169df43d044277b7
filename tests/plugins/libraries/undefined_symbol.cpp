// A plugin that calls a function no library defines: it cannot be loaded.
#include <swarmsim/control/plugin.h>

namespace swarmsim::missing {
void helperThatIsNowhere(int);
}

SWARMSIM_PLUGIN(registry) {
  (void)registry;
  swarmsim::missing::helperThatIsNowhere(1);
}
