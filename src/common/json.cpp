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
          case '"': case '\\': case '/': break;
          case 'u':
            if (!codePoint(out)) return false;
            continue;
          default: return fail("bad escape"), false;
        }
      }
      out += c;
    }
    return literal("\"");
  }
  // After "\\u": four hex digits (and a low surrogate's six more after a
  // high one), appended as UTF-8. Trace files a user writes may hold any text.
  bool codePoint(std::string& out) {
    long point = hex4();
    if (point < 0) return false;
    if (point >= 0xDC00 && point <= 0xDFFF) return fail("bad escape: a lone low surrogate"), false;
    if (point >= 0xD800 && point <= 0xDBFF) {
      if (text_.substr(at_, 2) != "\\u") return fail("bad escape: a high surrogate alone"), false;
      at_ += 2;
      const long low = hex4();
      if (low < 0) return false;
      if (low < 0xDC00 || low > 0xDFFF) return fail("bad escape: a high surrogate alone"), false;
      point = 0x10000 + ((point - 0xD800) << 10) + (low - 0xDC00);
    }
    const auto byte = [&](long b) { out += static_cast<char>(b); };
    if (point < 0x80) {
      byte(point);
    } else if (point < 0x800) {
      byte(0xC0 | point >> 6), byte(0x80 | (point & 0x3F));
    } else if (point < 0x10000) {
      byte(0xE0 | point >> 12), byte(0x80 | (point >> 6 & 0x3F)), byte(0x80 | (point & 0x3F));
    } else {
      byte(0xF0 | point >> 18), byte(0x80 | (point >> 12 & 0x3F)), byte(0x80 | (point >> 6 & 0x3F)),
          byte(0x80 | (point & 0x3F));
    }
    return true;
  }
  long hex4() {
    if (at_ + 4 > text_.size()) return fail("truncated escape"), -1;
    long value = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text_[at_ + k];
      const int digit = c >= '0' && c <= '9' ? c - '0'
                        : c >= 'a' && c <= 'f' ? c - 'a' + 10
                        : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                               : -1;
      if (digit < 0) return fail("bad escape"), -1;
      value = value * 16 + digit;
    }
    at_ += 4;
    return value;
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
