// One NMEA 0183 sentence's text (nmea_sentence.hpp).
#include "nmea_sentence.hpp"

#include "rules.hpp"

#include <algorithm>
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

// The last '$' or '!' at or before `from` that an address follows, or npos.  A loop, not
// find_last_of: that calls memchr once a character (a third of the reader's time).
std::size_t last_start(std::string_view l, std::size_t from) {
  for (std::size_t i = std::min(from + 1, l.size()); i-- > 0;)
    if ((l[i] == '$' || l[i] == '!') && address_at(l, i)) return i;
  return std::string_view::npos;
}

}  // namespace

Frame frame(std::string_view l) {
  Frame f;
  std::size_t end = l.size();
  while (end > 0 && (l[end - 1] == ' ' || l[end - 1] == '\t' || l[end - 1] == '\r')) --end;
  if (end == 0) return f;
  if (end >= 4 && l[end - 3] == '*' && hex(l[end - 2]) >= 0 && hex(l[end - 1]) >= 0) {
    f.star = end - 3;
    // The first '$' or '!' (split finds a later one); if no address follows it, the last.
    std::size_t i = 0;
    while (i < f.star && l[i] != '$' && l[i] != '!') ++i;
    if (i == f.star) return f;
    f.start = address_at(l, i) ? i : last_start(l, f.star);
    return f;
  }
  // No checksum at the end: the last start of a sentence, if any, is one without a checksum.
  f.start = last_start(l, end - 1);
  return f;
}

// The fields of `body` (between '$' and '*') and the XOR of its bytes, in one pass.
unsigned split(std::string_view body, Fields& out, std::size_t& restart) {
  out.n = 0;
  restart = 0;
  unsigned x = 0;
  std::size_t from = 0;
  const char* p = body.data();
  for (std::size_t i = 0; i < body.size(); ++i) {
    const char c = p[i];
    x ^= static_cast<unsigned char>(c);
    if (c > ',') continue;  // letters, digits, '.', '-': the most of a sentence ('!' '$' ',' are below)
    if (c == '$' || c == '!') restart = i + 1;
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
