#include "gyrobench/verification/json_reader.hpp"

#include <cmath>
#include <cstdio>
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
          JsonValue member = value();
          v.object.push_back(JsonMember{std::move(k), std::move(member)});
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

  // One multi-byte UTF-8 sequence starting at t_[i_], copied to out; malformed, overlong,
  // surrogate or out-of-range sequences are refused.
  void utf8_sequence(std::string& out) {
    const auto b0 = static_cast<unsigned char>(t_[i_]);
    int len = 0;
    unsigned cp = 0, min = 0;
    if (b0 >= 0xC2 && b0 <= 0xDF) { len = 2; cp = b0 & 0x1F; min = 0x80; }
    else if (b0 >= 0xE0 && b0 <= 0xEF) { len = 3; cp = b0 & 0x0F; min = 0x800; }
    else if (b0 >= 0xF0 && b0 <= 0xF4) { len = 4; cp = b0 & 0x07; min = 0x10000; }
    else fail("malformed UTF-8 in a string");
    if (i_ + static_cast<std::size_t>(len) > t_.size()) fail("truncated UTF-8 in a string");
    for (int k = 1; k < len; ++k) {
      const auto b = static_cast<unsigned char>(t_[i_ + static_cast<std::size_t>(k)]);
      if ((b & 0xC0) != 0x80) fail("malformed UTF-8 in a string");
      cp = (cp << 6) | (b & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp < 0xE000)) fail("malformed UTF-8 in a string");
    out.append(t_.substr(i_, static_cast<std::size_t>(len)));
    i_ += static_cast<std::size_t>(len);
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
      const char c = t_[i_];
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20) fail("a control character in a string (RFC 8259 requires it escaped)");
      if (u >= 0x80) {
        utf8_sequence(out);
        continue;
      }
      ++i_;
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
          if (cp >= 0xDC00 && cp < 0xE000) fail("an unpaired low surrogate in a \\u escape");
          if (cp >= 0xD800 && cp < 0xDC00) {  // must be the first half of a pair
            if (!eat("\\u")) fail("an unpaired high surrogate in a \\u escape");
            const unsigned lo = hex4();
            if (lo < 0xDC00 || lo >= 0xE000) fail("an unpaired high surrogate in a \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          append_utf8(out, cp);
          break;
        }
        default: {
          // The message stays one printable line whatever the byte.
          const auto u = static_cast<unsigned char>(e);
          char shown[8];
          std::snprintf(shown, sizeof shown, u >= 0x20 && u < 0x7f ? "%c" : "\\x%02X", u);
          fail(std::string("bad escape '\\") + shown + "'");
        }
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
