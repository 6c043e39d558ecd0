// libFuzzer target: the recorded-track reader (parse_track_csv, spec.cpp) alone,
// seeded with the shipped tracks.  Properties checked (abort on violation): the reader either
// refuses the input with a one-line CaseFileError, or returns at least two samples with strictly
// increasing, finite times and finite speed >= 0 and course; and such samples always make a
// track manoeuvre (track_manoeuvre accepts them) whose inputs are finite at every sample.
#include "gyrobench/casefile/case_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<gyro::TrackSample> track;
  try {
    track = gyro::parse_track_csv(text, "fuzz.csv");
  } catch (const gyro::CaseFileError& e) {
    for (const char* c = e.what(); *c; ++c) require(*c != '\n' && *c != '\r');
    return 0;
  }
  require(track.size() >= 2);
  std::vector<double> t, v, c;
  for (std::size_t i = 0; i < track.size(); ++i) {
    require(std::isfinite(track[i].t) && std::isfinite(track[i].speed) && track[i].speed >= 0 &&
            std::isfinite(track[i].course));
    if (i) require(track[i].t > track[i - 1].t);
    t.push_back(track[i].t);
    v.push_back(track[i].speed);
    c.push_back(track[i].course);
  }
  const auto m = gyro::track_manoeuvre(t, v, c);
  for (double ti : t) {
    const gyro::InputSample in = m->at(ti);
    require(std::isfinite(in.v) && std::isfinite(in.omega) && std::isfinite(in.psi));
  }
  return 0;
}
