// What every track reader's fuzz target checks (fuzz_track.cpp for CSV, fuzz_nmea.cpp,
// fuzz_gpx.cpp), aborting on a violation: the reader either refuses the input with a one-line
// TrackError, or returns at least two samples whose times start at 0 and strictly increase, with
// finite speed >= 0 and course and a latitude NaN or within the poles; and such samples always
// make a track manoeuvre (track_manoeuvre accepts them, latitudes too) whose inputs are finite at
// every sample.
#pragma once

#include "gyrobench/models/manoeuvre.hpp"
#include "gyrobench/tracks/track.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace fuzz_track {

inline void require(bool ok) {
  if (!ok) std::abort();
}

inline int check(const uint8_t* data, size_t size, const char* name,
                 const gyro::tracks::Options& options = gyro::tracks::Options{}) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gyro::tracks::Track track;
  try {
    track = gyro::tracks::parse_track(text, name, options);
  } catch (const gyro::tracks::TrackError& e) {
    for (const char* c = e.what(); *c; ++c) require(*c != '\n' && *c != '\r');
    return 0;
  }
  const auto& s = track.samples;
  require(s.size() >= 2 && s.size() == track.summary.samples && s[0].t == 0);
  std::vector<double> t, v, c, lat;
  for (std::size_t i = 0; i < s.size(); ++i) {
    require(std::isfinite(s[i].t) && std::isfinite(s[i].speed) && s[i].speed >= 0 && std::isfinite(s[i].course));
    require(std::isnan(s[i].latitude) || std::abs(s[i].latitude) <= M_PI / 2 + 1e-12);
    if (i) require(s[i].t > s[i - 1].t);
    t.push_back(s[i].t);
    v.push_back(s[i].speed);
    c.push_back(s[i].course);
    lat.push_back(s[i].latitude);
  }
  const auto m = gyro::track_manoeuvre(t, v, c, lat);
  for (double ti : t) {
    const gyro::InputSample in = m->at(ti);
    require(std::isfinite(in.v) && std::isfinite(in.omega) && std::isfinite(in.psi));
  }
  return 0;
}

}  // namespace fuzz_track
