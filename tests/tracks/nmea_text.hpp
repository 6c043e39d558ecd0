// NMEA 0183 sentences built for the reader's tests (test_nmea.cpp, test_nmea_clock.cpp): each
// with its checksum, the XOR of the bytes between '$' and '*', so a test changes one thing at a
// time; and the log read as "log.nmea".
#pragma once

#include "gyrobench/tracks/track.hpp"

#include <fmt/format.h>

#include <numbers>
#include <string>

namespace nmea_text {

inline std::string nmea(const std::string& body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  return fmt::format("${}*{:02X}\n", body, x);
}

// An RMC at 60° N 5° E: time hhmmss[.sss], SOG in knots, COG in degrees (empty: none).
inline std::string rmc(const std::string& time, double sog_kn, const std::string& cog,
                       const std::string& date = "181226", const std::string& talker = "GP",
                       const std::string& status = "A") {
  return nmea(fmt::format("{}RMC,{},{},6000.000,N,00500.000,E,{},{},{},,,A", talker, time, status, sog_kn, cog, date));
}

inline gyro::tracks::Track read(const std::string& text, const gyro::tracks::Options& o = gyro::tracks::Options{}) {
  return gyro::tracks::parse_track(text, "log.nmea", o);
}

inline constexpr double kKnot = 1852.0 / 3600.0;
inline constexpr double kDeg = std::numbers::pi / 180;

}  // namespace nmea_text
