// The JSON other tools read: exact output for a small document, escaping, and the refusal to
// write NaN.
#include "verification/json_writer.hpp"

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
