// Case files (include/gyrobench/casefile/case_file.hpp): the shipped examples give the
// built-in cases' numbers, a speed jump and a settled start are what the paper makes of them, and
// bad input is one line naming the file, the place and the problem (a recorded track's in
// test_case_file_tracks.cpp).
#include "case_file_support.hpp"
#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/cases/registry.hpp"

#include "gyrobench/models/roitenberg_closed_forms.hpp"
#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/tracks/track.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/verify.hpp"
#include "gyrobench/verify/verify_run.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace fs = std::filesystem;
using gyro::CaseFileError;
using gyro::load_case_file;
using gyro::parse_case_file;
using gyro::test::max_abs_diff;
using gyro::test::refusal;

namespace {

const fs::path kExamples = fs::path(GYRO_SOURCE_DIR) / "examples" / "cases";

const char* kMinimal = R"(
[instrument]
s = 0.01
k = 0.02
r = 0.02
[manoeuvre]
speed = 5
[output]
t_end_s = 100
intervals = 10
)";

// `s` with its first `from` replaced by `to` (a bad variant of a good file).
std::string substituted(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

// The shipped files re-express built-in cases: the same problem, so every solver's numbers are
// the built-in case's to the last bit, and the file's reference (expm) is the closed form's to
// the exact propagator's own bound (verify's 1e-12, relative to the state scale).
TEST(CaseFile, ExamplesGiveTheBuiltInNumbers) {
  // Every exact case of Roitenberg's that the vertical's case files can express; r7-worst-case is
  // not among them: it runs in geographic axes (7.7) on instantaneous course reversals, and a
  // case file's manoeuvre is in track axes with speed jumps only.
  for (const auto& [file, builtin] : {std::pair{"r3-fixed-base.toml", "r3-fixed-base"},
                                      {"r3-straight-run.toml", "r3-straight-run"},
                                      {"r4-rolling.toml", "r4-rolling"},
                                      {"r5-acceleration.toml", "r5-acceleration"},
                                      {"r5-circulation.toml", "r5-circulation"},
                                      {"r5-resonance.toml", "r5-resonance"}}) {
    const gyro::LoadedCase f = load_case_file(kExamples / file);
    const gyro::Case* b = gyro::find_case(builtin);
    ASSERT_NE(b, nullptr);
    const auto fr = gyro::build_case(*f.c), br = gyro::build_case(*b);
    ASSERT_EQ(fr->times(), br->times()) << file;
    for (const char* solver : {"dopri5", "rk4", "expm"}) {
      gyro::SolverOptions opt;
      opt.dt = 0.05;
      const auto a = fr->run(gyro::get_solver(solver), opt, false), c = br->run(gyro::get_solver(solver), opt, false);
      ASSERT_EQ(a.status, gyro::SolveStatus::ok) << file << " " << solver;
      EXPECT_EQ(max_abs_diff(a.numeric, c.numeric), 0.0) << file << " " << solver;  // the same problem
      // The file's reference is expm: against the closed form within expm's rule.
      ASSERT_TRUE(a.reference && c.reference);
      EXPECT_LE(max_abs_diff(*a.reference, *c.reference), 1e-12 * br->state_scale()) << file;
    }
  }
}

// Merkin's case as a file: the same problem (every solver's numbers the built-in's to the last
// bit), and the file's numerical reference (fehlberg78 and bulirsch_stoer at rtol 1e-13) within
// ten times its own stated uncertainty of the built-in's exact one (α = β = γ = 0, ε of (5.3),
// the exact rhumb line) — ten: the disagreement of two solvers estimates their error, it does
// not bound it — plus verify's 1e-12 rounding floor.  The uncertainty itself is small: the two
// solvers' errors at rtol 1e-13, amplified by the equilibrium's growing mode (x205 over the run,
// the claim perturbed-envelope), stay below 1e-10 of the state's scale.
TEST(CaseFile, GyroframeFileGivesTheBuiltInNumbers) {
  const gyro::LoadedCase f = load_case_file(kExamples / "m5-gyroframe-merkin.toml");
  const gyro::Case* b = gyro::find_case("m5-gyroframe-merkin");
  ASSERT_NE(b, nullptr);
  const auto fr = gyro::build_case(*f.c), br = gyro::build_case(*b);
  ASSERT_EQ(fr->times(), br->times());
  const double u = fr->reference_uncertainty(), scale = br->state_scale();
  EXPECT_GT(u, 0);  // a numerical reference says how well it is known
  EXPECT_LT(u, 1e-10);
  EXPECT_EQ(br->reference_uncertainty(), 0);  // the built-in's reference is exact
  for (const char* solver : {"dopri5", "rk4"}) {
    gyro::SolverOptions opt;
    opt.dt = 20;
    const auto a = fr->run(gyro::get_solver(solver), opt, false), c = br->run(gyro::get_solver(solver), opt, false);
    ASSERT_EQ(a.status, gyro::SolveStatus::ok) << solver;
    EXPECT_EQ(max_abs_diff(a.numeric, c.numeric), 0.0) << solver;
    ASSERT_TRUE(a.reference && c.reference);
    std::printf("gyroframe file: reference uncertainty %.2e, reference against the exact one %.2e\n", u,
                max_abs_diff(*a.reference, *c.reference) / scale);
    EXPECT_LE(max_abs_diff(*a.reference, *c.reference), (10 * u + 1e-12) * scale)
        << max_abs_diff(*a.reference, *c.reference) / scale << " against u = " << u;
  }
  // verify adds the uncertainty to its bound: the accuracy rule of an adaptive solver.
  const auto rows = gyro::verify_solver("m", *fr, *gyro::find_solver("dopri5"));
  ASSERT_FALSE(rows.empty());
  ASSERT_TRUE(rows[0].bound.has_value());
  // dopri5 is a one-step pair: its bound grows with the time integrated, not with its steps.
  const double periods = fr->fastest_rate() * (fr->times().back() - fr->times().front());
  EXPECT_DOUBLE_EQ(*rows[0].bound, gyro::one_step_error_bound(1e-10, periods, 6) + u);
  EXPECT_NE(rows[0].rule.find("reference uncertainty"), std::string::npos) << rows[0].rule;
}

// The gyroframe's bad input: each one line, with its place where it has one.
TEST(CaseFile, BadGyroframeInputIsOneLine) {
  const std::string m =
      "[instrument]\nmodel = \"gyroframe\"\nmoments = \"merkin\"\nB = 15.0\nml = 1.0\n[earth]\n"
      "latitude_deg = 45\n[manoeuvre]\nspeed = 10\ncourse_deg = 90\n[output]\nt_end_s = 3000\nintervals = 30\n";
  auto with = [&](const std::string& from, const std::string& to) { return substituted(m, from, to); };
  const std::vector<std::pair<std::string, std::string>> bad = {
      {with("moments = \"merkin\"", "moments = \"bulgakov\""), "case.toml:3:11: [instrument].moments must be"},
      {with("B = 15.0", "B = -1"), "[instrument].B must be > 0"},
      {with("ml = 1.0", "ml = 1.0\nsphere_radius_m = 6.4e6"), "sphere_radius_m belongs to Ishlinsky's moments"},
      {with("latitude_deg = 45", "latitude_deg = 85"), "[earth].latitude_deg must be in [-80, 80] for the gyroframe"},
      {with("course_deg = 90", "course_deg = 90\n[[manoeuvre.segment]]\nduration_s = 10"),
       "[manoeuvre].segment: the gyroframe takes a smooth motion"},
      {with("course_deg = 90", "course_deg = 90\nspeed_swing = 12\nspeed_swing_period_s = 600"),
       "[manoeuvre].speed_swing must be in [0, speed]"},
      {with("course_deg = 90", "course_deg = 90\nspeed_swing = 2"), "speed_swing needs speed_swing_period_s"},
      {with("B = 15.0", "B = 0.5"), "need 0 < |cos eps| < 1 along the motion; at t = 0 s"},  // (5.3) asks cos ε > 1
      {with("speed = 10", "speed = 0"), "the frame degenerates here"},  // at rest (5.3) needs cos ε = 0
      // Due north from 45° at 10 m/s reaches 80° after about 3.9e5 s.
      {substituted(with("course_deg = 90", "course_deg = 0"), "t_end_s = 3000", "t_end_s = 1e6"),
       "the motion reaches latitude"},
  };
  for (const auto& [text, want] : bad) {
    const std::string got = refusal(text);
    EXPECT_NE(got.find(want), std::string::npos) << "want '" << want << "', got '" << got << "'";
    EXPECT_EQ(got.find('\n'), std::string::npos) << got;
  }
  EXPECT_EQ(refusal(m), "");
}

// verify on a case file: every solver judged against expm, expm itself not applicable.
TEST(CaseFile, VerifyJudgesEverySolverButTheReference) {
  const gyro::LoadedCase f = load_case_file(kExamples / "r5-circulation.toml");
  std::vector<const gyro::Solver*> solvers;
  for (const auto& s : gyro::solver_list()) solvers.push_back(&s);
  const gyro::VerifyDocument d = gyro::run_verification({f.c.get()}, solvers, false, {});
  int na = 0;
  for (const auto& r : d.checks) {
    EXPECT_NE(r.verdict, gyro::Verdict::fail) << r.solver << " " << r.check << ": " << r.detail;
    if (r.verdict == gyro::Verdict::not_applicable) {
      ++na;
      EXPECT_EQ(r.solver, "expm");
    }
  }
  EXPECT_EQ(na, 1);
}

// An instantaneous speed change is the limit of a short acceleration (Roitenberg §5, (5.6)–(5.9)
// as t1 → 0): with the speed stepping by dv and γ jumping by −k dv/g, the jump case is matched
// by an acceleration dv/τ over τ, with a difference O(τ) — halving τ halves it (order 1 ± 0.1:
// the first term of the expansion in τ, measured over τ = 4, 2, 1 s against the free rates
// sqrt(kr) = 0.02, s = 0.01 1/s, so τ·rate ≤ 0.08 and the next term is ≤ 8% of the first).
// Every solver applies the jump: dopri5 at rtol 1e-10 agrees with expm within verify's adaptive
// bound (≤ 1e-8 of the scale at this run's ~100 steps).
TEST(CaseFile, SpeedJumpIsTheLimitOfAShortAcceleration) {
  const std::string head =
      "[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[output]\nt_end_s = 600\nintervals = 60\n"
      "[manoeuvre]\nspeed = 5\ncourse_deg = 30\n";
  const fs::path base = fs::temp_directory_path();
  const auto jump = parse_case_file(head +
                                        "[[manoeuvre.segment]]\nduration_s = 100\n[[manoeuvre.segment]]\n"
                                        "speed_jump = 3\nturn_rate_deg_s = 0.5\n",
                                    "j.toml", base);
  const auto jr = gyro::build_case(*jump.c);
  const auto a = jr->run(gyro::get_solver("expm"), {}, false);
  ASSERT_EQ(a.status, gyro::SolveStatus::ok);
  const double scale = jr->state_scale();
  std::vector<double> diffs;
  for (double tau : {4.0, 2.0, 1.0}) {
    const std::string acc = std::to_string(3.0 / tau);
    const auto ramp = parse_case_file(head + "[[manoeuvre.segment]]\nduration_s = " + std::to_string(100 - tau) +
                                          "\n[[manoeuvre.segment]]\nduration_s = " + std::to_string(tau) +
                                          "\naccel = " + acc + "\n[[manoeuvre.segment]]\nturn_rate_deg_s = 0.5\n",
                                      "r.toml", base);
    const auto b = gyro::build_case(*ramp.c)->run(gyro::get_solver("expm"), {}, false);
    ASSERT_EQ(b.status, gyro::SolveStatus::ok);
    diffs.push_back(max_abs_diff(a.numeric, b.numeric) / scale);
  }
  for (std::size_t i = 1; i < diffs.size(); ++i) {
    const double order = std::log2(diffs[i - 1] / diffs[i]);
    std::printf("speed jump against a ramp: difference %.3e -> %.3e, order %.3f\n", diffs[i - 1], diffs[i], order);
    EXPECT_NEAR(order, 1.0, 0.1) << diffs[i - 1] << " -> " << diffs[i];
  }
  EXPECT_LT(diffs.back(), 0.05);  // and the difference is small on the state's own scale
  gyro::SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-10 * scale;
  const auto d = jr->run(gyro::get_solver("dopri5"), o, false);
  ASSERT_EQ(d.status, gyro::SolveStatus::ok);
  EXPECT_LE(max_abs_diff(a.numeric, d.numeric),
            gyro::adaptive_error_bound(1e-10, d.counters.steps_accepted, 4) * scale);
}

// `settled = true` starts on the equilibrium of a straight run (3.7), (3.8): on a straight run
// nothing moves (every output equals the start to rounding: 1e-12 of the state's scale, expm's
// own bound), and the start is not zero (the Earth rate and the speed tilt a damped vertical).
TEST(CaseFile, SettledStartIsTheStraightRunEquilibrium) {
  const auto c = parse_case_file(
      "[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[earth]\nlatitude_deg = 60\n[manoeuvre]\nspeed = 8\n"
      "course_deg = 45\n[initial]\nsettled = true\n[output]\nt_end_s = 900\nintervals = 30\n",
      "s.toml", fs::temp_directory_path());
  const auto run = gyro::build_case(*c.c);
  const auto a = run->run(gyro::get_solver("expm"), {}, false);
  ASSERT_EQ(a.status, gyro::SolveStatus::ok);
  double start = 0;
  for (double x : a.numeric.states.front()) start = std::max(start, std::abs(x));
  EXPECT_GT(start, 1e-4);  // U cos φ / r = 1.8e-3 rad for the gyros
  gyro::Trajectory first = a.numeric;
  for (auto& x : first.states) x = a.numeric.states.front();
  EXPECT_LE(max_abs_diff(a.numeric, first), 1e-12 * run->state_scale());
}

// A design sweep's grid point (vary_instrument): the varied value replaces the file's way of giving
// the same quantity (free_period_min replaces r: kr = (2 pi / T)^2), the other keys stay, the
// manoeuvre is shared, and a settled start is the new instrument's equilibrium (3.7), (3.8) —
// not the file's.  A value the file's rules refuse is the file's one-line error.
TEST(CaseFile, VaryInstrumentReplacesTheQuantityAndResettles) {
  const std::string text =
      "[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[earth]\nlatitude_deg = 60\n[manoeuvre]\nspeed = 8\n"
      "course_deg = 45\n[initial]\nsettled = true\n[output]\nt_end_s = 900\nintervals = 30\n";
  const gyro::CaseFileSpec base = gyro::parse_case_spec(text, "v.toml", fs::temp_directory_path());
  const gyro::CaseFileSpec v = gyro::vary_instrument(base, text, "v.toml", {{"free_period_min", 10.0}, {"k", 0.03}});
  const double w = 2 * M_PI / 600;  // the free period's sqrt(kr)
  EXPECT_NEAR(v.instrument.r * v.instrument.k, w * w, 1e-15 * w * w);
  EXPECT_EQ(v.instrument.k, 0.03);
  EXPECT_EQ(v.instrument.s, 0.01);  // not varied: the file's
  EXPECT_EQ(v.manoeuvre, base.manoeuvre);
  const auto want = gyro::roitenberg::speed_deviation(v.instrument, 45 * M_PI / 180, 8.0);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(v.x0[i], want[i]) << i;
  EXPECT_NE(v.x0[2], base.x0[2]);  // the gyros' equilibrium moved with r
  try {
    gyro::vary_instrument(base, text, "v.toml", {{"s", -1.0}});
    ADD_FAILURE() << "s = -1 accepted";
  } catch (const gyro::CaseFileError& e) {
    EXPECT_NE(std::string(e.what()).find("s"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

// Bad input: one line with the file, line and column where there is one, and what is wrong.
TEST(CaseFile, BadInputIsOneLine) {
  const std::string m = kMinimal;
  auto with = [&](const std::string& from, const std::string& to) { return substituted(m, from, to); };
  struct Bad {
    std::string text, want;
  };
  const std::vector<Bad> bad = {
      {with("s = 0.01", "dampnig_time_min = 40"),
       "case.toml:3:1: unknown key 'dampnig_time_min' in [instrument] (did you mean 'damping_time_min'?)"},
      {with("speed = 5", "sped = 5"), "case.toml:7:1: unknown key 'sped' in [manoeuvre] (did you mean 'speed'?)"},
      {with("[output]\nt_end_s = 100\nintervals = 10\n", ""), "case.toml: the file needs a [output] table"},
      {with("k = 0.02", ""), "case.toml:2:1: [instrument] needs 'k'"},
      {with("k = 0.02", "k = \"fast\""), "case.toml:4:5: [instrument].k must be a number"},
      {with("k = 0.02", "k = -0.02"), "case.toml:4:5: [instrument].k must be > 0 (the pendulosity lP/2H, 1/s)"},
      // Damping outside the instrument's range: a negative radial correction, a damping time of 0.
      {with("s = 0.01", "s = -0.01"), "case.toml:3:5: [instrument].s must be >= 0"},
      {with("s = 0.01", "damping_time_min = 0"), "[instrument].damping_time_min must be > 0"},
      {with("r = 0.02", "free_period_min = -84"), "case.toml:5:19: [instrument].free_period_min must be > 0"},
      {with("r = 0.02", "r = 0.02\nfree_period_min = 84"),
       "needs exactly one of r, free_period_min and schuler_tuned = true"},
      {m + "[earth]\nlatitude_deg = 95\n", "case.toml:12:16: [earth].latitude_deg must be in [-90, 90]"},
      {with("intervals = 10", "intervals = 2.5"), "[output].intervals must be a whole number from 1 to 100000"},
      {with("t_end_s = 100", "t_end_s = -1"), "[output].t_end_s must be after the manoeuvre's start (0 s)"},
      {with("[output]", "[output\n"), "case.toml:8:8: "},  // a TOML syntax error, with its place
      {with("speed = 5", "track = \"nope.csv\""), "nope.csv: cannot be read (track)"},
      {"solvers = \"dopri5\"\n" + m, "must be an array of solver ids"},
      // Speed along the track is a magnitude: a jump or a deceleration below 0 is refused.
      {m + "[[manoeuvre.segment]]\nduration_s = 10\n[[manoeuvre.segment]]\nspeed_jump = -6\n",
       "segment 2: the speed becomes negative (v = -1 m/s at its start"},
      {m + "[[manoeuvre.segment]]\naccel = -0.1\n", "segment 1: the speed becomes negative"},
      {m + "[initial]\nsettled = true\nalpha = 1e-3\n", "[initial].settled gives the whole initial state"},
      // Found by fuzz_case_file: an integer no double holds exactly (toml++ refuses to convert
      // it; it was an uncaught bad_optional_access), and a raw CR inside toml++'s own message.
      {m + "[earth]\nlatitude_deg = 4888888888888888885\n", "[earth].latitude_deg must be in [-90, 90]"},
      {with("k = 0.02", "k = 0.02\nx = tr\r\n"), "saw 'tr\\x0D'"},
  };
  for (const auto& b : bad) {
    const std::string got = refusal(b.text);
    EXPECT_NE(got.find(b.want), std::string::npos) << "want '" << b.want << "', got '" << got << "'";
    EXPECT_EQ(got.find('\n'), std::string::npos) << got;
  }
  EXPECT_EQ(refusal(m), "");  // the minimal file itself is fine
}
