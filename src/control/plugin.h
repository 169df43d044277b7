#pragma once
// A plugin: a shared library that adds controllers and observers to
// swarmsim. It registers them in one function, written with this macro:
//
//   #include <swarmsim/control/plugin.h>
//   SWARMSIM_PLUGIN(registry) {
//     registry.add<MyController, MyParams>("my_forager", "what it does", MyParams::schema());
//     registry.add<MyObserver, MyObserverParams>("my_metric", "what it measures", ...);
//   }
//
// The macro exports the plugin's stamp (the swarmsim version and C++
// library it was built against), which swarmsim checks before it calls the
// registration (docs/sdk.md).
#include <cstdint>
#include <string>
#include <type_traits>

#include "controller.h"
#include "observer.h"
#include "registry.h"
#include "swarmsim/version.h"

namespace swarmsim {

// What a plugin registers into.
class PluginRegistry {
 public:
  // A controller (T derives from Controller) or an observer (from
  // Observer): T(const P&, const ControllerContext&) or
  // T(const P&, const ObserverContext&); see Registry::add.
  template <class T, class P>
  PluginRegistry& add(std::string name, std::string description, ParamSchema<P> schema) {
    static_assert(std::is_base_of_v<Controller, T> || std::is_base_of_v<Observer, T>,
                  "a plugin registers controllers (derived from swarmsim::Controller) and "
                  "observers (derived from swarmsim::Observer)");
    if constexpr (std::is_base_of_v<Controller, T>)
      controllers.add<T, P>(std::move(name), std::move(description), std::move(schema));
    else
      observers.add<T, P>(std::move(name), std::move(description), std::move(schema));
    return *this;
  }

  ControllerRegistry controllers;
  ObserverRegistry observers;
};

// What the library a plugin's code was compiled with must share with
// swarmsim for the two to exchange C++ objects.
enum class StandardLibrary : std::uint32_t { unknown = 0, libstdcxx = 1, libcxx = 2 };

// The plugin's stamp. Its layout never changes (swarmsim reads it before it
// knows what the plugin was built against): new fields only at the end,
// with a new stamp_version.
struct PluginStamp {
  std::uint32_t magic;          // kPluginMagic
  std::uint32_t stamp_version;  // 1
  std::uint32_t major, minor, patch;  // the swarmsim version it was built against
  std::uint32_t readings_size, commands_size;  // sizeof(Readings), sizeof(Commands) there
  StandardLibrary standard_library;
  std::uint32_t cxx11_abi;           // libstdc++'s _GLIBCXX_USE_CXX11_ABI (std::string's layout)
  std::uint32_t checked_containers;  // 1 when built with _GLIBCXX_DEBUG (other container layouts)
  const char* compiler;              // __VERSION__
};

inline constexpr std::uint32_t kPluginMagic = 0x5357524d;  // "SWRM"

// The stamp of the code that includes this header, as it is compiled.
inline constexpr PluginStamp thisBuildsStamp() {
  return PluginStamp{kPluginMagic,
                     1,
                     kVersionMajor,
                     kVersionMinor,
                     kVersionPatch,
                     sizeof(Readings),
                     sizeof(Commands),
#if defined(_LIBCPP_VERSION)
                     StandardLibrary::libcxx,
                     0,
#elif defined(__GLIBCXX__)
                     StandardLibrary::libstdcxx,
                     _GLIBCXX_USE_CXX11_ABI,
#else
                     StandardLibrary::unknown,
                     0,
#endif
#if defined(_GLIBCXX_DEBUG)
                     1,
#else
                     0,
#endif
                     __VERSION__};
}

// The C names swarmsim looks up in a plugin library.
inline constexpr const char* kPluginStampSymbol = "swarmsim_plugin_stamp";
inline constexpr const char* kPluginRegisterSymbol = "swarmsim_plugin_register";

}  // namespace swarmsim

#define SWARMSIM_PLUGIN_EXPORT __attribute__((visibility("default")))

#define SWARMSIM_PLUGIN(registry)                                                              \
  static void swarmsimRegisterPlugin(::swarmsim::PluginRegistry&);                             \
  extern "C" SWARMSIM_PLUGIN_EXPORT const ::swarmsim::PluginStamp swarmsim_plugin_stamp =      \
      ::swarmsim::thisBuildsStamp();                                                           \
  extern "C" SWARMSIM_PLUGIN_EXPORT void swarmsim_plugin_register(                             \
      ::swarmsim::PluginRegistry& into) {                                                      \
    swarmsimRegisterPlugin(into);                                                              \
  }                                                                                            \
  static void swarmsimRegisterPlugin(::swarmsim::PluginRegistry& registry)
