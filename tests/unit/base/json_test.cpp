// Tests cavern's JSON reader: values, positions, escapes, numbers, errors with line and column.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/base/Json.h"

namespace cavern {
namespace {

// Parses text that must fail and returns the error.
InputError parseError(const std::string& text, const std::string& file = "doc.json") {
  try {
    parseJson(text, file);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("", 0, "", "");
}

TEST(Json, ParsesScalarsArraysAndObjectsInFileOrder) {
  const JsonValue v = parseJson(R"({"z": 1, "a": [true, false, null, "s", -2.5], "m": {"k": {}}, "e": []})", "t");
  ASSERT_TRUE(v.isObject());
  ASSERT_EQ(v.members.size(), 4u);
  EXPECT_EQ(v.members[0].key, "z");  // file order, not sorted
  EXPECT_EQ(v.members[1].key, "a");
  EXPECT_EQ(v.members[2].key, "m");
  EXPECT_EQ(v.members[3].key, "e");
  const JsonValue* a = v.find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_TRUE(a->isArray());
  ASSERT_EQ(a->items.size(), 5u);
  EXPECT_TRUE(a->items[0].isBool() && a->items[0].boolean);
  EXPECT_TRUE(a->items[1].isBool() && !a->items[1].boolean);
  EXPECT_TRUE(a->items[2].isNull());
  EXPECT_EQ(a->items[3].text, "s");
  EXPECT_EQ(a->items[4].number, -2.5);
  EXPECT_EQ(a->items[4].text, "-2.5");
  ASSERT_NE(v.find("m"), nullptr);
  EXPECT_TRUE(v.find("m")->find("k")->isObject());
  EXPECT_TRUE(v.find("e")->isArray());
  EXPECT_TRUE(v.find("e")->items.empty());
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_EQ(a->find("x"), nullptr);  // not an object
}

TEST(Json, RecordsLineAndColumnOfEveryValueAndKey) {
  const std::string text = "{\n  \"a\": 1,\n  \"b\": [\n    10,\n\t\"x\"\n  ],\n  \"\xC3\xA9\": true\n}";
  const JsonValue v = parseJson(text, "t");
  EXPECT_EQ(v.line, 1);
  EXPECT_EQ(v.column, 1);
  EXPECT_EQ(v.members[0].line, 2);
  EXPECT_EQ(v.members[0].column, 3);
  EXPECT_EQ(v.members[0].value.line, 2);
  EXPECT_EQ(v.members[0].value.column, 8);
  const JsonValue& b = v.members[1].value;
  EXPECT_EQ(b.line, 3);
  EXPECT_EQ(b.column, 8);
  EXPECT_EQ(b.items[0].line, 4);
  EXPECT_EQ(b.items[0].column, 5);
  EXPECT_EQ(b.items[1].line, 5);
  EXPECT_EQ(b.items[1].column, 2);  // a tab is one column
  // Columns count code points: the key "é" is two bytes but one column.
  EXPECT_EQ(v.members[2].key, "\xC3\xA9");
  EXPECT_EQ(v.members[2].value.line, 7);
  EXPECT_EQ(v.members[2].value.column, 3 + 3 + 2);
}

TEST(Json, DecodesEveryEscape) {
  const JsonValue v = parseJson(R"(["\" \\ \/ \b \f \n \r \t", "\u0041\u00e9\u20AC", "\ud83d\ude00", "\u0000x"])", "t");
  EXPECT_EQ(v.items[0].text, "\" \\ / \b \f \n \r \t");
  EXPECT_EQ(v.items[1].text, "A\xC3\xA9\xE2\x82\xAC");  // U+0041, U+00E9, U+20AC in UTF-8
  EXPECT_EQ(v.items[2].text, "\xF0\x9F\x98\x80");        // U+1F600 from a surrogate pair
  EXPECT_EQ(v.items[3].text, std::string("\0x", 2));
}

TEST(Json, PassesRawUtf8ThroughAndRejectsInvalidUtf8) {
  const JsonValue v = parseJson("\"\xE2\x82\xAC \xF0\x9F\x98\x80\"", "t");
  EXPECT_EQ(v.text, "\xE2\x82\xAC \xF0\x9F\x98\x80");
  for (const std::string bad : {"\"\xC3\"", "\"\xC0\xAF\"", "\"\xED\xA0\x80\"", "\"\xFF\"", "\"\xE2\x82\""}) {
    const InputError e = parseError(bad);
    EXPECT_NE(e.problem().find("invalid UTF-8"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 1);
  }
}

TEST(Json, RejectsBadSurrogatesAndEscapes) {
  {
    const InputError e = parseError("[\n  \"ab\\ud83d\"]");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.problem().find("column 6"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("unpaired high surrogate"), std::string::npos) << e.what();
    EXPECT_EQ(e.path(), "/0");
  }
  {
    const InputError e = parseError("\"\\ude00\"");
    EXPECT_NE(e.problem().find("unpaired low surrogate"), std::string::npos) << e.what();
  }
  {
    const InputError e = parseError("\"\\ud83d\\u0041\"");
    EXPECT_NE(e.problem().find("not by a low surrogate"), std::string::npos) << e.what();
  }
  {
    const InputError e = parseError("\"\\u12G4\"");
    EXPECT_NE(e.problem().find("4 hexadecimal digits"), std::string::npos) << e.what();
  }
  {
    const InputError e = parseError("\"\\x41\"");
    EXPECT_NE(e.problem().find("unknown escape '\\x'"), std::string::npos) << e.what();
  }
  {
    const InputError e = parseError("\"tab\there\"");
    EXPECT_NE(e.problem().find("a tab inside a string"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("column 5"), std::string::npos) << e.what();
  }
}

TEST(Json, NumbersFollowTheGrammarAndRoundCorrectly) {
  const JsonValue v = parseJson("[0, -0, 1.5e3, 1E-2, -12.5e+2, 0.1, 123456789012345678901234567890, "
                                "4.9406564584124654e-324, 1.7976931348623157e308, 2e-400, -2e-400, 1e-0010]",
                                "t");
  ASSERT_EQ(v.items.size(), 12u);
  EXPECT_EQ(v.items[0].number, 0.0);
  EXPECT_FALSE(std::signbit(v.items[0].number));
  EXPECT_EQ(v.items[1].number, 0.0);
  EXPECT_TRUE(std::signbit(v.items[1].number));
  EXPECT_EQ(v.items[2].number, 1500.0);
  EXPECT_EQ(v.items[3].number, 0.01);  // the compiler's correctly rounded literal
  EXPECT_EQ(v.items[4].number, -1250.0);
  EXPECT_EQ(v.items[5].number, 0.1);
  EXPECT_EQ(v.items[6].number, 123456789012345678901234567890.0);
  EXPECT_EQ(v.items[7].number, std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(v.items[8].number, std::numeric_limits<double>::max());
  EXPECT_EQ(v.items[9].number, 0.0);  // underflow: a signed zero
  EXPECT_TRUE(std::signbit(v.items[10].number));
  EXPECT_EQ(v.items[11].number, 1e-10);
}

TEST(Json, RejectsNumbersOutsideTheGrammarOrRange) {
  struct Case {
    const char* text;
    const char* words;
  };
  const Case cases[] = {{"01", "leading zeros"},        {"1.", "digit must follow the decimal point"},
                        {".5", "start with a digit"},   {"+1", "start with a digit"},
                        {"-", "digit must follow '-'"}, {"1e", "digit must follow the exponent"},
                        {"1e+", "digit must follow the exponent"}, {"0x10", "hexadecimal"},
                        {"NaN", "no NaN or Infinity"},  {"Infinity", "no NaN or Infinity"},
                        {"-Infinity", "digit must follow '-'"},
                        {"1e400", "beyond the range of a double"},
                        {"-1.7976931348623159e308", "beyond the range of a double"}};
  for (const Case& c : cases) {
    const InputError e = parseError(std::string("[1,\n ") + c.text + "]");
    EXPECT_EQ(e.line(), 2) << c.text;
    EXPECT_NE(e.problem().find("column 2"), std::string::npos) << c.text << ": " << e.what();
    EXPECT_NE(e.problem().find(c.words), std::string::npos) << c.text << ": " << e.what();
  }
}

TEST(Json, ReportsSyntaxErrorsWithFileLineColumnAndPath) {
  struct Case {
    std::string text;
    int line;
    int column;
    const char* path;
    const char* words;
  };
  const Case cases[] = {
      {"{\n  \"a\": 1\n  \"b\": 2\n}", 3, 3, "", "expected ',' or '}' after object member"},
      {"{\"w\": [1, 2\n 3]}", 2, 2, "/w", "expected ',' or ']' after array element"},
      {"{\"a\": 1,\n}", 2, 1, "", "no trailing comma"},
      {"[1, 2, ]", 1, 8, "", "no trailing comma"},
      {"{\"a\" 1}", 1, 6, "", "expected ':' after member name \"a\""},
      {"{a: 1}", 1, 2, "", "member name in double quotes"},
      {"{\"a\": 'x'}", 1, 7, "/a", "double quotes"},
      {"{\"a\": tru}", 1, 7, "/a", "expected a value"},
      {"{\"a\": 1} x", 1, 10, "", "after the end of the JSON value"},
      {"", 1, 1, "", "the file is empty"},
      {"  \n ", 2, 2, "", "the file is empty"},
      {"{\"a\": [1, {\"b\": \"unterminated}]}", 1, 17, "/a/1/b", "unterminated string"},
      {"{\"a\": {\"b\": 1}", 1, 15, "", "an object is not closed"},
      {"{\n  // note\n  \"a\": 1}", 2, 3, "", "JSON has no comments"},
      {"{\"a\": 1, \"b\": 2, \"a\": 3}", 1, 18, "/a", "duplicate key \"a\" (first given on line 1)"},
  };
  for (const Case& c : cases) {
    const InputError e = parseError(c.text, "dir/cfg.json");
    EXPECT_EQ(e.file(), "dir/cfg.json");
    EXPECT_EQ(e.line(), c.line) << c.text << ": " << e.what();
    EXPECT_NE(e.problem().find("column " + std::to_string(c.column) + ":"), std::string::npos)
        << c.text << ": " << e.what();
    EXPECT_EQ(e.path(), c.path) << c.text << ": " << e.what();
    EXPECT_NE(e.problem().find(c.words), std::string::npos) << c.text << ": " << e.what();
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("dir/cfg.json:" + std::to_string(c.line) + ":", 0), 0u) << what;
  }
}

TEST(Json, DuplicateKeysAreRejectedInNestedObjectsOnTheirOwnLine) {
  const InputError e = parseError("{\n \"walls\": [\n  {\"name\": \"a\",\n   \"name\": \"b\"}]}");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.path(), "/walls/0/name");
  EXPECT_NE(e.problem().find("first given on line 3"), std::string::npos) << e.what();
}

TEST(Json, DeepNestingIsAnErrorNotACrash) {
  const std::string ok = std::string(JSON_MAX_DEPTH, '[') + std::string(JSON_MAX_DEPTH, ']');
  EXPECT_NO_THROW(parseJson(ok, "t"));
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const InputError e = parseError(deep);
  EXPECT_NE(e.problem().find("nested deeper than"), std::string::npos) << e.problem().substr(0, 200);
}

TEST(Json, SkipsAByteOrderMarkWithoutCountingIt) {
  const JsonValue v = parseJson("\xEF\xBB\xBF{\"a\": 1}", "t");
  EXPECT_EQ(v.column, 1);
  EXPECT_EQ(v.find("a")->number, 1.0);
}

TEST(Json, PointersEscapeTildeAndSlash) {
  EXPECT_EQ(jsonPointer("", "walls"), "/walls");
  EXPECT_EQ(jsonPointer(jsonPointer(jsonPointer("", "walls"), std::size_t{1}), "corners"), "/walls/1/corners");
  EXPECT_EQ(jsonPointer("/walls/1/corners", "lower_left"), "/walls/1/corners/lower_left");
  EXPECT_EQ(jsonPointer("", "a/b~c"), "/a~1b~0c");
  EXPECT_EQ(jsonPointer("", ""), "/");
}

TEST(Json, QuoteReadsBackToTheSameString) {
  const std::string s = std::string("q\" b\\ / \b\f\n\r\t \x01\x1f\x7f \xC3\xA9 end") + std::string(1, '\0');
  const std::string quoted = jsonQuote(s);
  EXPECT_EQ(quoted.find('\n'), std::string::npos);
  EXPECT_EQ(parseJson(quoted, "t").text, s);
}

TEST(Json, NumberWriterRoundTripsBitForBit) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    const std::string t = jsonNumber(v);
    const double back = parseJson(t, "t").number;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v)) << t;
    // 17 significant digits, the same as printf's %.17g (the C locale here).
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    EXPECT_EQ(t, buf);
  }
  EXPECT_EQ(jsonNumber(0.1), "0.10000000000000001");
  EXPECT_EQ(jsonNumber(1.5), "1.5");
  EXPECT_EQ(jsonNumber(-0.0), "-0");
  EXPECT_EQ(jsonNumber(std::nan("")), "null");
  EXPECT_EQ(jsonNumber(INFINITY), "null");
}

}  // namespace
}  // namespace cavern
