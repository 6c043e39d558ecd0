// A small JSON reader: enough for the files gyrobench consumes (Google Benchmark's
// --benchmark_out), which carry objects, arrays, strings, numbers, booleans and null.  Numbers
// Google Benchmark writes for undefined statistics (NaN, Infinity, -nan) are read as NaN/inf.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gyro {

class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JsonMember;

struct JsonValue {
  enum class Type { null, boolean, number, string, array, object };
  Type type = Type::null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<JsonMember> object;  // in file order (a vector of a type completed below: C++17)

  // The member `key` of an object, or nullptr (also for a non-object).
  const JsonValue* find(std::string_view key) const;
  // The member as a string / number, or `fallback` when absent or of another type.
  std::string str(std::string_view key, std::string fallback = {}) const;
  double num(std::string_view key, double fallback) const;
};

struct JsonMember {
  std::string first;
  JsonValue second;
};

// Strings come back as valid UTF-8: a raw byte below 0x20 (invalid JSON: RFC 8259 requires it
// escaped), an unpaired surrogate or a malformed UTF-8 sequence is refused.  An escaped control
// character (\n, \u0001) is valid JSON and is decoded as it is: a caller that puts a string into
// a file name, a page or a plot label checks or cleans it (the --bench reader does both).
// Throws JsonError ("line L, column C: what") on malformed input.
JsonValue parse_json(std::string_view text);

}  // namespace gyro
