// One NMEA 0183 sentence's text (NMEA 0183 v4.11 §5.2-5.3): where it starts and ends in a line,
// its fields and checksum, and the field types the reader uses (time of day, date, latitude and
// longitude, numbers).  Private to tracks/ (nmea.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace gyro::tracks::detail {

struct Fields {
  std::array<std::string_view, 24> f;
  std::size_t n = 0;
  std::string_view operator[](std::size_t i) const { return i < n ? f[i] : std::string_view(); }
};

// Where a sentence is in a line, as gpsd frames it: it ends the line in *hh (blanks and CRs may
// follow) and starts at the last '$' or '!' before that '*' that an address follows (two or
// more letters or digits, then ','), so binary noise, a doubled '$' and a tag block before it
// are passed over.  start npos: no sentence (noise); star npos: a sentence without a checksum.
// With a checksum, start is the first '$' or '!': split() finds a later one in the same pass
// as the fields (a line that is one sentence, most lines, is read once).
struct Frame {
  std::size_t start = std::string_view::npos, star = std::string_view::npos;
};
Frame frame(std::string_view line);

// The fields of `body` (between '$' and '*') into `out`, and the XOR of its bytes; `restart` the
// position after the last '$' or '!' in it (0: none), where the sentence really starts.
unsigned split(std::string_view body, Fields& out, std::size_t& restart);
// A hexadecimal digit's value, or -1.
int hex(char c);
// A whole decimal number (no sign but its own, no hex, no inf), or nullopt.
std::optional<double> num(std::string_view s);
// hhmmss or hhmmss.sss as seconds of the day, correctly rounded; nullopt if malformed.
std::optional<double> time_of_day(std::string_view s);
// ddmm.mmm (latitude, N or S) or dddmm.mmm (longitude, E or W) as radians; nullopt if malformed.
std::optional<double> angle(std::string_view v, std::string_view hemi, bool lon);

}  // namespace gyro::tracks::detail
