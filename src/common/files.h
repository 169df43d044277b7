#pragma once
// Whole small files (indexes, manifests, metrics) read at once.
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace swarmsim {

// The file's bytes, or nothing when it cannot be opened.
inline std::optional<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace swarmsim
