#include "mog/io/json_read.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

std::string error_of(std::string_view text) {
  try {
    (void)parse_json(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonRead, ParsesAndKeepsFieldOrder) {
  const Json j = parse_json(R"({"b": 1, "a": [1, 2.5, "x"]})", "f.json");
  EXPECT_EQ(j.begin().key(), "b");
  EXPECT_DOUBLE_EQ(j["a"][1].get<double>(), 2.5);
}

TEST(JsonRead, SkipsByteOrderMark) { EXPECT_EQ(parse_json("\xEF\xBB\xBF{\"a\": 1}", "f")["a"], 1); }

TEST(JsonRead, ReportsLineAndColumn) {
  EXPECT_THAT(error_of("{\n  \"a\": 1,\n  \"b\": ]\n}"), HasSubstr("f.json: invalid JSON at line 3"));
}

TEST(JsonRead, Truncated) { EXPECT_THAT(error_of(R"({"a": [1, 2)"), HasSubstr("truncated JSON")); }

TEST(JsonRead, ASyntaxErrorSaysWhereAndWhetherTheTextEndedEarly) {
  const auto syntax_error = [](std::string_view text) -> JsonSyntaxError {
    try {
      parse_json(text, "f.json");
    } catch (const JsonSyntaxError& e) {
      return e;
    }
    ADD_FAILURE() << "no syntax error for " << text;
    return JsonSyntaxError("f.json", 0, 0, false, "");
  };
  const JsonSyntaxError cut = syntax_error(R"({"a": "abc)");  // a string the file cuts off
  EXPECT_TRUE(cut.truncated());
  EXPECT_EQ(cut.line(), 1u);
  EXPECT_EQ(cut.column(), 11u);
  EXPECT_EQ(cut.source(), "f.json");
  const JsonSyntaxError bad = syntax_error("{\n  \"a\": x}");
  EXPECT_FALSE(bad.truncated());
  EXPECT_EQ(bad.line(), 2u);
  EXPECT_EQ(bad.column(), 8u);
  EXPECT_THAT(bad.description(), HasSubstr("invalid literal"));
  EXPECT_THAT(bad.message(), HasSubstr("invalid JSON at line 2, column 8: "));
  EXPECT_FALSE(syntax_error("[1, 2]]").truncated());
}

TEST(JsonRead, TrailingGarbage) { EXPECT_THAT(error_of(R"({"a": 1} x)"), HasSubstr("invalid JSON")); }

TEST(JsonRead, InvalidUtf8) {
  EXPECT_THAT(error_of("{\"a\": \"\xC0\xAF\"}"), HasSubstr("not valid UTF-8: byte 7"));  // overlong
  EXPECT_THAT(error_of("{\"a\": \"\xED\xA0\x80\"}"), HasSubstr("not valid UTF-8"));     // surrogate
  EXPECT_THAT(error_of("{\"a\": \"\xE2\x82\"}"), HasSubstr("not valid UTF-8"));         // cut short
  EXPECT_EQ(error_of("{\"a\": \"\xE2\x82\xAC \xF0\x9F\x98\x80\"}"), "");                // euro sign, emoji
}

TEST(JsonRead, DepthLimit) {
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_EQ(error_of(ok), "");
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_THAT(error_of(deep), HasSubstr("nesting deeper than 64"));
}

TEST(JsonRead, DuplicateKeysNamePath) {
  EXPECT_THAT(error_of(R"({"a": {"b": 1, "b": 2}})"), HasSubstr("duplicate key \"b\" at a.b"));
}

TEST(JsonRead, FieldHelpers) {
  EXPECT_THAT(error_of(R"({"big": 1e400})"), HasSubstr("number overflow parsing '1e400'"));
  const Json j = parse_json(R"({"n": 1.5, "s": "x", "b": true})", "f");
  EXPECT_DOUBLE_EQ(require_number(j["n"], "n"), 1.5);
  EXPECT_THROW((void)require_number(j["b"], "b"), InputError);
  EXPECT_THROW((void)require_number(j["s"], "s"), InputError);
  EXPECT_THROW((void)require_field(j, "missing", "root"), InputError);
  EXPECT_EQ(optional_field(j, "missing"), nullptr);
  EXPECT_THROW(reject_unknown_keys(j, {"n", "s"}, ""), InputError);
  EXPECT_EQ(path_key(path_index("objects", 2), "pose"), "objects[2].pose");
}

}  // namespace
}  // namespace mog::io
