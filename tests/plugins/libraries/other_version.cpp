// A plugin built against another swarmsim API (the next minor version):
// its stamp written by hand as that version's headers would.
#include <swarmsim/control/plugin.h>

namespace {
constexpr swarmsim::PluginStamp nextMinorsStamp() {
  swarmsim::PluginStamp stamp = swarmsim::thisBuildsStamp();
  stamp.minor = swarmsim::kVersionMinor + 1;
  stamp.patch = 0;
  return stamp;
}
}  // namespace

extern "C" SWARMSIM_PLUGIN_EXPORT const swarmsim::PluginStamp swarmsim_plugin_stamp = nextMinorsStamp();
extern "C" SWARMSIM_PLUGIN_EXPORT void swarmsim_plugin_register(swarmsim::PluginRegistry&) {}
