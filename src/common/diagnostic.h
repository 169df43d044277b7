#pragma once
// Errors in user input (scenario YAML, URDF models, command lines) carry the
// exact place: file, line, column and key path. Our own bugs are asserts.
#include <string>
#include <vector>

namespace swarmsim {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based; 0 = unknown
  std::string key_path;  // e.g. "robots[0].controller.params.theta_max"
};

struct Diagnostic {
  SourceLocation where;
  std::string message;
  // "file:line:column: key.path: message"
  std::string format() const;
};

using Diagnostics = std::vector<Diagnostic>;

// An error about a whole file or folder (no line).
inline Diagnostic fileError(std::string file, std::string message) {
  return Diagnostic{SourceLocation{std::move(file), 0, 0, {}}, std::move(message)};
}

std::string formatAll(const Diagnostics& diagnostics);  // one per line

}  // namespace swarmsim
