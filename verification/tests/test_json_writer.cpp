// The JSON other tools read: exact output for a small document, escaping, and the refusal to
// write NaN.  And the reader of the JSON other tools write (Google Benchmark's result files):
// what the writer writes reads back the same, malformed input is refused with its position.
#include "gyrobench/verification/json_reader.hpp"
#include "gyrobench/verification/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using gyro::JsonWriter;

TEST(JsonWriter, CompactDocumentIsExact) {
  std::ostringstream os;
  JsonWriter w(os, false);
  w.begin_object().field("case", "r3").key("times").array(std::vector<double>{0, 0.5});
  w.key("nested").begin_array().begin_object().field("n", 3L).end_object().null().end_array();
  w.field("ok", true).end_object();
  EXPECT_EQ(os.str(), R"({"case":"r3","times":[0,0.5],"nested":[{"n":3},null],"ok":true})");
}

TEST(JsonWriter, PrettyDocumentHasNoStrayCommas) {
  std::ostringstream os;
  JsonWriter w(os, true);
  w.begin_object().field("a", 1L).field("b", "x").key("c").begin_object().end_object().end_object();
  EXPECT_EQ(os.str(), "{\n  \"a\": 1,\n  \"b\": \"x\",\n  \"c\": {}\n}");
}

TEST(JsonWriter, EscapesStrings) {
  std::ostringstream os;
  JsonWriter(os, false).value("a\"b\\c\nd\x01");
  EXPECT_EQ(os.str(), R"("a\"b\\c\nd\u0001")");
}

TEST(JsonWriter, RefusesNonFinite) {
  std::ostringstream os;
  JsonWriter w(os, false);
  EXPECT_THROW(w.value(std::nan("")), std::runtime_error);
  EXPECT_THROW(w.value(INFINITY), std::runtime_error);
}

TEST(JsonWriter, DoublesRoundTrip) {
  std::ostringstream os;
  JsonWriter(os, false).value(0.1);
  EXPECT_EQ(std::stod(os.str()), 0.1);
}

// Writer to reader: every type, nesting, escapes (including a \u escape the writer emits) and
// a double that needs all 17 digits.
TEST(JsonReader, ReadsWhatTheWriterWrites) {
  std::ostringstream os;
  JsonWriter w(os, true);
  w.begin_object().field("name", "wp/r4-rolling/dopri5/rtol=1e-08").field("x", 0.1 + 0.2).field("n", -3L);
  w.field("text", "a\"b\\c\nd\x01").field("t", true).field("f", false).key("z").null();
  w.key("list").begin_array().value(1.5e-300).begin_object().end_object().begin_array().end_array().end_array();
  w.end_object();
  const gyro::JsonValue v = gyro::parse_json(os.str());
  ASSERT_EQ(v.type, gyro::JsonValue::Type::object);
  EXPECT_EQ(v.str("name"), "wp/r4-rolling/dopri5/rtol=1e-08");
  EXPECT_EQ(v.num("x", 0), 0.1 + 0.2);  // exact: the writer prints round-trip digits
  EXPECT_EQ(v.num("n", 0), -3);
  EXPECT_EQ(v.str("text"), "a\"b\\c\nd\x01");
  EXPECT_TRUE(v.find("t")->boolean);
  EXPECT_EQ(v.find("f")->type, gyro::JsonValue::Type::boolean);
  EXPECT_FALSE(v.find("f")->boolean);
  EXPECT_EQ(v.find("z")->type, gyro::JsonValue::Type::null);
  const auto* list = v.find("list");
  ASSERT_NE(list, nullptr);
  ASSERT_EQ(list->array.size(), 3u);
  EXPECT_EQ(list->array[0].number, 1.5e-300);
  EXPECT_EQ(list->array[1].type, gyro::JsonValue::Type::object);
  EXPECT_EQ(list->array[2].type, gyro::JsonValue::Type::array);
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_EQ(v.num("name", 7), 7);  // a member of another type gives the fallback
}

// Google Benchmark writes NaN for the CV of a counter whose mean is 0; UTF-16 surrogate pairs
// are legal JSON.
TEST(JsonReader, NonFiniteNumbersAndUnicode) {
  const auto v = gyro::parse_json(R"({"a": NaN, "b": -nan, "c": Infinity, "d": -Infinity, "s": "\u00e9\ud83d\ude00"})");
  EXPECT_TRUE(std::isnan(v.num("a", 0)));
  EXPECT_TRUE(std::isnan(v.num("b", 0)));
  EXPECT_EQ(v.num("c", 0), INFINITY);
  EXPECT_EQ(v.num("d", 0), -INFINITY);
  EXPECT_EQ(v.str("s"), "\xc3\xa9\xf0\x9f\x98\x80");
}

// Each malformed input is refused, and the message says where.
TEST(JsonReader, RefusesMalformedInputWithPosition) {
  for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "{\"a\":1,}", "\"open", "[1 2]", "01x", "{} {}", "[\"\\q\"]", "tru"}) {
    EXPECT_THROW(gyro::parse_json(bad), gyro::JsonError) << bad;
  }
  try {
    gyro::parse_json("{\n  \"a\": [1,\n  2,, 3]\n}");
    FAIL() << "accepted a double comma";
  } catch (const gyro::JsonError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

// What the reader refuses, each a named edge case of the --bench campaign (issue #11, item 11):
// it once wrote invalid UTF-8 into index.md for "\ud800\u0041" and took raw control bytes.
TEST(JsonReader, RefusesInvalidText) {
  const char* bad[] = {
      "[\"\\ud800\\u0041\"]",   // a high surrogate followed by a non-surrogate
      "[\"\\ud800\"]",          // a lone high surrogate at the end
      "[\"\\udc00\"]",          // a lone low surrogate
      "[\"a\x01b\"]",           // a raw control byte (RFC 8259: must be escaped)
      "[\"a\nb\"]",             // a raw newline inside a string
      "[\"\xC3\"]",             // a truncated two-byte sequence
      "[\"\xC0\xAF\"]",         // an overlong encoding of '/'
      "[\"\xED\xA0\x80\"]",     // a surrogate encoded directly in UTF-8
      "[\"\xF4\x90\x80\x80\"]", // beyond U+10FFFF
      "[\"\\q\"]",              // an unknown escape
  };
  for (const char* text : bad) EXPECT_THROW((void)gyro::parse_json(text), gyro::JsonError) << text;
  // A message names the offending byte on one line, whatever it is.
  try {
    (void)gyro::parse_json("[\"\\\n\"]");
    ADD_FAILURE() << "a backslash-newline escape was accepted";
  } catch (const gyro::JsonError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  // Valid text passes unchanged: a pair for U+1F600, two- and three-byte sequences.
  const gyro::JsonValue v = gyro::parse_json("[\"\\ud83d\\ude00 caf\xC3\xA9 \xE2\x82\xAC\"]");
  EXPECT_EQ(v.array.at(0).string, "\xF0\x9F\x98\x80 caf\xC3\xA9 \xE2\x82\xAC");
}
