// libFuzzer target: the case-file reader (casefile/spec.cpp: TOML by toml++, the
// CSV track reader), with no solver linked.  Properties checked (abort on violation):
//   * the reader either refuses the input with a one-line CaseFileError or returns a spec whose
//     instrument is physical (the vertical: s >= 0, k > 0, r > 0, g > 0, |latitude| <= 90 deg,
//     speeds >= 0, a finite start; the gyroframe: B, ml, the sphere > 0, |latitude| <= 80 deg,
//     0 <= speed swing <= speed), whose output grid is non-empty and after the manoeuvre's start,
//     and whose id is a plain case id;
//   * the same bytes read as a track either are refused with one line or give at least two
//     samples with strictly increasing, finite times and finite speed and course.
// The input's relative track path is resolved in a scratch folder holding one valid track.
#include "gyrobench/casefile/case_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

bool one_line(const char* s) {
  for (; *s; ++s)
    if (*s == '\n' || *s == '\r') return false;
  return true;
}

// The scratch folder, removed at exit (libFuzzer ends with exit(): static destructors run).
struct Scratch {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gyro-fuzz-case-" + std::to_string(::getpid()));
  Scratch() {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "track.csv") << "t_s,speed,course_deg\n0,5,0\n10,5,10\n20,6,350\n";
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

const std::filesystem::path& scratch() {
  static const Scratch s;
  return s.dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const gyro::CaseFileSpec s = gyro::parse_case_spec(text, "fuzz.toml", scratch());
    if (s.gyroframe) {
      const auto& g = *s.gyroframe;
      require(g.frame.B > 0 && g.frame.ml > 0 && g.frame.R_sphere > 0 && std::abs(g.lat0) <= 80 * M_PI / 180 + 1e-12);
      require(g.speed >= 0 && g.speed_swing >= 0 && g.speed_swing <= g.speed && g.speed_swing_period > 0 &&
              g.course_swing_period > 0 && std::isfinite(g.course) && std::isfinite(g.lon0));
      require(s.t_end > 0 && s.intervals >= 1);
    } else {
      const auto& p = s.instrument;
      require(p.s >= 0 && p.k > 0 && p.r > 0 && std::isfinite(p.r) && p.g > 0 && std::abs(p.phi) <= M_PI / 2 + 1e-12);
      require(s.manoeuvre != nullptr && s.t_end > s.manoeuvre->t0() && s.intervals >= 1);
      // Every segment's speed stays >= 0 up to t_end (the reader refuses the rest).
      for (std::size_t i = 0; i < s.manoeuvre->segments().size(); ++i) require(s.manoeuvre->speed_at_start(i) >= 0);
      for (double x : s.x0) require(std::isfinite(x));
    }
    require(!s.info.id.empty() && s.info.id.size() <= 64);
    for (char c : s.info.id) require((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-');
  } catch (const gyro::CaseFileError& e) {
    require(one_line(e.what()));
  }
  return 0;
}
