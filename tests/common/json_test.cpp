#include "common/json.h"

#include <gtest/gtest.h>

namespace swarmsim {
namespace {

std::string stringOf(std::string_view document) {
  const JsonParse parsed = parseJson(document);
  EXPECT_TRUE(parsed.value) << parsed.error;
  return parsed.value ? parsed.value->text : "";
}

TEST(Json, KeepsMembersInOrderAndNumbersWithTheirLiteral) {
  const JsonParse parsed = parseJson(R"({"b": 0.10000000000000001, "a": [1, true, null], "c": "x"})");
  ASSERT_TRUE(parsed.value) << parsed.error;
  const Json& j = *parsed.value;
  ASSERT_EQ(j.members.size(), 3u);
  EXPECT_EQ(j.members[0].key, "b");
  EXPECT_EQ(j.members[0].value.text, "0.10000000000000001");
  EXPECT_EQ(j.members[0].value.number, 0.1);
  ASSERT_EQ(j.find("a")->items.size(), 3u);
  EXPECT_TRUE(j.find("a")->items[1].boolean);
  EXPECT_EQ(j.find("a")->items[2].type, Json::Type::null);
  EXPECT_EQ(j.find("missing"), nullptr);
}

TEST(Json, DecodesEscapesToUtf8) {
  EXPECT_EQ(stringOf(R"("a\"b\\c\/d\n")"), "a\"b\\c/d\n");
  EXPECT_EQ(stringOf(R"("\u0041\u00e9\u20ac")"), "A\xC3\xA9\xE2\x82\xAC");  // A, e acute, euro
  EXPECT_EQ(stringOf(R"("\ud83e\udd16")"), "\xF0\x9F\xA4\x96");          // a robot face, a surrogate pair
  EXPECT_EQ(stringOf(jsonQuoted("tab\there\x01")), "tab\there\x01");
}

TEST(Json, RefusesBadEscapesAndSaysWhere) {
  EXPECT_EQ(parseJson(R"("\q")").error, "bad escape at byte 3");
  EXPECT_EQ(parseJson(R"("\u00g1")").error, "bad escape at byte 3");
  EXPECT_EQ(parseJson(R"("\ud83e")").error, "bad escape: a high surrogate alone at byte 7");
  EXPECT_EQ(parseJson(R"("\udd16")").error, "bad escape: a lone low surrogate at byte 7");
  EXPECT_EQ(parseJson(R"("\u12)").error, "truncated escape at byte 3");
  EXPECT_EQ(parseJson(R"({"a": 1,})").error, "unexpected character at byte 8");
  EXPECT_EQ(parseJson(R"({"a": 1} x)").error, "text after the document at byte 9");
}

TEST(Json, WritesNumbersThatReadBackTheSame) {
  for (const double v : {0.1, 1.0 / 3, 1e-300, 12.5, -7.0}) {
    const JsonParse parsed = parseJson(jsonNumber(v));
    ASSERT_TRUE(parsed.value);
    EXPECT_EQ(parsed.value->number, v);
  }
  EXPECT_EQ(hexHash(0xabc), "0000000000000abc");
}

}  // namespace
}  // namespace swarmsim
