#pragma once
// Strict, located reading of a yaml-cpp node tree. Every value is reached
// through a Field that knows its key path and its place in the file, and
// every problem becomes a Diagnostic instead of an exception or a default.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/diagnostic.h"
#include "control/params.h"

namespace swarmsim::scenario {

using Keys = std::vector<std::string_view>;

// One value in the document; absent when its key is missing.
struct Field {
  YAML::Node node;   // undefined when absent
  std::string path;  // e.g. "robots[0].count"
  YAML::Mark mark;   // of the value; of the enclosing mapping when absent

  bool present() const { return node.IsDefined(); }
  // The value of `key` in this mapping (the first one when repeated).
  Field operator[](std::string_view key) const;
  // The items of this sequence.
  std::vector<Field> items() const;
  // The key and value of each pair of this mapping, in document order.
  std::vector<std::pair<Field, Field>> entries() const;
};

// An allowed interval for a number: [min, max], or (min, max] when open_min.
struct Range {
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  double min = -kInfinity;
  double max = kInfinity;
  bool open_min = false;

  Range() = default;
  Range(double min, double max, bool open_min = false)
      : min(min), max(max), open_min(open_min) {}
  static Range atLeast(double min) { return {min, kInfinity}; }
  static Range positive(double max = kInfinity) { return {0, max, true}; }
  bool contains(double v) const { return (open_min ? v > min : v >= min) && v <= max; }
  std::string text() const;  // e.g. "in (0, 10]" or ">= 1"
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  Field root(const YAML::Node& document) const { return {document, "", document.Mark()}; }
  SourceLocation where(const Field& f) const;
  // Records a problem; a second one at the same place is dropped, since
  // it is almost always a consequence of the first.
  void error(const Field& f, std::string message);
  void report(Diagnostic d);
  bool failed() const { return !diagnostics_.empty(); }
  const Diagnostics& diagnostics() const { return diagnostics_; }

  // True when f is a mapping in which no key is given twice; false without
  // an error when f is absent.
  bool map(const Field& f);
  // Same, and every key is one of `valid` and each of `required` is present.
  bool map(const Field& f, const Keys& valid, const Keys& required);
  // True when f is a sequence; false without an error when f is absent.
  bool list(const Field& f);
  // The one key of `choices` present in mapping f; nullopt (with an error)
  // when there is none or more than one.
  std::optional<std::string_view> oneOf(const Field& f, const Keys& choices);
  // The text of scalar f; nullopt (with an error) when f is not a scalar.
  std::optional<std::string> scalar(const Field& f, std::string_view expected);

  // Reads scalar f into `out`, which keeps its default when f is absent or
  // wrong. Numbers must lie in `range`. True when a value was read.
  template <class T>
  bool read(const Field& f, T& out, Range range = {});
  // Reads [x, y] or [x, y, z]; each coordinate must lie in `range`.
  template <int N>
  bool read(const Field& f, Eigen::Matrix<double, N, 1>& out, Range range = {});
  // Reads one of the named values into `out`; the error lists the names.
  template <class E>
  bool choice(const Field& f, E& out, std::initializer_list<std::pair<std::string_view, E>> names);

 private:
  template <class N>
  std::optional<N> numeric(const Field& f, std::optional<N> (*parse)(std::string_view),
                           std::string_view what, Range range);

  std::string file_;
  Diagnostics diagnostics_;
};

// Reads mapping f of parameter names to scalars (a controller's or an
// observer's `params`) as written, each with where its key is.
void readParamEntries(Reader& r, const Field& f, std::vector<ParamEntry>& entries,
                      std::vector<SourceLocation>& where);

// Names given so far, each with the key path of the entry that took it first.
using TakenNames = std::map<std::string, std::string>;

// Reads name f into `out`; one in `taken` already is an error, a new one is
// added. True when a name was read.
bool readName(Reader& r, const Field& f, std::string& out, TakenNames& taken);

template <class N>
std::optional<N> Reader::numeric(const Field& f, std::optional<N> (*parse)(std::string_view),
                                 std::string_view what, Range range) {
  const auto text = scalar(f, what);
  if (!text) return std::nullopt;
  const auto value = parse(*text);
  if (!value) {
    error(f, "expected " + std::string(what) + ", got '" + *text + "'");
    return std::nullopt;
  }
  if (!range.contains(static_cast<double>(*value))) {
    error(f, "expected a value " + range.text() + ", got " + *text);
    return std::nullopt;
  }
  return value;
}

template <class T>
bool Reader::read(const Field& f, T& out, Range range) {
  if (!f.present()) return false;
  std::optional<T> value;
  if constexpr (std::is_same_v<T, std::string>) {
    value = scalar(f, "a string");
  } else if constexpr (std::is_same_v<T, bool>) {
    const auto text = scalar(f, "true or false");
    if (text && !(value = parseBoolean(*text)))
      error(f, "expected true or false, got '" + *text + "'");
  } else if constexpr (std::is_floating_point_v<T>) {
    value = numeric<double>(f, parseNumber, "a number", range);
  } else {
    if (const auto v = numeric<long>(f, parseInteger, "an integer", range))
      value = static_cast<T>(*v);
  }
  if (value) out = *value;
  return value.has_value();
}

template <int N>
bool Reader::read(const Field& f, Eigen::Matrix<double, N, 1>& out, Range range) {
  if (!list(f)) return false;
  const auto items = f.items();
  if (items.size() != N) {
    error(f, "expected " + std::to_string(N) + " coordinates, got " +
                 std::to_string(items.size()));
    return false;
  }
  Eigen::Matrix<double, N, 1> value = out;
  bool ok = true;
  for (int i = 0; i < N; ++i) ok = read(items[i], value[i], range) && ok;
  if (ok) out = value;
  return ok;
}

template <class E>
bool Reader::choice(const Field& f, E& out,
                    std::initializer_list<std::pair<std::string_view, E>> names) {
  std::string text;
  if (!read(f, text)) return false;
  std::vector<std::string> valid;
  for (const auto& [name, value] : names) {
    if (name == text) {
      out = value;
      return true;
    }
    valid.emplace_back(name);
  }
  error(f, "unknown value '" + text + "'; valid: " + joinNames(valid, ", "));
  return false;
}

}  // namespace swarmsim::scenario
