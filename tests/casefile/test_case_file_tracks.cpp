// Case files with a recorded track: the track is the segment manoeuvre it samples, its
// segments are built as the exact propagator reaches them, the log's latitudes drive the Earth
// rate, and the track's keys are checked one line each.
#include "case_file_support.hpp"
#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/cases/registry.hpp"

#include "gyrobench/models/roitenberg_closed_forms.hpp"
#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/tracks/track.hpp"
#include "gyrobench/verify/case.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace fs = std::filesystem;
using gyro::parse_case_file;
using gyro::test::max_abs_diff;
using gyro::test::refusal;

// A track sampled from a constant-rate turn at constant acceleration is that segment: speed
// and course linear between samples are exactly its inputs.  Edge cases: a course through
// north (359° to 1°: the short way, +2°), samples given as north/east velocity.
TEST(CaseFile, TrackIsTheManoeuvreItSamples) {
  const fs::path dir = fs::temp_directory_path() / ("gyro-track-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const double omega = 0.01, accel = 0.02, v0 = 5, c0_deg = 350;
  {
    std::ofstream t(dir / "turn.csv");
    t.precision(17);  // the samples as exact as doubles print
    t << "# a turn to port of 0.01 rad/s (course decreasing) with 0.02 m/s^2\nt_s,speed,course_deg\n";
    for (int i = 0; i <= 20; ++i) {
      const double ts = 10.0 * i;
      double c = c0_deg - omega * ts * 180 / M_PI;
      c = std::fmod(c + 360, 360);  // wraps through north
      t << ts << ',' << v0 + accel * ts << ',' << c << '\n';
    }
  }
  const std::string common = "[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[output]\nt_end_s = 200\nintervals = 40\n";
  const auto track = parse_case_file(common + "[manoeuvre]\ntrack = \"turn.csv\"\n", "t.toml", dir);
  const auto seg = parse_case_file(common +
                                       "[manoeuvre]\nspeed = 5\ncourse_deg = 350\n[[manoeuvre.segment]]\n"
                                       "turn_rate = 0.01\naccel = 0.02\n",
                                   "s.toml", dir);
  const auto a = gyro::build_case(*track.c)->run(gyro::get_solver("expm"), {}, false);
  const auto b = gyro::build_case(*seg.c)->run(gyro::get_solver("expm"), {}, false);
  ASSERT_EQ(a.status, gyro::SolveStatus::ok);
  // The track's rates are the segment's up to rounding (degrees to radians, differences of
  // samples: ~1e-15 relative) and the track is propagated one exponential per sample instead of
  // one: the same solution to rounding.  1e-12 of the state scale is expm's own verify bound.
  const double d = max_abs_diff(a.numeric, b.numeric), scale = gyro::build_case(*seg.c)->state_scale();
  EXPECT_LE(d, 1e-12 * scale) << d / scale;
  {
    std::ofstream t(dir / "ne.csv");
    t << "t_s,v_north,v_east\n0,0,5\n100,5,0\n";  // east, then north: a 90° turn to port
  }
  gyro::tracks::Options linear;
  linear.gaps = gyro::tracks::GapRule::linear;  // 100 s between the samples: not a gap here
  const auto ne = gyro::tracks::read_track(dir / "ne.csv", linear).samples;
  ASSERT_EQ(ne.size(), 2u);
  EXPECT_DOUBLE_EQ(ne[0].speed, 5);
  EXPECT_NEAR(ne[0].course, M_PI / 2, 1e-15);
  EXPECT_NEAR(ne[1].course, 0, 1e-15);
  fs::remove_all(dir);
}

// A track's segments are built as the exact propagator reaches them (PiecewiseLti::segment):
// the same numbers, to the bit, as from the stored segments; and consecutive segments with the
// same coefficients (a straight run at constant speed, sampled) share one exponential — the
// counter says how many were computed: one per distinct step length, not one per sample.
TEST(CaseFile, TrackSegmentsAreBuiltOnDemand) {
  using namespace gyro::roitenberg;
  VerticalParams p;
  p.phi = 60 * M_PI / 180;
  std::vector<double> t, v, c;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * 2.0);
    v.push_back(i < 200 ? 8.0 : 8.0 + 0.01 * (i - 200));                  // a straight run, then accelerating
    c.push_back((i < 200 ? 30.0 : 30.0 + 0.2 * (i - 200)) * M_PI / 180);  // and turning
  }
  const auto m = gyro::track_manoeuvre(t, v, c);
  const auto times = gyro::uniform_times(0, 800, 40);
  const gyro::Problem<4> lazy = make_problem(p, m, State4{}, times);
  ASSERT_TRUE(lazy.lti && lazy.lti->segment);
  gyro::Problem<4> stored = lazy;
  stored.lti = lti_form(p, *m, 800.0);
  ASSERT_FALSE(stored.lti->segment);
  ASSERT_EQ(stored.lti->size(), lazy.lti->size());
  const auto a = gyro::solve<4>(gyro::get_solver("expm"), lazy, {}),
             b = gyro::solve<4>(gyro::get_solver("expm"), stored, {});
  ASSERT_EQ(a.status, gyro::SolveStatus::ok);
  ASSERT_EQ(b.status, gyro::SolveStatus::ok);
  EXPECT_EQ(a.states, b.states);
  // The straight half: 200 segments of 2 s with outputs every 20 s inside them; every one of
  // them alike, so the exponentials of the first (2 s; and of the part up to an output, which
  // here falls on segment ends) serve all; the turning half: one per segment.
  EXPECT_LT(a.counters.matrix_exponentials, 200 + 10) << a.counters.matrix_exponentials;
  EXPECT_GE(a.counters.matrix_exponentials, 200);
}

// A log's latitudes drive the Earth-rate term segment by segment unless [earth] latitude_deg is
// given: a log held at 60° N gives the bits of the same track at latitude_deg = 60 (the segment's
// latitude is the mean of two equal values, so c = U cos φ is the same double), a log sailing north
// from 60° to 70° another, and the [earth] latitude, where given, wins over the log's.
TEST(CaseFile, TheLogsLatitudeDrivesTheEarthRateTerm) {
  const fs::path dir = fs::temp_directory_path() / ("gyro-lat-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream a(dir / "held.csv"), b(dir / "north.csv"), c(dir / "plain.csv");
    a << "t,v,c,lat\n";
    b << "t,v,c,lat\n";
    c << "t_s,speed,course_deg\n";
    for (int i = 0; i <= 20; ++i) {
      a << 30 * i << ',' << 8 << ',' << 10 * i << ",60\n";
      b << 30 * i << ',' << 8 << ',' << 10 * i << ',' << 60 + 0.5 * i << '\n';
      c << 30 * i << ',' << 8 << ',' << 10 * i << '\n';
    }
  }
  const std::string common =
      "[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[output]\nt_end_s = 600\nintervals = 60\n"
      "[track]\ntime = \"t\"\nspeed = \"v\"\ncourse = \"c\"\nlatitude = \"lat\"\n";
  auto run = [&](const std::string& text) {
    const auto c = parse_case_file(text, "t.toml", dir);
    const auto r = gyro::build_case(*c.c)->run(gyro::get_solver("expm"), {}, false);
    EXPECT_EQ(r.status, gyro::SolveStatus::ok);
    return r.numeric;
  };
  const auto held = run(common + "[manoeuvre]\ntrack = \"held.csv\"\n");
  const auto north = run(common + "[manoeuvre]\ntrack = \"north.csv\"\n");
  const std::string plain = "[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[output]\nt_end_s = 600\nintervals = 60\n";
  const auto at60 = run(plain + "[earth]\nlatitude_deg = 60\n[manoeuvre]\ntrack = \"plain.csv\"\n");
  EXPECT_EQ(max_abs_diff(held, at60), 0);
  EXPECT_GT(max_abs_diff(north, at60), 0);
  // Given, the [earth] latitude wins over the log's: the northbound log at latitude_deg = 60 is at60.
  const auto given = run(common + "[earth]\nlatitude_deg = 60\n[manoeuvre]\ntrack = \"north.csv\"\n");
  EXPECT_EQ(max_abs_diff(given, at60), 0);
  fs::remove_all(dir);
}

// The keys of a recorded track, each refusal one line at its place: a format, a hold speed, a gap
// rule or limit out of its domain, a column map that names its velocity wrongly or a unit or
// delimiter that is none, a track's keys without a track, a map for a track that is not CSV.
TEST(CaseFile, TrackKeysAreChecked) {
  const fs::path dir = fs::temp_directory_path() / ("gyro-track-keys-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "t.csv") << "t_s,speed,course_deg\n0,5,0\n10,5,10\n";
  std::ofstream(dir / "e.csv") << "time;sog;cog\n0;5;0\n10;5;10\n";
  std::ofstream(dir / "t.nmea") << "$GPGSV,1,1,01,05,45,120,40*4D\n";
  const std::string head = "[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[output]\nt_end_s = 10\n[manoeuvre]\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"track = \"t.csv\"\ntrack_format = \"kml\"\n",
       "case.toml:9:16: [manoeuvre].track_format must be \"csv\", \"nmea0183\" or \"gpx\""},
      {"track = \"t.csv\"\nhold_course_below_speed = -1\n", "[manoeuvre].hold_course_below_speed must be >= 0"},
      {"track = \"t.csv\"\nmax_gap_s = 0\n", "[manoeuvre].max_gap_s must be > 0 (s)"},
      {"track = \"t.csv\"\ngaps = \"skip\"\n", "[manoeuvre].gaps must be \"refuse\", \"straight\" or \"linear\""},
      {"speed = 5\ngaps = \"linear\"\n", "[manoeuvre].gaps is a key of a recorded track; this manoeuvre has none"},
      {"speed = 5\n[track]\ntime = \"t\"\n", "maps a recorded track's columns; this manoeuvre has no track"},
      {"track = \"e.csv\"\n[track]\ntime = \"time\"\nspeed = \"sog\"\n", "[track].course needs its pair"},
      {"track = \"e.csv\"\n[track]\ntime = \"time\"\nspeed = \"sog\"\ncourse = \"cog\"\nv_north = \"n\"\n",
       "names the velocity's columns one way"},
      {"track = \"e.csv\"\n[track]\ntime = \"time\"\nspeed = \"sog\"\ncourse = \"cog\"\nspeed_unit = \"mph\"\n",
       "[track].speed_unit must be \"m/s\", \"kn\" or \"km/h\""},
      {"track = \"e.csv\"\n[track]\ntime = \"time\"\nspeed = \"sog\"\ncourse = \"cog\"\ndelimiter = \";;\"\n",
       "[track].delimiter must be one character"},
      {"track = \"e.csv\"\n[track]\ntime = \"time\"\nspeed = \"sog\"\ncourse = \"cog\"\n",
       "e.csv:1: no column 'time'"},  // the default delimiter is ','
      {"track = \"t.nmea\"\n[track]\ntime = \"t\"\nspeed = \"v\"\ncourse = \"c\"\n",
       "t.nmea: a [track] column map is for a CSV track, not nmea0183"},
      {"track = \"t.nmea\"\n", "t.nmea: no usable sentence"},
  };
  for (const auto& [text, want] : bad) {
    const std::string got = refusal(head + text, dir);
    EXPECT_NE(got.find(want), std::string::npos) << "want '" << want << "', got '" << got << "'";
    EXPECT_EQ(got.find('\n'), std::string::npos) << got;
  }
  EXPECT_EQ(refusal(head + "track = \"e.csv\"\n[track]\ntime = \"time\"\nspeed = \"sog\"\ncourse = \"cog\"\n"
                           "delimiter = \";\"\nspeed_unit = \"kn\"\n",
                    dir),
            "");
  fs::remove_all(dir);
}
