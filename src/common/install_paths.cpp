#include "common/install_paths.h"

#include <system_error>

namespace swarmsim {
namespace fs = std::filesystem;

namespace {

// PREFIX when the running program is PREFIX/<bindir>/NAME beside a
// PREFIX/<datadir>, else nothing.
std::optional<fs::path> installPrefix() {
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  fs::path prefix = program.parent_path();
  for (const auto& part : fs::path(SWARMSIM_INSTALL_BINDIR)) {
    if (part.empty()) continue;
    prefix = prefix.parent_path();
  }
  if (fs::is_directory(prefix / SWARMSIM_INSTALL_DATADIR / "models", error)) return prefix;
  return std::nullopt;
}

}  // namespace

const fs::path& dataDirectory() {
  static const fs::path directory = [] {
    if (const auto prefix = installPrefix()) return *prefix / SWARMSIM_INSTALL_DATADIR;
    return fs::path(SWARMSIM_SOURCE_DIR);
  }();
  return directory;
}

const std::optional<fs::path>& installedPluginDirectory() {
  static const std::optional<fs::path> directory = []() -> std::optional<fs::path> {
    if (const auto prefix = installPrefix()) return *prefix / SWARMSIM_INSTALL_PLUGINDIR;
    return std::nullopt;
  }();
  return directory;
}

}  // namespace swarmsim
