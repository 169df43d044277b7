#include "plugins/catalogue.h"

#include <cxxabi.h>
#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "common/files.h"
#include "common/fnv1a.h"
#include "common/install_paths.h"
#include "common/json.h"

namespace swarmsim::plugins {
namespace fs = std::filesystem;

namespace {

std::string version(std::uint32_t major, std::uint32_t minor, std::uint32_t patch) {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

// dlerror()'s text with the C++ names in it demangled: "undefined symbol:
// swarmsim::Foo::bar()" says more than its mangled name.
std::string readable(std::string message) {
  const std::string marker = "undefined symbol: ";
  const auto at = message.find(marker);
  if (at == std::string::npos) return message;
  const auto start = at + marker.size();
  const auto end = message.find_first_of(" ,", start);
  const std::string mangled = message.substr(start, end == std::string::npos ? end : end - start);
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(mangled.c_str(), nullptr, nullptr, &status), std::free);
  if (status == 0 && name) message.replace(start, mangled.size(), name.get());
  return message;
}

// Why a plugin built with `theirs` cannot share C++ objects with this
// program, or nothing when it can.
std::optional<std::string> misfit(const PluginStamp& theirs) {
  constexpr PluginStamp ours = thisBuildsStamp();
  const std::string built = version(theirs.major, theirs.minor, theirs.patch);
  const std::string mine = version(ours.major, ours.minor, ours.patch);
  if (theirs.major != ours.major || theirs.minor != ours.minor || theirs.patch > ours.patch)
    return "it was built against swarmsim " + built + "; this swarmsim is " + mine +
           ", which loads plugins built against " + version(ours.major, ours.minor, 0) +
           (ours.patch > 0 ? " to " + mine : "") + ": rebuild it against this swarmsim";
  if (theirs.standard_library != ours.standard_library)
    return std::string("it was built with ") +
           (theirs.standard_library == StandardLibrary::libcxx ? "libc++" : "another C++ library") +
           "; swarmsim uses libstdc++, and the two lay out std::string and std::vector "
           "differently: build it with libstdc++ (without -stdlib=libc++)";
  if (theirs.cxx11_abi != ours.cxx11_abi)
    return "it was built with _GLIBCXX_USE_CXX11_ABI=" + std::to_string(theirs.cxx11_abi) +
           " and swarmsim with " + std::to_string(ours.cxx11_abi) +
           ": std::string differs between the two; build it without that define";
  if (theirs.checked_containers != ours.checked_containers)
    return std::string("it was built ") + (theirs.checked_containers ? "with" : "without") +
           " _GLIBCXX_DEBUG and swarmsim " + (ours.checked_containers ? "with" : "without") +
           ": the standard containers differ between the two; build both alike";
  // Readings and Commands may grow in a later patch release, never shrink;
  // in the same release they are the same, unless the headers were edited.
  const bool same_release = theirs.patch == ours.patch;
  if (same_release ? theirs.readings_size != ours.readings_size || theirs.commands_size != ours.commands_size
                   : theirs.readings_size > ours.readings_size || theirs.commands_size > ours.commands_size)
    return "its Readings and Commands are " + std::to_string(theirs.readings_size) + " and " +
           std::to_string(theirs.commands_size) + " bytes, swarmsim " + mine + "'s " +
           std::to_string(ours.readings_size) + " and " + std::to_string(ours.commands_size) +
           ": it was built against other headers than swarmsim " + built + "'s";
  return std::nullopt;
}

// The library at `path`, or why it is not one.
Result<void*> open(const std::string& path, const SourceLocation& where) {
  std::ifstream file(path, std::ios::binary);
  char magic[4] = {};
  if (!file.read(magic, sizeof magic) || std::memcmp(magic, "\x7f" "ELF", 4) != 0)
    return Diagnostic{where, "plugin '" + path + "' is not a shared library (not an ELF file)"};
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    return Diagnostic{where, "plugin '" + path + "' cannot be loaded: " +
                                 readable(why ? why : "dlopen failed")};
  }
  return handle;
}

}  // namespace

Catalogue::Catalogue(const ControllerRegistry& controllers, const ObserverRegistry& observers)
    : controllers_(controllers), observers_(observers) {}

const LoadedPlugin* Catalogue::plugin(std::string_view origin) const {
  if (origin.empty()) return nullptr;
  for (const LoadedPlugin& p : plugins_)
    if (p.path == origin) return &p;
  return nullptr;
}

Result<const LoadedPlugin*> Catalogue::load(const std::string& path, const SourceLocation& where,
                                            bool for_every_scenario) {
  return load(path, where, for_every_scenario, false);
}

Result<const LoadedPlugin*> Catalogue::load(const std::string& given, const SourceLocation& where,
                                            bool for_every_scenario, bool in_folder) {
  if (refuse_loading_) return Diagnostic{where, "plugin '" + given + "' not loaded: this program loads no plugins"};
  std::error_code error;
  if (!fs::exists(given, error))
    return Diagnostic{where, "plugin '" + given + "' not found (looked for " +
                                 fs::absolute(given, error).lexically_normal().string() + ")"};
  if (fs::is_directory(given, error))
    return Diagnostic{where, "plugin '" + given + "' is a folder, not a shared library"};
  const std::string path = fs::canonical(given, error).string();
  if (error) return Diagnostic{where, "plugin '" + given + "' cannot be read: " + error.message()};
  for (LoadedPlugin& loaded : plugins_)
    if (loaded.path == path) {
      loaded.for_every_scenario = loaded.for_every_scenario || for_every_scenario;
      return &loaded;
    }
  const auto bytes = readFile(path);
  if (!bytes) return Diagnostic{where, "plugin '" + given + "' cannot be read"};
  auto handle = open(path, where);
  if (!handle) return handle.errors();
  const auto* stamp = static_cast<const PluginStamp*>(dlsym(*handle, kPluginStampSymbol));
  const auto registration =
      reinterpret_cast<void (*)(PluginRegistry&)>(dlsym(*handle, kPluginRegisterSymbol));
  const std::string named = "plugin '" + given + "' ";
  if (in_folder && !stamp) {  // not a plugin: maybe a library a plugin needs
    dlclose(*handle);
    return nullptr;
  }
  // A library refused from here on stays loaded: unloading code whose static
  // constructors ran is no safer than keeping it.
  if (!stamp || !registration)
    return Diagnostic{where, named + "has no swarmsim entry point (" +
                                 (stamp ? kPluginRegisterSymbol : kPluginStampSymbol) +
                                 "): a plugin registers its types in SWARMSIM_PLUGIN(registry) "
                                 "{...} from <swarmsim/control/plugin.h> (docs/sdk.md)"};
  if (stamp->magic != kPluginMagic || stamp->stamp_version < 1)
    return Diagnostic{where, named + "has a " + kPluginStampSymbol +
                                 " that is not a swarmsim plugin stamp"};
  if (const auto problem = misfit(*stamp))
    return Diagnostic{where, named + "cannot be used: " + *problem + " (it was compiled with " +
                                 (stamp->compiler ? stamp->compiler : "an unknown compiler") + ")"};
  PluginRegistry registered;
  try {
    registration(registered);
  } catch (const std::exception& e) {
    return Diagnostic{where, named + "failed to register its types: " + e.what()};
  } catch (...) {
    return Diagnostic{where, named + "failed to register its types: it threw a non-standard exception"};
  }
  if (auto merged = merge(path, registered, where); !merged) return merged.errors();
  LoadedPlugin& loaded = plugins_.emplace_back();
  loaded.path = path;
  loaded.hash = fnv1a(*bytes);
  loaded.built_against = version(stamp->major, stamp->minor, stamp->patch);
  loaded.for_every_scenario = for_every_scenario;
  for (const auto& type : registered.controllers.types()) loaded.controllers.push_back(type.name);
  for (const auto& type : registered.observers.types()) loaded.observers.push_back(type.name);
  return &loaded;
}

Result<bool> Catalogue::merge(const std::string& path, PluginRegistry& registered,
                              const SourceLocation& where) {
  Diagnostics clashes;
  const auto check = [&](const auto& ours, const auto& theirs, const char* kind) {
    const auto& types = theirs.types();
    for (std::size_t k = 0; k < types.size(); ++k) {
      const std::string& name = types[k].name;
      const auto twice = std::find_if(types.begin(), types.begin() + static_cast<long>(k),
                                      [&](const auto& t) { return t.name == name; });
      if (const auto problem = plainNameProblem(name)) {
        clashes.push_back({where, "plugin '" + path + "': its " + kind + " " + *problem});
      } else if (twice != types.begin() + static_cast<long>(k)) {
        clashes.push_back({where, "plugin '" + path + "' registers the " + kind + " '" + name + "' twice"});
      } else if (const auto* existing = ours.find(name)) {
        clashes.push_back({where, "plugin '" + path + "': its " + kind + " '" + name +
                                      "' clashes with " +
                                      (existing->origin.empty()
                                           ? std::string("swarmsim's own")
                                           : "the one of plugin '" + existing->origin + "'") +
                                      "; rename one of them"});
      }
    }
  };
  check(controllers_, registered.controllers, "controller");
  check(observers_, registered.observers, "observer");
  if (!clashes.empty()) return clashes;
  for (const auto& type : registered.controllers.types()) {
    auto copy = type;
    copy.origin = path;
    controllers_.insert(std::move(copy));
  }
  for (const auto& type : registered.observers.types()) {
    auto copy = type;
    copy.origin = path;
    observers_.insert(std::move(copy));
  }
  return true;
}

Result<bool> Catalogue::loadForEveryScenario(const std::vector<std::string>& paths) {
  Diagnostics errors;
  const auto collect = [&](const Result<const LoadedPlugin*>& loaded) {
    if (!loaded) errors.insert(errors.end(), loaded.errors().begin(), loaded.errors().end());
  };
  const auto loadFolder = [&](const fs::path& folder, const SourceLocation& where) {
    std::vector<fs::path> libraries;
    std::error_code error;
    for (auto entry = fs::directory_iterator(folder, error); !error && entry != fs::directory_iterator();
         entry.increment(error))
      if (entry->path().extension() == ".so") libraries.push_back(entry->path());
    if (error) errors.push_back({where, "cannot read the plugin folder " + folder.string() + ": " + error.message()});
    std::sort(libraries.begin(), libraries.end());
    for (const auto& library : libraries) collect(load(library.string(), where, true, true));
  };
  if (const char* env = std::getenv("SWARMSIM_PLUGIN_PATH")) {
    const std::string all = env;
    for (std::size_t start = 0; start <= all.size();) {
      const auto end = std::min(all.find(':', start), all.size());
      const std::string entry = all.substr(start, end - start);
      start = end + 1;
      if (entry.empty()) continue;
      const SourceLocation where{"SWARMSIM_PLUGIN_PATH", 0, 0, entry};
      std::error_code error;
      if (fs::is_directory(entry, error)) loadFolder(entry, where);
      else collect(load(entry, where, true, false));
    }
  }
  std::error_code error;
  if (const auto& installed = installedPluginDirectory(); installed && fs::is_directory(*installed, error))
    loadFolder(*installed, SourceLocation{installed->string(), 0, 0, {}});
  for (const auto& path : paths) collect(load(path, {"command line", 0, 0, "--plugin"}, true, false));
  if (!errors.empty()) return errors;
  return true;
}

std::optional<std::string> plainNameProblem(std::string_view name) {
  if (name.empty()) return std::string("has an empty name");
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
      return "'" + std::string(name) + "' is not a plain name (letters, digits, '_', '-' and '.' only)";
  return std::nullopt;
}

namespace {

std::optional<Catalogue>& process() {
  static std::optional<Catalogue> catalogue;
  return catalogue;
}

[[noreturn]] void misuse(const char* why) {
  std::fprintf(stderr, "swarmsim: %s\n", why);
  std::abort();
}

}  // namespace

void setProcessBuiltins(const ControllerRegistry& controllers, const ObserverRegistry& observers) {
  std::optional<Catalogue>& catalogue = process();
  if (catalogue) misuse("plugins::setProcessBuiltins() called twice");
  catalogue.emplace(controllers, observers);
}

Catalogue& processCatalogue() {
  std::optional<Catalogue>& catalogue = process();
  if (!catalogue)
    misuse("plugins::processCatalogue() used before the program gave it its built-in types "
           "(plugins::setProcessBuiltins(behaviours::builtinControllers()))");
  return *catalogue;
}

std::string describe(const LoadedPlugin& plugin) {
  return plugin.path + " (hash " + hexHash(plugin.hash) + ", built against swarmsim " +
         plugin.built_against + ")";
}

}  // namespace swarmsim::plugins
