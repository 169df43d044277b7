#include "common/json.h"

#include <cstdio>
#include <cstdlib>

namespace swarmsim {

namespace {

constexpr int kMaxDepth = 64;

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  JsonParse document() {
    Json value;
    if (!parse(value, 0)) return {std::nullopt, error_};
    space();
    if (at_ != text_.size()) return {std::nullopt, fail("text after the document")};
    return {std::move(value), ""};
  }

 private:
  std::string fail(const std::string& what) {
    if (error_.empty()) error_ = what + " at byte " + std::to_string(at_);
    return error_;
  }
  void space() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\n' || text_[at_] == '\t' || text_[at_] == '\r')) ++at_;
  }
  bool literal(std::string_view word) {
    if (text_.substr(at_, word.size()) != word) return fail("unexpected character"), false;
    at_ += word.size();
    return true;
  }
  bool string(std::string& out) {
    if (!literal("\"")) return false;
    while (at_ < text_.size() && text_[at_] != '"') {
      char c = text_[at_++];
      if (c == '\\') {
        if (at_ >= text_.size()) break;
        c = text_[at_++];
        switch (c) {
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          case 'b': c = '\b'; break;
          case 'f': c = '\f'; break;
          case 'u':  // only what our own writers emit: ASCII control characters
            if (at_ + 4 > text_.size()) return fail("truncated escape"), false;
            c = static_cast<char>(std::strtol(std::string(text_.substr(at_, 4)).c_str(), nullptr, 16));
            at_ += 4;
            break;
          default: break;  // \" \\ \/
        }
      }
      out += c;
    }
    return literal("\"");
  }
  bool parse(Json& out, int depth) {
    if (depth > kMaxDepth) return fail("nested too deeply"), false;
    space();
    if (at_ >= text_.size()) return fail("unexpected end"), false;
    const char c = text_[at_];
    if (c == '{') {
      out.type = Json::Type::object;
      ++at_;
      space();
      if (at_ < text_.size() && text_[at_] == '}') return ++at_, true;
      for (;;) {
        space();
        std::string key;
        if (!string(key)) return false;
        space();
        if (!literal(":")) return false;
        Json value;
        if (!parse(value, depth + 1)) return false;
        out.members.push_back({std::move(key), std::move(value)});
        space();
        if (at_ < text_.size() && text_[at_] == ',') { ++at_; continue; }
        return literal("}");
      }
    }
    if (c == '[') {
      out.type = Json::Type::array;
      ++at_;
      space();
      if (at_ < text_.size() && text_[at_] == ']') return ++at_, true;
      for (;;) {
        Json value;
        if (!parse(value, depth + 1)) return false;
        out.items.push_back(std::move(value));
        space();
        if (at_ < text_.size() && text_[at_] == ',') { ++at_; continue; }
        return literal("]");
      }
    }
    if (c == '"') {
      out.type = Json::Type::string;
      return string(out.text);
    }
    if (c == 't' || c == 'f') {
      out.type = Json::Type::boolean;
      out.boolean = c == 't';
      return literal(c == 't' ? "true" : "false");
    }
    if (c == 'n') return literal("null");
    const std::size_t start = at_;
    while (at_ < text_.size() && std::string_view("+-0123456789.eE").find(text_[at_]) != std::string_view::npos) ++at_;
    if (at_ == start) return fail("unexpected character"), false;
    out.type = Json::Type::number;
    out.text = std::string(text_.substr(start, at_ - start));
    char* end = nullptr;
    out.number = std::strtod(out.text.c_str(), &end);
    if (end != out.text.c_str() + out.text.size()) return fail("bad number"), false;
    return true;
  }

  std::string_view text_;
  std::size_t at_ = 0;
  std::string error_;
};

}  // namespace

const Json* Json::find(std::string_view key) const {
  for (const auto& [name, value] : members)
    if (name == key) return &value;
  return nullptr;
}

JsonParse parseJson(std::string_view text) { return Parser(text).document(); }

std::string jsonQuoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      out += escape;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string hexHash(std::uint64_t hash) {
  char text[20];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string jsonNumber(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace swarmsim
