#include "json_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace gyro {

const JsonValue* JsonValue::find(std::string_view key) const {
  if (type != Type::object) return nullptr;
  for (const auto& [k, v] : object)
    if (k == key) return &v;
  return nullptr;
}

std::string JsonValue::str(std::string_view key, std::string fallback) const {
  const JsonValue* v = find(key);
  return v && v->type == Type::string ? v->string : fallback;
}

double JsonValue::num(std::string_view key, double fallback) const {
  const JsonValue* v = find(key);
  return v && v->type == Type::number ? v->number : fallback;
}

namespace {

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  JsonValue document() {
    JsonValue v = value();
    skip_ws();
    if (i_ != t_.size()) fail("unexpected text after the JSON value");
    return v;
  }

 private:
  std::string_view t_;
  std::size_t i_ = 0;
  int depth_ = 0;

  [[noreturn]] void fail(const std::string& what) const {
    std::size_t line = 1, col = 1;
    for (std::size_t k = 0; k < i_ && k < t_.size(); ++k) {
      if (t_[k] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw JsonError("line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + what);
  }

  void skip_ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) ++i_;
  }

  bool eat(std::string_view word) {
    if (t_.substr(i_, word.size()) != word) return false;
    i_ += word.size();
    return true;
  }

  void expect(char c) {
    skip_ws();
    if (i_ >= t_.size() || t_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }

  JsonValue value() {
    skip_ws();
    if (i_ >= t_.size()) fail("unexpected end of input");
    if (++depth_ > 200) fail("nested too deeply");
    JsonValue v;
    const char c = t_[i_];
    if (c == '{') {
      v.type = JsonValue::Type::object;
      ++i_;
      skip_ws();
      if (i_ < t_.size() && t_[i_] == '}') {
        ++i_;
      } else {
        for (;;) {
          skip_ws();
          if (i_ >= t_.size() || t_[i_] != '"') fail("expected a member name");
          std::string k = string();
          expect(':');
          v.object.emplace_back(std::move(k), value());
          skip_ws();
          if (i_ < t_.size() && t_[i_] == ',') { ++i_; continue; }
          expect('}');
          break;
        }
      }
    } else if (c == '[') {
      v.type = JsonValue::Type::array;
      ++i_;
      skip_ws();
      if (i_ < t_.size() && t_[i_] == ']') {
        ++i_;
      } else {
        for (;;) {
          v.array.push_back(value());
          skip_ws();
          if (i_ < t_.size() && t_[i_] == ',') { ++i_; continue; }
          expect(']');
          break;
        }
      }
    } else if (c == '"') {
      v.type = JsonValue::Type::string;
      v.string = string();
    } else if (eat("true")) {
      v.type = JsonValue::Type::boolean;
      v.boolean = true;
    } else if (eat("false")) {
      v.type = JsonValue::Type::boolean;
    } else if (eat("null")) {
      v.type = JsonValue::Type::null;
    } else {
      v.type = JsonValue::Type::number;
      v.number = number();
    }
    --depth_;
    return v;
  }

  double number() {
    // Google Benchmark's non-finite statistics.
    if (eat("NaN") || eat("nan") || eat("-nan") || eat("-NaN")) return std::numeric_limits<double>::quiet_NaN();
    if (eat("Infinity") || eat("inf")) return std::numeric_limits<double>::infinity();
    if (eat("-Infinity") || eat("-inf")) return -std::numeric_limits<double>::infinity();
    const std::size_t start = i_;
    if (i_ < t_.size() && (t_[i_] == '-' || t_[i_] == '+')) ++i_;
    while (i_ < t_.size() && (std::isdigit(static_cast<unsigned char>(t_[i_])) || t_[i_] == '.' || t_[i_] == 'e' ||
                              t_[i_] == 'E' || t_[i_] == '-' || t_[i_] == '+'))
      ++i_;
    const std::string s(t_.substr(start, i_ - start));
    if (s.empty()) fail("unexpected character");
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) {
      i_ = start;
      fail("malformed number '" + s + "'");
    }
    return x;
  }

  void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  unsigned hex4() {
    if (i_ + 4 > t_.size()) fail("truncated \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = t_[i_++];
      v <<= 4;
      if (h >= '0' && h <= '9') v |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f') v |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F') v |= static_cast<unsigned>(h - 'A' + 10);
      else fail("bad \\u escape");
    }
    return v;
  }

  std::string string() {
    ++i_;  // the opening quote
    std::string out;
    while (i_ < t_.size() && t_[i_] != '"') {
      const char c = t_[i_++];
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= t_.size()) break;
      const char e = t_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00 && eat("\\u")) {  // a surrogate pair
            const unsigned lo = hex4();
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          append_utf8(out, cp);
          break;
        }
        default: fail(std::string("bad escape '\\") + e + "'");
      }
    }
    if (i_ >= t_.size()) fail("unterminated string");
    ++i_;  // the closing quote
    return out;
  }
};

}  // namespace

JsonValue parse_json(std::string_view text) { return Parser(text).document(); }

}  // namespace gyro
