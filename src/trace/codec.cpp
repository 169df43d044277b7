#include "trace/codec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "control/params.h"

namespace swarmsim::trace {
namespace {

template <class T>
struct Kind {
  static constexpr bool optional = false, list = false, array = false;
};
template <class T>
struct Kind<std::optional<T>> {
  static constexpr bool optional = true, list = false, array = false;
  using Value = T;
};
template <class T>
struct Kind<std::span<const T>> {
  static constexpr bool optional = false, list = true, array = false;
  using Value = T;
};
template <class T>
struct Kind<std::vector<T>> {
  static constexpr bool optional = false, list = true, array = false;
  using Value = T;
};
template <class T, std::size_t N>
struct Kind<std::array<T, N>> {
  static constexpr bool optional = false, list = false, array = true;
  using Value = T;
  static constexpr std::size_t size = N;
};

// --- Writing ---------------------------------------------------------------

void putNumber(std::string& out, double v) {
  if (std::isfinite(v)) out += jsonNumber(v);
  else out += std::isnan(v) ? "\"nan\"" : v > 0 ? "\"inf\"" : "\"-inf\"";
}

template <class T>
void put(std::string& out, const T& v);

template <class S>
void putObject(std::string& out, const S& s) {
  out += '{';
  bool first = true;
  forEachField<S>([&](const auto& f) {
    out += first ? "\"" : ", \"";
    first = false;
    out += f.name;
    out += "\": ";
    put(out, s.*f.member);
  });
  out += '}';
}

template <class T>
void put(std::string& out, const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    out += v ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    putNumber(out, v);
  } else if constexpr (std::is_integral_v<T>) {
    out += std::to_string(v);
  } else if constexpr (Named<T>) {
    // A value a controller made up has no name: its number shows it.
    const auto names = enumeratorNames(v);
    const auto index = static_cast<std::size_t>(v);
    out += index < names.size() ? jsonQuoted(names[index]) : std::to_string(index);
  } else if constexpr (std::is_same_v<T, Colour>) {
    out += "[" + std::to_string(v.r) + ", " + std::to_string(v.g) + ", " + std::to_string(v.b) + "]";
  } else if constexpr (std::is_same_v<T, Message>) {
    static constexpr char kHex[] = "0123456789abcdef";
    out += '"';
    for (const std::uint8_t byte : v) out += {kHex[byte >> 4], kHex[byte & 15]};
    out += '"';
  } else if constexpr (std::is_same_v<T, std::string_view>) {
    out += jsonQuoted(v);
  } else if constexpr (Kind<T>::optional) {
    if (v) put(out, *v);
    else out += "null";
  } else if constexpr (Kind<T>::list || Kind<T>::array) {
    out += '[';
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k) out += ", ";
      put(out, v[k]);
    }
    out += ']';
  } else {
    putObject(out, v);
  }
}

// A reading the robot does not have: left out of the readings object.
template <class T>
bool absent(const T& v) {
  if constexpr (std::is_same_v<T, bool>) return !v;
  else if constexpr (std::is_same_v<T, std::string_view>) return v.empty();
  else if constexpr (Kind<T>::optional) return !v.has_value();
  else if constexpr (Kind<T>::list) return v.empty();
  else if constexpr (Kind<T>::array) {
    for (const auto& item : v)
      if (!absent(item)) return false;
    return true;
  } else return false;
}

// --- Reading ---------------------------------------------------------------

class Decoder {
 public:
  explicit Decoder(SourceLocation where) : where_(std::move(where)) {}
  Diagnostics& errors() { return errors_; }

  void error(const std::string& path, const std::string& message) {
    SourceLocation at = where_;
    at.key_path = path;
    errors_.push_back({at, message});
  }

  bool number(const Json& j, const std::string& path, double& out) {
    if (j.type == Json::Type::string &&
        (j.text == "inf" || j.text == "-inf" || j.text == "nan")) {
      out = j.text == "nan" ? std::numeric_limits<double>::quiet_NaN()
                            : (j.text == "inf" ? 1 : -1) * std::numeric_limits<double>::infinity();
      return true;
    }
    if (j.type == Json::Type::number) {
      const char* end = j.text.data() + j.text.size();
      const auto [ptr, ec] = std::from_chars(j.text.data(), end, out);
      if (ec == std::errc() && ptr == end) return true;
    }
    error(path, "expected a number (or \"inf\", \"-inf\", \"nan\"), got " + shown(j));
    return false;
  }

  template <class T>
  void get(const Json& j, const std::string& path, T& out) {
    if constexpr (std::is_same_v<T, bool>) {
      if (j.type == Json::Type::boolean) out = j.boolean;
      else error(path, "expected true or false, got " + shown(j));
    } else if constexpr (std::is_floating_point_v<T>) {
      double v = 0;
      if (number(j, path, v)) out = v;
    } else if constexpr (std::is_integral_v<T>) {
      integer(j, path, out);
    } else if constexpr (Named<T>) {
      const auto names = enumeratorNames(T{});
      for (std::size_t k = 0; k < names.size(); ++k)
        if (j.type == Json::Type::string && j.text == names[k]) return void(out = static_cast<T>(k));
      std::string valid;
      for (const auto name : names) valid += (valid.empty() ? "" : ", ") + std::string(name);
      error(path, "expected one of " + valid + ", got " + shown(j));
    } else if constexpr (std::is_same_v<T, Colour>) {
      if (j.type != Json::Type::array || j.items.size() != 3)
        return error(path, "expected a colour [r, g, b], got " + shown(j));
      integer(j.items[0], path + "[0]", out.r), integer(j.items[1], path + "[1]", out.g),
          integer(j.items[2], path + "[2]", out.b);
    } else if constexpr (std::is_same_v<T, Message>) {
      message(j, path, out);
    } else if constexpr (Kind<T>::optional) {
      get(j, path, out.emplace());
    } else if constexpr (Kind<T>::list) {
      if (j.type != Json::Type::array) return error(path, "expected a list, got " + shown(j));
      out.resize(j.items.size());
      for (std::size_t k = 0; k < j.items.size(); ++k) get(j.items[k], path + "[" + std::to_string(k) + "]", out[k]);
    } else if constexpr (Kind<T>::array) {
      if (j.type != Json::Type::array || j.items.size() != Kind<T>::size)
        return error(path, "expected a list of " + std::to_string(Kind<T>::size) + ", got " + shown(j));
      for (std::size_t k = 0; k < Kind<T>::size; ++k) get(j.items[k], path + "[" + std::to_string(k) + "]", out[k]);
    } else {
      object(j, path, out, true);
    }
  }

  // The fields of `s` from object `j`: all of them when `complete`, else
  // those present.
  template <class S>
  void object(const Json& j, const std::string& path, S& s, bool complete) {
    if (j.type != Json::Type::object) return error(path, "expected an object, got " + shown(j));
    std::vector<std::string> valid;
    forEachField<S>([&](const auto& f) { valid.emplace_back(f.name); });
    for (std::size_t k = 0; k < j.members.size(); ++k) {
      const std::string& key = j.members[k].key;
      const std::string at = path.empty() ? key : path + "." + key;
      bool repeated = false;
      for (std::size_t m = 0; m < k; ++m) repeated = repeated || j.members[m].key == key;
      if (repeated) error(at, "given twice");
      else if (std::find(valid.begin(), valid.end(), key) == valid.end())
        error(at, "unknown key; valid: " + joinNames(valid, ", "));
    }
    forEachField<S>([&](const auto& f) {
      const std::string at = path.empty() ? std::string(f.name) : path + "." + std::string(f.name);
      if (const Json* value = j.find(f.name)) field(*value, at, s.*f.member);
      else if (complete) error(at, "missing");
    });
  }

  std::string prey_text;

 private:
  template <class T>
  void field(const Json& j, const std::string& path, T& out) {
    if constexpr (std::is_same_v<T, std::string_view>) {
      if (j.type != Json::Type::string) return error(path, "expected a string, got " + shown(j));
      prey_text = j.text;
    } else {
      get(j, path, out);
    }
  }

  template <class I>
  void integer(const Json& j, const std::string& path, I& out) {
    long long v = 0;
    const char* end = j.text.data() + j.text.size();
    if (j.type == Json::Type::number)
      if (const auto [ptr, ec] = std::from_chars(j.text.data(), end, v); ec == std::errc() && ptr == end) {
        if (std::in_range<I>(v)) return void(out = static_cast<I>(v));
        return error(path, "expected an integer from " + std::to_string(std::numeric_limits<I>::min()) +
                               " to " + std::to_string(std::numeric_limits<I>::max()) + ", got " + j.text);
      }
    error(path, "expected an integer, got " + shown(j));
  }

  void message(const Json& j, const std::string& path, Message& out) {
    const auto digit = [](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    if (j.type == Json::Type::string && j.text.size() == 2 * kMessageBytes) {
      bool ok = true;
      for (std::size_t k = 0; k < kMessageBytes; ++k) {
        const int high = digit(j.text[2 * k]), low = digit(j.text[2 * k + 1]);
        ok = ok && high >= 0 && low >= 0;
        out[k] = static_cast<std::uint8_t>(ok ? high * 16 + low : 0);
      }
      if (ok) return;
    }
    error(path, "expected a message of " + std::to_string(kMessageBytes) + " bytes as " +
                    std::to_string(2 * kMessageBytes) + " hex digits, got " + shown(j));
  }

  static std::string shown(const Json& j) {
    switch (j.type) {
      case Json::Type::null: return "null";
      case Json::Type::boolean: return j.boolean ? "true" : "false";
      case Json::Type::number: return j.text;
      case Json::Type::string: return jsonQuoted(j.text);
      case Json::Type::array: return "a list";
      case Json::Type::object: return "an object";
    }
    return "?";
  }

  SourceLocation where_;
  Diagnostics errors_;
};

}  // namespace

namespace {

// `s` as an object of its fields but those `left_out` says to leave out.
template <class S, class LeftOut>
std::string objectWithout(const S& s, LeftOut left_out) {
  std::string out = "{";
  forEachField<S>([&](const auto& f) {
    const auto& value = s.*f.member;
    if (left_out(value)) return;
    out += out.size() > 1 ? ", \"" : "\"";
    out += f.name;
    out += "\": ";
    put(out, value);
  });
  return out + "}";
}

// A list of commands none of which is used (the joint_motor's, on a robot
// that has none): left out, as traces of 0.2.0 had no such list.
template <class T>
bool unusedList(const T& v) {
  if constexpr (Kind<T>::array) {
    if constexpr (requires { v[0].unused(); })
      return std::all_of(v.begin(), v.end(), [](const auto& c) { return c.unused(); });
  }
  return false;
}

}  // namespace

std::string readingsJson(const Readings& readings) {
  return objectWithout(readings, [](const auto& value) { return absent(value); });
}

std::string commandsJson(const Commands& commands) {
  return objectWithout(commands, [](const auto& value) { return unusedList(value); });
}

std::string statusJson(const ControllerStatus& status) {
  std::string out;
  put(out, status);
  return out;
}

Diagnostics readReadings(const Json& json, const SourceLocation& where, ReadingStore& store,
                         std::string& prey_type) {
  store = ReadingStore{};
  Decoder decoder(where);
  decoder.object(json, where.key_path, store, false);
  prey_type = std::move(decoder.prey_text);
  store.prey_type = prey_type;
  return std::move(decoder.errors());
}

}  // namespace swarmsim::trace
