// A minimal streaming JSON writer: objects, arrays, strings, finite numbers.  A non-finite
// number is a bug upstream, so it throws instead of printing NaN.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace gyro {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& os, bool pretty = true) : os_(os), pretty_(pretty) {}
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(double v);
  JsonWriter& value(long v);
  JsonWriter& value(int v) { return value(static_cast<long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& null();
  JsonWriter& array(const std::vector<double>& v);
  JsonWriter& array(const std::vector<std::string>& v);
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }

 private:
  void before_value();
  void write_string(std::string_view s);
  void newline();
  std::ostream& os_;
  bool pretty_;
  std::vector<bool> first_;  // per open container: no element yet
  bool after_key_ = false;
};

}  // namespace gyro
