// A plugin that registers nothing; built with flags that change the C++
// library's layouts, to be refused for them.
#include <swarmsim/control/plugin.h>

SWARMSIM_PLUGIN(registry) { (void)registry; }
