// The JSON value, writer and parser used for summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "framework/core/error.hpp"
#include "framework/output/json.hpp"

using namespace ispg;

namespace {

JsonValue sample() {
  JsonValue v = JsonValue::object();
  v["zeta"] = "first key";  // insertion order, not alphabetical
  v["alpha"] = 1.0 / 3.0;
  v["count"] = 42;
  v["big"] = 1e300;
  v["tiny"] = std::numeric_limits<double>::denorm_min();
  v["negative_zero"] = -0.0;
  v["large_integer"] = 123456789012345678LL;  // not exactly representable: keeps the double
  v["yes"] = true;
  v["no"] = false;
  v["nothing"] = nullptr;
  v["text"] = "quote \" backslash \\ slash / tab \t newline \n bell \x07 caf\xc3\xa9";
  JsonValue list = JsonValue::array();
  list.push_back(1);
  list.push_back("two");
  list.push_back(JsonValue::array());
  list.push_back(JsonValue::object());
  JsonValue inner;
  inner["deep"]["deeper"] = -2.5e-8;
  list.push_back(inner);
  v["list"] = list;
  return v;
}

std::string parse_error_of(const std::string& text) {
  try {
    parse_json(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Json, PrettyAndCompactTextParseBackToTheSameValue) {
  const JsonValue v = sample();
  for (const int indent : {0, 2, 4}) {
    const JsonValue back = parse_json(to_json(v, indent));
    EXPECT_EQ(back, v) << to_json(v, indent);
  }
  const JsonValue back = parse_json(to_json(v));
  ASSERT_EQ(back.members().size(), v.members().size());
  EXPECT_EQ(back.members()[0].first, "zeta");
  EXPECT_EQ(back.members()[1].first, "alpha");
  EXPECT_EQ(back.at("alpha").as_number(), 1.0 / 3.0) << "every bit of the double survives";
  EXPECT_TRUE(std::signbit(back.at("negative_zero").as_number()));
  EXPECT_EQ(back.at("tiny").as_number(), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(back.at("list")[4].at("deep").at("deeper").as_number(), -2.5e-8);
}

TEST(Json, NumbersUseTheShortestExactForm) {
  EXPECT_EQ(to_json(JsonValue(0.1)), "0.1");
  EXPECT_EQ(to_json(JsonValue(3)), "3");
  EXPECT_EQ(to_json(JsonValue(-0.0)), "-0");
  EXPECT_EQ(to_json(JsonValue(1e300)), "1e+300");
  EXPECT_EQ(to_json(JsonValue(1.0 / 3.0)), "0.3333333333333333");   // 16 digits suffice
  EXPECT_EQ(to_json(JsonValue(0.1 + 0.2)), "0.30000000000000004");  // 17 are needed
}

TEST(Json, StringsAreEscaped) {
  EXPECT_EQ(to_json(JsonValue("a\"b\\c\nd\te\x01")), R"("a\"b\\c\nd\te\u0001")");
  EXPECT_EQ(to_json(JsonValue("caf\xc3\xa9")), "\"caf\xc3\xa9\"") << "UTF-8 passes through";
  JsonValue key_needs_escape;
  key_needs_escape["a\"b"] = 1;
  EXPECT_EQ(to_json(key_needs_escape, 0), R"({"a\"b":1})");
}

TEST(Json, NonFiniteNumbersAreWrittenAsNull) {
  EXPECT_EQ(to_json(JsonValue(std::numeric_limits<double>::quiet_NaN())), "null");
  EXPECT_EQ(to_json(JsonValue(std::numeric_limits<double>::infinity())), "null");
  JsonValue v;
  v["error"] = -std::numeric_limits<double>::infinity();
  v["ok"] = 1.5;
  EXPECT_EQ(to_json(v, 0), R"({"error":null,"ok":1.5})");
  EXPECT_TRUE(parse_json(to_json(v)).at("error").is_null());
}

TEST(Json, ParserReadsStandardJson) {
  const JsonValue v = parse_json(" { \"a\" : [ 1 , -2.5e3 , true , null ] ,\n\"b\":\"\\u00e9\\ud83d\\ude00\\/\" } ");
  EXPECT_EQ(v.at("a").size(), 4u);
  EXPECT_EQ(v.at("a")[1].as_number(), -2500.0);
  EXPECT_TRUE(v.at("a")[2].as_bool());
  EXPECT_TRUE(v.at("a")[3].is_null());
  EXPECT_EQ(v.at("b").as_string(), "\xc3\xa9\xf0\x9f\x98\x80/");
  EXPECT_EQ(parse_json("0").as_number(), 0.0);
  EXPECT_EQ(parse_json("[]").size(), 0u);
  EXPECT_EQ(parse_json("{}").size(), 0u);
}

TEST(Json, ParserRejectsMalformedTextWithLineAndColumn) {
  EXPECT_NE(parse_error_of("[1,]").find("line 1, column 4"), std::string::npos) << parse_error_of("[1,]");
  EXPECT_NE(parse_error_of("{\n\"a\": 1,\n\"b\" 2}").find("line 3"), std::string::npos);
  EXPECT_NE(parse_error_of("01"), "") << "leading zeros are not JSON";
  EXPECT_NE(parse_error_of("1."), "");
  EXPECT_NE(parse_error_of(".5"), "");
  EXPECT_NE(parse_error_of("NaN"), "");
  EXPECT_NE(parse_error_of("\"unterminated"), "");
  EXPECT_NE(parse_error_of("\"raw\nline break\""), "");
  EXPECT_NE(parse_error_of("\"bad \\x escape\""), "");
  EXPECT_NE(parse_error_of("\"\\ud83d alone\""), "");
  EXPECT_NE(parse_error_of("[1] 2"), "");
  EXPECT_NE(parse_error_of("tru"), "");
  EXPECT_NE(parse_error_of(""), "");
  EXPECT_NE(parse_error_of(std::string(2000, '[') + std::string(2000, ']')), "") << "nesting limit";
}

TEST(Json, AccessorsReportWrongKindsAndMissingKeys) {
  const JsonValue v = sample();
  EXPECT_THROW(v.at("count").as_string(), Error);
  EXPECT_THROW(v.at("list")[99], Error);
  try {
    v.at("missing");
    ADD_FAILURE() << "a missing key was found";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("\"zeta\""), std::string::npos) << e.what();
  }
  EXPECT_TRUE(v.contains("yes"));
  EXPECT_FALSE(v.contains("maybe"));
  JsonValue overwritten = sample();
  overwritten["zeta"] = 7;  // keeps its position
  EXPECT_EQ(overwritten.members()[0].first, "zeta");
  EXPECT_EQ(overwritten.members()[0].second.as_number(), 7.0);
}

TEST(Json, FileIsWrittenAtomicallyAndReadsBack) {
  const std::string dir = std::string(ISPG_BINARY_DIR) + "/test_json_files";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/summary.json";
  write_json_file(path, sample());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(read_json_file(path), sample());
  // Replacing keeps a complete file at every moment; the new content wins.
  JsonValue replacement;
  replacement["replaced"] = true;
  write_json_file(path, replacement);
  EXPECT_EQ(read_json_file(path), replacement);
  std::ofstream(dir + "/broken.json") << "{\"a\": ";
  try {
    read_json_file(dir + "/broken.json");
    ADD_FAILURE() << "a truncated file parsed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos) << e.what();
  }
}
