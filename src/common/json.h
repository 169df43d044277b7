#pragma once
// A small JSON reader for the files swarmsim writes (metrics.json, sweep
// manifests, traces), and the writers' helpers. Not nlohmann-json: this one
// keeps each number's literal and the members' order, and the trace reader
// refuses a key given twice; docs/architecture.md has the measurements.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarmsim {

struct JsonMember;

struct Json {
  enum class Type { null, boolean, number, string, array, object };
  Type type = Type::null;
  bool boolean = false;
  double number = 0;
  std::string text;  // Type::string, and the literal of a Type::number
  std::vector<Json> items;
  // A pair would need Json complete where Json is declared (clang refuses it).
  std::vector<JsonMember> members;

  const Json* find(std::string_view key) const;  // of an object; nullptr when absent
};

struct JsonMember {
  std::string key;
  Json value;
};

// The document, or why it is not one (with the byte offset).
struct JsonParse {
  std::optional<Json> value;
  std::string error;
};
JsonParse parseJson(std::string_view text);

// `text` as a JSON string literal, quotes included.
std::string jsonQuoted(std::string_view text);
// A 64-bit hash as the 16 hex digits our files write it with.
std::string hexHash(std::uint64_t hash);
// A number that reads back as the same double (%.17g).
std::string jsonNumber(double value);

}  // namespace swarmsim
