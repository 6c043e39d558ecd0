// A user's own instrument and manoeuvre as a case: a TOML case file (toml++, Debian
// libtomlplusplus-dev) describing Roitenberg's vertical (2.12), the Earth it runs on, the
// manoeuvre (segments, or a recorded track: NMEA 0183, GPX or CSV, gyrobench/tracks), the initial state and the output
// times — or Ishlinsky's gyroframe (Merkin (5.1)) on the ellipsoid on a smooth motion.
//
// The vertical is piecewise LTI with polynomial inputs for any such manoeuvre (speed and course
// linear between a track's samples), so the exact propagator (expm) is this case's reference:
// it is not judged against itself, every other solver is judged against it under verify's rules.
// The gyroframe is nonlinear: its reference is two high-order solvers of different families at a
// tight tolerance (fehlberg78 and bulirsch_stoer at rtol 1e-13), their largest disagreement the
// reference's own uncertainty, which verify adds to every bound (no solver is judged more
// tightly than the reference is known).
//
// Every key is documented in docs/case-files.md.  Bad input is one
// line naming the file, the line and column, and the problem: an unknown key (with the nearest
// valid one), a missing key, a wrong type, a non-physical value, a track that cannot be read.
#pragma once

#include "gyrobench/models/gyroframe.hpp"
#include "gyrobench/models/manoeuvre.hpp"
#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/tracks/track.hpp"
#include "gyrobench/verify/case.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gyro {

// A case file (or its track) that cannot be used: exit 2 with this one-line message.
class CaseFileError : public CaseInputError {
 public:
  using CaseInputError::CaseInputError;
};

// Ishlinsky's gyroframe (Merkin (1963) §5, (5.1)) as a case file gives it: the frame and its
// moments ((5.3) Merkin's, (5.4) Ishlinsky's), the ellipsoid, the start, and a smooth motion —
// speed v0 + A sin(2πt/Tv), heading χ0 + C sin(2πt/Tc) (Merkin's moments need v'', so the
// motion has no corners).  The start is the frame's equilibrium there ((5.3): α = β = γ = 0, ε
// from 2B cos ε = ml w*_y/ω; (5.4): the stationary tilt and 2B cos ε = ml V) plus the offsets.
struct GyroframeFileSpec {
  merkin::Ellipsoid earth{};
  merkin::Gyroframe frame{};
  double lat0 = 0, lon0 = 0;                         // rad
  double speed = 0, course = 0;                      // m/s; rad, clockwise from north
  double speed_swing = 0, speed_swing_period = 1;    // m/s, s
  double course_swing = 0, course_swing_period = 1;  // rad, s
  double d_alpha = 0, d_beta = 0, d_gamma = 0;       // offsets from the equilibrium start, rad
  std::optional<double> eps0;                        // rad; default: the equilibrium's
};

// A distribution of manoeuvres ([random_manoeuvre]), which gyrobench sweep case --samples M
// draws from in place of the file's [manoeuvre]: `segments` segments, each of a length uniform
// in `duration` (the last runs to the end), straight with probability `straight_share` and else
// turning at a rate uniform in `turn_rate`; the start's speed and course uniform in `speed` and
// `course`, and each segment ending at a speed uniform in `speed`, reached by a constant
// acceleration (the speed continuous: a drawn manoeuvre has no jumps).  A range with lo = hi is
// a fixed value.
struct UniformRange {
  double lo = 0, hi = 0;
};
struct RandomManoeuvreSpec {
  int segments = 1;
  UniformRange duration{60, 600};  // s
  UniformRange turn_rate{0, 0};    // rad/s, positive turning so that dψ/dt = −ω (6.4)
  double straight_share = 0;
  UniformRange speed{0, 0};   // m/s
  UniformRange course{0, 0};  // rad, clockwise from north
};

// Draw number `draw` (0, 1, …) of the distribution: std::mt19937 seeded with draw + 1 through
// PortableUniform, in a fixed order (speed, course, then per segment its length, straight or
// not, turn rate, end speed), so a draw is the same manoeuvre on every standard library.
std::shared_ptr<const SegmentManoeuvre> draw_manoeuvre(const RandomManoeuvreSpec& r, long draw);

// What a case file says, read and checked (no solver involved): the case's description, the
// instrument, the manoeuvre, the initial state, the output grid and the solvers it names.
struct CaseFileSpec {
  CaseInfo info;
  std::optional<GyroframeFileSpec> gyroframe;  // set: the instrument is the gyroframe (the next three unused)
  roitenberg::VerticalParams instrument;
  std::shared_ptr<const SegmentManoeuvre> manoeuvre;
  roitenberg::State4 x0{};
  bool settled = false;  // [initial] settled = true: x0 is the equilibrium (3.7), (3.8) at the manoeuvre's start
  std::optional<RandomManoeuvreSpec> random_manoeuvre;  // [random_manoeuvre], for sweep case --samples
  double t_end = 0;
  int intervals = 200;
  std::vector<std::string> solvers;  // empty: every solver that applies
  // Every file read, the case file first, then its track: the path and digest_of its bytes as
  // read (a sweep's identity names them, so a resume cannot mix two versions of a file).
  struct Input {
    std::string file, digest;
  };
  std::vector<Input> inputs;
  // A recorded track ([manoeuvre] track): the file, the rules it was read by, what was read.
  struct Track {
    std::filesystem::path file;
    tracks::Options options;
    tracks::Summary summary;
  };
  std::optional<Track> track;
};

// A case file's text, whole; CaseFileError naming the file for a folder, an unreadable file or
// a read error.
std::string read_case_file_text(const std::filesystem::path& file);

// `base` resolves the file's relative track path (the case file's folder).
CaseFileSpec parse_case_spec(std::string_view text, const std::string& name, const std::filesystem::path& base);
CaseFileSpec load_case_spec(const std::filesystem::path& file);

// A design sweep's grid point: `base` (parsed from `text`) with [instrument] keys set to
// `values` — each replaces the file's way of giving the same quantity (s or damping_time_min;
// r, free_period_min or schuler_tuned; k) — the manoeuvre shared, a settled start recomputed for
// the new instrument.  CaseFileError for a key that cannot vary or a value the file's rules refuse
// ("[instrument] s: must be >= 0").
const std::vector<std::string>& instrument_keys_to_vary();
CaseFileSpec vary_instrument(const CaseFileSpec& base, std::string_view text, const std::string& name,
                             const std::vector<std::pair<std::string, double>>& values);

// The spec on another manoeuvre (a drawn one): a settled start settled on m's start, given
// angles kept.
CaseFileSpec with_manoeuvre(const CaseFileSpec& spec, std::shared_ptr<const SegmentManoeuvre> m);

struct LoadedCase {
  std::unique_ptr<Case> c;
  std::vector<std::string> solvers;  // the file's `solvers` (empty: every solver that applies)
  std::filesystem::path file;
  std::vector<CaseFileSpec::Input> inputs;  // the files read (CaseFileSpec::inputs)
};

// The spec as a case (its reference the exact propagator), and the two steps at once.
LoadedCase make_file_case(const CaseFileSpec& spec);
LoadedCase parse_case_file(std::string_view text, const std::string& name, const std::filesystem::path& base);
LoadedCase load_case_file(const std::filesystem::path& file);

}  // namespace gyro
