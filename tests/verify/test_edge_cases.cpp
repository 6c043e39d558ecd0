// Named edge cases, each with the reason it is here.
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/models/roitenberg_closed_forms.hpp"
#include "gyrobench/verify/verify.hpp"

#include <gtest/gtest.h>

using namespace gyro;

namespace {

std::vector<VerifyRow> verify_all(const std::string& id, const ParamMap& sets) {
  auto run = build_case(*find_case(id), sets);
  std::vector<VerifyRow> rows;
  for (const auto& s : solver_list())
    for (auto& r : verify_solver(id, *run, s)) rows.push_back(std::move(r));
  return rows;
}

void expect_all_pass(const std::vector<VerifyRow>& rows) {
  for (const auto& r : rows)
    EXPECT_EQ(r.verdict, Verdict::pass) << r.case_id << " " << r.solver << " " << r.check << ": " << r.detail;
}

}  // namespace

// Zero initial state with zero input: the solution is identically zero, and a solver that
// invents motion from nothing (a wrong input term, an uninitialised buffer) shows it exactly.
TEST(EdgeCases, ZeroStateZeroInputStaysZero) {
  auto run =
      build_case(*find_case("r3-fixed-base"), {{"U", 0}, {"alpha0", 0}, {"beta0", 0}, {"gamma0", 0}, {"delta0", 0}});
  for (const auto& s : solver_list()) {
    SolverOptions o;
    o.rtol = 1e-8;
    o.atol = 1e-12;
    o.dt = 5;
    const RunOutput out = run->run(s, o);
    ASSERT_EQ(out.status, SolveStatus::ok) << s.id;
    for (const auto& x : out.numeric.states)
      for (double v : x) EXPECT_EQ(v, 0.0) << s.id;
  }
}

// Critical damping s² = 4kr: (3.4) divides by q = 0; the reference switches to its own closed
// form and every solver must still match it.
TEST(EdgeCases, CriticalDamping) { expect_all_pass(verify_all("r3-fixed-base", {{"s", 0.04}})); }

// Over-damped s² > 4kr: hyperbolic modes, including their exponent bookkeeping.
TEST(EdgeCases, OverDamped) { expect_all_pass(verify_all("r3-fixed-base", {{"s", 0.1}})); }

// Resonance ω² = kr with s > 0, turning the other way: (5.37) with ω < 0.
TEST(EdgeCases, ResonanceNegativeTurn) { expect_all_pass(verify_all("r5-resonance", {{"omega_sign", -1}})); }

// Very long horizon for the exact propagator: 1e5 s (~80 free periods) with the undamped
// circulation (s = 0), whose oscillation never decays, sampled at 1000 outputs.  Rounding in the
// 1000 products x <- Φx + Γz must not accumulate past 1e-12.
TEST(EdgeCases, ExpmLongHorizon) {
  for (const char* id : {"r5-circulation", "r3-straight-run"}) {
    ParamMap sets{{"T", 1e5}, {"n_out", 1000}};
    if (std::string(id) == "r5-circulation") sets["s"] = 0;
    auto run = build_case(*find_case(id), sets);
    const auto rows = verify_solver(id, *run, *find_solver("expm"));
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].verdict, Verdict::pass) << id << ": " << rows[0].detail;
    EXPECT_LE(rows[0].errors->linf_rel, kExactTol);
  }
}

// Bad input is refused with a one-line CaseInputError, never a NaN downstream.
TEST(EdgeCases, BadInputRefused) {
  const Case& fb = *find_case("r3-fixed-base");
  EXPECT_THROW(build_case(fb, {{"k", -0.02}}), CaseInputError);    // non-physical
  EXPECT_THROW(build_case(fb, {{"T", 0}}), CaseInputError);        // empty interval
  EXPECT_THROW(build_case(fb, {{"n_out", 2.5}}), CaseInputError);  // not a count
  EXPECT_THROW(build_case(fb, {{"kk", 1}}), CaseInputError);       // unknown parameter
  EXPECT_THROW(build_case(fb, {{"s", NAN}}), CaseInputError);      // not a number
  const Case& nut = *find_case("r2-nutation");
  EXPECT_THROW(build_case(nut, {{"slow_start", 0.5}}), CaseInputError);  // a flag is 0 or 1
  EXPECT_THROW(build_case(nut, {{"slow_start", 2}}), CaseInputError);
  EXPECT_NO_THROW(build_case(nut, {{"slow_start", 0}}));
  EXPECT_NO_THROW(build_case(nut, {{"slow_start", 1}}));
  // s = 0 at ω² = kr: the circulation resonates, (5.20) and (5.36) do not exist.
  EXPECT_THROW(build_case(*find_case("r5-circulation"), {{"s", 0}, {"omega", 0.02}}), CaseInputError);
  EXPECT_THROW(build_case(*find_case("r5-resonance"), {{"s", 0}}), CaseInputError);
  try {
    build_case(fb, {{"k", -1}});
  } catch (const CaseInputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("k"), std::string::npos);
  }
}

// A general smooth input (a callable, not segments): the explicit and implicit solvers take
// it, the exact propagator says it cannot.  The input is the steady circulation written as a
// callable, so the segment case's closed form is the reference.
TEST(EdgeCases, SmoothInputRunsExceptOnExpm) {
  using namespace gyro::roitenberg;
  VerticalParams p;
  p.U = 0;
  p.R = INFINITY;
  const double v = 10, w = 0.05;
  SmoothManoeuvre in = [=](double t) {
    InputSample s;
    s.v = v;
    s.omega = w;
    s.psi = -w * t;
    return s;
  };
  const std::vector<double> times = uniform_times(0, 600, 60);
  const Problem<4> pr = make_problem(p, in, State4{}, times);
  SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-14;
  const auto r = solve<4>(get_solver("dopri5"), pr, o);
  ASSERT_EQ(r.status, SolveStatus::ok);
  const State4 xp = circulation_particular(p.s, p.k, p.r, v, w, p.g);
  const double scale = std::max(std::abs(xp[ALPHA]), std::abs(xp[GAMMA]));
  for (std::size_t i = 0; i < times.size(); ++i) {
    const State4 ref = circulation_solution(p, v, w, State4{}, times[i]);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.states[i][k], ref[k], 1e-8 * scale);  // adaptive rule
  }
  const auto e = solve<4>(get_solver("expm"), pr, o);
  EXPECT_EQ(e.status, SolveStatus::not_applicable);
  EXPECT_NE(e.message.find("smooth"), std::string::npos) << e.message;
}

// The WGS84 figure of the Earth in Merkin's cases: every solver still meets its rule (n/a only
// where the model says why), and the flag reaches the model — the exact latitude after the run
// or longitude moves by the ellipsoids' difference (a and f differ by 4e-5 and 0.6 %), far above
// rounding.
TEST(EdgeCases, MerkinCasesOnWgs84) {
  for (const char* id : {"m2-kinematics", "m5-gyroframe-merkin"}) {
    for (const auto& r : verify_all(id, {{"wgs84", 1}})) {
      if (r.verdict == Verdict::not_applicable) continue;
      EXPECT_EQ(r.verdict, Verdict::pass) << id << " " << r.solver << " " << r.check << ": " << r.detail;
    }
    const auto merkin = build_case(*find_case(id)), w = build_case(*find_case(id), {{"wgs84", 1}});
    const double T = merkin->times().back();
    const auto a = merkin->reference(T), b = w->reference(T);
    double d = 0;  // the largest change of a state (φ, λ; for m5 the default course is east, φ constant)
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    EXPECT_GT(d, 1e-9) << id;
  }
}
