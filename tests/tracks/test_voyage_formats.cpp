// One voyage, four logs (examples/cases/tracks/make_voyage_logs.py): a chartplotter's NMEA 0183, a
// handheld's GPX (positions only), a spreadsheet export in knots with its own columns, and the
// shipped CSV.  Each is read, turned into Roitenberg's inputs and propagated exactly (expm) from
// the settled start on the straight run the voyage begins with; the four give the same
// deviations at the same clock times, to the tolerance the logs' own digits allow (derived below).
//
// The logs differ in what they wrote, not in the motion:
//  - NMEA's SOG to 3 decimals of a knot and the export's to 4: a speed error δv ≤ 0.0005 kn = 2.6e-4
//    m/s; NMEA's COG to 2 decimals, the export's to 3: δψ ≤ 0.005° = 8.7e-5 rad;
//  - GPX gives each interval's mean velocity at its midpoint: linear interpolants through the two
//    sets of nodes differ by at most (Δt²/8)|v''| = 3.7e-4 m/s (Δt = 1 s; the stop's cosine ramp
//    has |v''| ≤ 6 (π/100)²/2 = 3.0e-3 m/s³) and (Δt²/8)|ψ''| = 4.5e-5 rad (the 60° turn over
//    120 s: |ψ''| ≤ 3.6e-4 rad/s²); its positions, written to 1e-9° (0.11 mm), add 2.2e-4 m/s to
//    the velocity's error, in speed and as v δψ;
//  - NMEA's second at 1300 s is dropped (a bad checksum): Δt = 2 s there, (4/8)|ψ''| = 7.7e-5 rad in
//    the S-turn (|ψ''| ≤ 20° (2π/300)² = 1.5e-4 rad/s²).
// The vertical takes its inputs through k v'/g and k v ω/g of (2.12): a speed error δv moves γ by
// k δv/g (the jump a speed step makes, Roitenberg §5) and a course error δψ at speed v as a turn of
// δψ does, by k v δψ/g; α, β follow through the coupling, whose gain √(k/r) is 1 here (k = r).  So
// each component differs by at most (k/g)(δv + v δψ), and the four by 4 (k/g)(δv + v δψ) in the
// largest of them, with δv = 3.7e-4 + 2.2e-4 m/s (GPX's, the largest) and v δψ ≤ 6 m/s (8.7e-5 +
// 7.7e-5) + 2.2e-4 m/s: 1.5e-5 rad = 0.05'.  The deviations themselves reach ~1e-2 rad: a log read
// in the wrong unit, a course in the wrong sense, or a clock a second off is far outside it.
#include "gyrobench/models/roitenberg_closed_forms.hpp"
#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/tracks/track.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using gyro::roitenberg::State4;
using gyro::roitenberg::VerticalParams;

const fs::path kDir = fs::path(GYRO_SOURCE_DIR) / "examples/cases/tracks";

VerticalParams instrument() {
  VerticalParams p;  // Roitenberg's s, k, r (k = r = 0.02 1/s, s = 0.01 1/s)
  p.phi = 60 * std::numbers::pi / 180;
  return p;
}

// The deviations every second of the common clock (t = 1 ... 1799 s after 23:48:00Z) for the log
// whose t = 0 is `offset` s after 23:48:00Z.
std::vector<State4> deviations(const gyro::tracks::Track& track, double offset) {
  std::vector<double> t, v, c;
  for (const auto& s : track.samples) {
    t.push_back(s.t + offset);
    v.push_back(s.speed);
    c.push_back(s.course);
  }
  const auto m = gyro::track_manoeuvre(t, v, c);
  const VerticalParams p = instrument();
  const State4 x0 = gyro::roitenberg::speed_deviation(p, c.front(), v.front());  // settled on the straight run
  std::vector<double> times;
  for (int k = 1; k < 1800; ++k) times.push_back(k);
  const auto r = gyro::solve_reference(gyro::ReferenceKind::exact, gyro::roitenberg::make_problem(p, m, x0, times));
  EXPECT_EQ(r.status, gyro::SolveStatus::ok) << r.message;
  return r.states;
}

double max_diff(const std::vector<State4>& a, const std::vector<State4>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int j = 0; j < 4; ++j) d = std::max(d, std::abs(a[i][j] - b[i][j]));
  return d;
}

double max_abs(const std::vector<State4>& a) {
  double d = 0;
  for (const auto& x : a)
    for (int j = 0; j < 4; ++j) d = std::max(d, std::abs(x[j]));
  return d;
}

}  // namespace

TEST(VoyageFormats, FourLogsOfOneVoyageGiveTheSameDeviations) {
  gyro::tracks::Options o;
  const auto csv = gyro::tracks::read_track(kDir / "voyage.csv", o);
  const auto nmea = gyro::tracks::read_track(kDir / "voyage.nmea", o);
  const auto gpx = gyro::tracks::read_track(kDir / "voyage.gpx", o);
  gyro::tracks::CsvColumns cols;
  cols.time = "Time (UTC)";
  cols.speed = "SOG (kn)";
  cols.course = "COG (deg T)";
  cols.latitude = "Latitude";
  cols.speed_unit = gyro::tracks::SpeedUnit::knots;
  cols.delimiter = ';';
  o.columns = cols;
  const auto kn = gyro::tracks::read_track(kDir / "voyage-kn.csv", o);
  EXPECT_EQ(nmea.summary.clock_start, "2026-12-18T23:48:00Z");
  EXPECT_EQ(kn.summary.clock_start, "2026-12-18T23:48:00Z");
  EXPECT_EQ(gpx.summary.clock_start, "2026-12-18T23:48:00.5Z");  // the first interval's midpoint
  const auto ref = deviations(csv, 0);
  const double k = instrument().k, g = instrument().g;
  const double dv = 3.7e-4 + 2.2e-4, v_dpsi = 6 * (8.7e-5 + 7.7e-5) + 2.2e-4;
  const double tol = 4 * (k / g) * (dv + v_dpsi);  // 1.5e-5 rad, derived in the header
  EXPECT_GT(max_abs(ref), 100 * tol);              // the deviations are far above it
  const double d_nmea = max_diff(deviations(nmea, 0), ref), d_kn = max_diff(deviations(kn, 0), ref),
               d_gpx = max_diff(deviations(gpx, 0.5), ref);
  EXPECT_LE(d_nmea, tol);
  EXPECT_LE(d_kn, tol);
  EXPECT_LE(d_gpx, tol);
  // The clock matters: GPX read as if its t = 0 were the first point's is a half-second off.
  EXPECT_GT(max_diff(deviations(gpx, 0), ref), tol);
  RecordProperty("nmea", std::to_string(d_nmea));
  RecordProperty("kn", std::to_string(d_kn));
  RecordProperty("gpx", std::to_string(d_gpx));
  std::printf("max |difference| (rad): nmea %.3g, csv in knots %.3g, gpx %.3g; tolerance %.3g; deviations up to %.3g\n",
              d_nmea, d_kn, d_gpx, tol, max_abs(ref));
}
