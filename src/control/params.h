#pragma once
// Typed, self-describing parameters for controllers (and anything else that
// registers itself). A component declares a plain struct with in-class
// defaults and a schema that binds each key to a field with its range and a
// one-line description. Configuration text is checked against the schema
// before anything is built; the component only ever sees the struct.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "fields.h"

namespace swarmsim {

struct ParamInfo {
  std::string name;
  std::string type;         // "number", "integer", "boolean", "text" or "choice"
  std::string description;  // one line, with the unit
  std::string default_text;
  std::string range_text;   // e.g. "[0, 1]" or "partitioned|non_partitioned"
  static constexpr auto fields() {
    return std::tuple{field("name", &ParamInfo::name), field("type", &ParamInfo::type),
        field("description", &ParamInfo::description), field("default_text", &ParamInfo::default_text),
        field("range_text", &ParamInfo::range_text)};
  }
};

// One key = value pair as written in a configuration file.
struct ParamEntry {
  std::string key;
  std::string text;
  static constexpr auto fields() {
    return std::tuple{field("key", &ParamEntry::key), field("text", &ParamEntry::text)};
  }
};

struct ParamError {
  std::size_t entry;  // index into the entries that were checked
  std::string message;
  static constexpr auto fields() {
    return std::tuple{field("entry", &ParamError::entry), field("message", &ParamError::message)};
  }
};

static_assert(describesEveryMember<ParamInfo>() && describesEveryMember<ParamEntry>() &&
              describesEveryMember<ParamError>());

template <class P>
class ParamSchema {
 public:
  ParamSchema& number(std::string name, double P::*field, std::string description, double min,
                      double max);
  ParamSchema& integer(std::string name, long P::*field, std::string description, long min,
                       long max);
  ParamSchema& boolean(std::string name, bool P::*field, std::string description);
  ParamSchema& text(std::string name, std::string P::*field, std::string description);
  ParamSchema& choice(std::string name, std::string P::*field, std::vector<std::string> choices,
                      std::string description);

  // Every parameter of `part`, a schema of the struct P::*member (a
  // building block's parameters inside a controller's).
  template <class Q>
  ParamSchema& include(const ParamSchema<Q>& part, Q P::*member);

  const std::vector<ParamInfo>& info() const { return info_; }

  // Applies every entry to `out`; returns one error per bad entry
  // (unknown key, wrong type, out of range, repeated key).
  std::vector<ParamError> apply(const std::vector<ParamEntry>& entries, P& out) const;

 private:
  using Setter = std::function<std::optional<std::string>(P&, std::string_view)>;
  void add(ParamInfo info, Setter setter);
  template <class>
  friend class ParamSchema;
  std::vector<ParamInfo> info_;
  std::vector<Setter> setters_;
};

// Text -> value conversions shared by all schemas; nullopt when malformed.
std::optional<double> parseNumber(std::string_view text);
std::optional<long> parseInteger(std::string_view text);
std::optional<bool> parseBoolean(std::string_view text);
std::string formatNumber(double value);
std::string joinNames(const std::vector<std::string>& names, std::string_view separator);

}  // namespace swarmsim

#include "params_impl.h"
