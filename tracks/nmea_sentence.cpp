// One NMEA 0183 sentence's text (nmea_sentence.hpp).
#include "nmea_sentence.hpp"

#include "rules.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace gyro::tracks::detail {

namespace {

// An address at l[i]: two or more upper-case letters or digits after it, then a comma.
bool address_at(std::string_view l, std::size_t i) {
  std::size_t j = i + 1;
  while (j < l.size() && ((l[j] >= 'A' && l[j] <= 'Z') || (l[j] >= '0' && l[j] <= '9'))) ++j;
  return j - i - 1 >= 2 && j < l.size() && l[j] == ',';
}
}  // namespace

Frame frame(std::string_view l) {
  Frame f;
  const std::size_t end = l.find_last_not_of(" \t\r");
  if (end == std::string_view::npos) return f;
  if (end >= 3 && l[end - 2] == '*' && hex(l[end - 1]) >= 0 && hex(l[end]) >= 0) {
    f.star = end - 2;
    const std::size_t s = l.find_last_of("$!", f.star);
    if (s != std::string_view::npos && address_at(l, s)) f.start = s;
    return f;
  }
  // No checksum at the end: the last start of a sentence, if any, is one without a checksum.
  std::size_t s = l.find_last_of("$!");
  while (s != std::string_view::npos && !address_at(l, s))
    s = s == 0 ? std::string_view::npos : l.find_last_of("$!", s - 1);
  f.start = s;
  return f;
}

// The fields of `body` (between '$' and '*') and the XOR of its bytes, in one pass.
unsigned split(std::string_view body, Fields& out) {
  out.n = 0;
  unsigned x = 0;
  std::size_t from = 0;
  const char* p = body.data();
  for (std::size_t i = 0; i < body.size(); ++i) {
    const char c = p[i];
    x ^= static_cast<unsigned char>(c);
    if (c == ',') {
      if (out.n < out.f.size()) out.f[out.n++] = body.substr(from, i - from);
      from = i + 1;
    }
  }
  if (out.n < out.f.size()) out.f[out.n++] = body.substr(from);
  return x;
}

std::optional<double> num(std::string_view s) {
  if (s.empty()) return std::nullopt;
  double x = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// hhmmss or hhmmss.sss as seconds of the day.  The seconds are (ss·10^n + fraction)/10^n, one
// division of two exact integers, so correctly rounded: the double from_chars would give.
std::optional<double> time_of_day(std::string_view s) {
  if (s.size() < 6 || (s.size() > 6 && s[6] != '.') || s.size() > 16) return std::nullopt;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (i != 6 && (s[i] < '0' || s[i] > '9')) return std::nullopt;
  const int h = (s[0] - '0') * 10 + (s[1] - '0'), m = (s[2] - '0') * 10 + (s[3] - '0');
  std::uint64_t num = static_cast<std::uint64_t>((s[4] - '0') * 10 + (s[5] - '0')), den = 1;
  for (std::size_t i = 7; i < s.size(); ++i) num = num * 10 + static_cast<std::uint64_t>(s[i] - '0'), den *= 10;
  const double sec = static_cast<double>(num) / static_cast<double>(den);
  if (h > 23 || m > 59 || !(sec < 61)) return std::nullopt;
  return h * 3600.0 + m * 60.0 + sec;
}

// ddmm.mmm (latitude, hemisphere N or S) or dddmm.mmm (longitude, E or W) as radians.
std::optional<double> angle(std::string_view v, std::string_view hemi, bool lon) {
  const auto x = num(v);
  const char* plus = lon ? "E" : "N";
  const char* minus = lon ? "W" : "S";
  if (!x || !(*x >= 0) || (hemi != plus && hemi != minus)) return std::nullopt;
  const double deg = std::floor(*x / 100), min = *x - 100 * deg;
  if (min >= 60 || deg + min / 60 > (lon ? 180 : 90)) return std::nullopt;
  return (hemi == minus ? -1 : 1) * (deg + min / 60) * kDegree;
}

}  // namespace gyro::tracks::detail
