#pragma once
// Where swarmsim's own files are. An installed program finds them relative
// to its own prefix (PREFIX/bin/swarmsim: PREFIX/share/swarmsim, and
// plugins in PREFIX/lib/swarmsim/plugins), so that it needs no source
// tree; a program run from the build tree finds them in the source tree.
#include <filesystem>
#include <optional>

namespace swarmsim {

// The folder holding models/urdf, scenarios and tools (the report script).
const std::filesystem::path& dataDirectory();
// The installed prefix's plugin folder, when the program runs installed.
const std::optional<std::filesystem::path>& installedPluginDirectory();

}  // namespace swarmsim
