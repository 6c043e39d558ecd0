// Merkin (1963) §5: Ishlinsky's gyroframe on the ellipsoidal Earth, (5.1) with the moments
// (5.3) (Merkin: the true vertical for any motion) and (5.4) (Ishlinsky, made for a sphere).
//
//   m5-gyroframe-merkin      reference α = β = γ = 0, ε from (5.3), φ, λ the exact rhumb line
//   m5-gyroframe-ishlinsky   the pseudo-horizon: tilt against ν of (1.6)
#include "reference_solvers.hpp"
#include "gyrobench/verification/text.hpp"
#include "case_registry.hpp"
#include "claim_ladder.hpp"
#include "merkin_case_common.hpp"
#include "gyrobench/verification/problem_case.hpp"

#include "gyrobench/reference/constants.hpp"
#include "gyrobench/reference/gyroframe.hpp"

#include <cstdio>

namespace gyro {

namespace {

using namespace merkin;
using constants::deg;

const std::vector<std::string> kNames = {"alpha", "beta", "gamma", "eps", "phi", "lambda"};


enum class Kind { east = 0, north = 1, curved = 2, accelerating = 3 };
const char* kKindNames[4] = {"east", "north", "curved", "accelerating"};

// Smooth ship motions.  heading χ clockwise from north; speed v0 + A sin(Ωt) for
// "accelerating"; heading χ0 + Ωt for "curved".
struct MotionSpec {
  Kind kind;
  double v0, chi0, A, Omega;
};

ShipMotion ship_motion(const MotionSpec& m) {
  return [m](double t) {
    double chi = m.chi0, chid = 0, v = m.v0, vd = 0, vdd = 0;
    if (m.kind == Kind::east) chi = 90 * deg;
    if (m.kind == Kind::north) chi = 0;
    double chidd = 0;
    if (m.kind == Kind::curved) {  // the heading swings ±A (rad) about χ0 with frequency Ω
      chi = m.chi0 + m.A * std::sin(m.Omega * t);
      chid = m.A * m.Omega * std::cos(m.Omega * t);
      chidd = -m.A * m.Omega * m.Omega * std::sin(m.Omega * t);
    }
    if (m.kind == Kind::accelerating) {
      v = m.v0 + m.A * std::sin(m.Omega * t);
      vd = m.A * m.Omega * std::cos(m.Omega * t);
      vdd = -m.A * m.Omega * m.Omega * std::sin(m.Omega * t);
    }
    const double s = std::sin(chi), c = std::cos(chi);
    // v_E = v sin χ, v_N = v cos χ and two derivatives.
    return ShipVelocity{v * s, v * c, vd * s + v * c * chid, vd * c - v * s * chid,
                        vdd * s + 2 * vd * c * chid - v * s * chid * chid + v * c * chidd,
                        vdd * c - 2 * vd * s * chid - v * c * chid * chid - v * s * chidd};
  };
}

// The exact latitude and longitude for the rhumb-line motions (east, north, accelerating).
std::array<double, 2> rhumb(const Ellipsoid& E, const MotionSpec& m, double phi0, double t) {
  double chi = m.chi0;
  if (m.kind == Kind::east) chi = 90 * deg;
  if (m.kind == Kind::north) chi = 0;
  if (m.kind == Kind::curved) throw std::logic_error("rhumb: the curved motion is not a rhumb line");
  const double s = m.v0 * t + (m.kind == Kind::accelerating ? m.A * (1 - std::cos(m.Omega * t)) / m.Omega : 0.0);
  return rhumb_line(E, phi0, 0.0, chi, s);
}

Gyroframe frame_of(const ParamMap& v, Moments mo, double R_sphere = 0) {
  return {v.at("B"), v.at("ml"), mo, R_sphere};
}

MotionSpec motion_of(const ParamMap& v) {
  const int k = static_cast<int>(v.at("motion"));
  if (k < 0 || k > 3) throw CaseInputError("motion must be 0 (east), 1 (north), 2 (curved) or 3 (accelerating)");
  if (static_cast<Kind>(k) == Kind::curved) return {Kind::curved, v.at("v"), v.at("chi_deg") * deg, 10 * deg, 2 * std::numbers::pi / 20000};
  return {static_cast<Kind>(k), v.at("v"), v.at("chi_deg") * deg, 0.3 * v.at("v"), 2 * std::numbers::pi / 1800};
}

// ε of (5.3) at a state of the motion; refuses the degenerate cases.
double merkin_eps(const Ellipsoid& E, const Gyroframe& G, double phi, const ShipVelocity& sv) {
  const FrameInputs in = frame_inputs(E, phi, sv);
  const double c = merkin_cos_eps(G, in);
  if (!std::isfinite(c))
    throw CaseInputError(format("m5-gyroframe-merkin: (5.3)'s ml w*_y/(2B omega) is not finite for B = %g, ml = %g, v = %g: "
                                "out of range", G.B, G.ml, std::hypot(sv.vE, sv.vN)));
  if (std::abs(c) >= 0.999)
    throw CaseInputError(format("m5-gyroframe-merkin: (5.3) needs |cos eps| < 1; here ml w*_y/(2B omega) = %.4g: raise B/ml", c));
  if (std::abs(c) < 1e-6)
    throw CaseInputError("m5-gyroframe-merkin: 2B cos eps = ml w*_y/omega ~ 0 (a base at rest, or no horizontal specific force): "
                         "(5.1) degenerates; move the ship");
  return std::acos(c);
}

// (5.3) with M'_x = 0 is realisable only while ml w*_y/(2B ω) stays inside (−1, 1) and away
// from 0 (where (5.1) divides by cos ε).  Sampled along the motion at its start latitude.
bool merkin_condition_holds(const Ellipsoid& E, const Gyroframe& G, const MotionSpec& m, double phi0, double T, double* worst) {
  const ShipMotion sm = ship_motion(m);
  double lo = 1, hi = 0;
  for (int i = 0; i <= 400; ++i) {
    const double c = std::abs(merkin_cos_eps(G, frame_inputs(E, phi0, sm(T * i / 400))));
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  if (worst) *worst = lo;
  return lo > 1e-3 && hi < 0.999;
}

// Max |α|, |β|, |γ| along a run of Merkin's frame (start on the equilibrium + `pert`).
double merkin_drift(const Ellipsoid& E, const Gyroframe& G, const MotionSpec& m, double phi0, double T,
                    const char* solver, double pert, long* evals = nullptr) {
  const ShipMotion sm = ship_motion(m);
  const State<6> x0{pert, pert, pert, merkin_eps(E, G, phi0, sm(0)), phi0, 0.0};
  const Problem<6> pr = make_gyroframe_problem(E, G, sm, x0, uniform_times(0, T, 200));
  SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.dt = 5.0;
  const auto r = solve<6>(solver, pr, o);
  if (r.status != SolveStatus::ok) throw std::runtime_error(std::string("m5-gyroframe-merkin: ") + solver + ": " + r.message);
  if (evals) *evals = r.counters.rhs_evals;
  double d = 0;
  for (const auto& x : r.states) d = std::max({d, std::abs(x[0]), std::abs(x[1]), std::abs(x[2])});
  return d;
}

std::vector<ClaimResult> merkin_frame_claims(const ParamMap& v) {
  std::vector<ClaimResult> out;
  const Ellipsoid E = case_ellipsoid(v);
  const Gyroframe G = frame_of(v, Moments::merkin);
  const double T = v.at("T");
  std::string per, skipped;
  double worst = 0;
  // East-going motions keep the transverse specific force w*_y of one sign; a course with a
  // north component and a varying speed, or a swinging heading, drives ml w*_y/ω through 0.
  std::vector<std::pair<MotionSpec, double>> runs;
  for (double lat : {10.0, 40.0, 75.0}) {
    runs.push_back({{Kind::east, v.at("v"), 0, 0, 1}, lat});
    runs.push_back({{Kind::north, v.at("v"), 0, 0, 1}, lat});
    runs.push_back({{Kind::curved, v.at("v"), 90 * deg, 10 * deg, 2 * std::numbers::pi / 20000}, lat});
    runs.push_back({{Kind::accelerating, v.at("v"), 90 * deg, 0.3 * v.at("v"), 2 * std::numbers::pi / 1800}, lat});
    runs.push_back({{Kind::accelerating, v.at("v"), 35 * deg, 0.3 * v.at("v"), 2 * std::numbers::pi / 1800}, lat});
  }
  int used = 0;
  for (const auto& [m, lat] : runs) {
    double low = 0;
    if (!merkin_condition_holds(E, G, m, lat * deg, T, &low)) {
      skipped += std::string(kKindNames[static_cast<int>(m.kind)]) + format("(course %.0f deg, %.0f deg, min |cos eps| %.1e) ", m.chi0 / deg, lat, low);
      continue;
    }
    ++used;
  }
  // The bound per run: the adaptive rule's 1e-8 at rtol 1e-10, amplified by 1/min|cos ε| —
  // (5.1) divides the first and third equations by 2B cos ε, so errors in the angles grow by
  // that factor.  The claim holds when every run stays inside its bound.
  double worst_ratio = 0;
  for (const std::string& solver : invariant_panel()) {
    double d = 0;
    for (const auto& [m, lat] : runs) {
      double low = 0;
      if (!merkin_condition_holds(E, G, m, lat * deg, T, &low)) continue;
      const double drift = merkin_drift(E, G, m, lat * deg, T, solver.c_str(), 0.0);
      d = std::max(d, drift);
      worst_ratio = std::max(worst_ratio, drift / (1e-8 / low));
    }
    per += solver + format(" %.1e; ", d);
    worst = std::max(worst, d);
  }
  ClaimResult c;
  c.name = "true-vertical";
  c.source = "Merkin (1963) (5.3)";
  c.statement = "with the moments (5.3) the frame keeps alpha = beta = gamma = 0 (the true vertical and meridian) for any motion";
  c.truth = "(5.1) integrated from the equilibrium: " + std::to_string(used) +
            " runs (east, north, swinging heading, accelerating) at 10, 40, 75 deg, T = " + format("%.0f s", T);
  c.printed = "alpha = beta = gamma = 0";
  c.computed = "max |alpha, beta, gamma| per solver (rtol 1e-10; rk4 dt 5 s): " + per;
  c.expected = 0;
  c.observed = worst;
  c.holds = worst_ratio <= 1;
  c.computed += format("largest drift / (1e-8 / min|cos eps|) = %.2f", worst_ratio);
  c.status = c.holds ? "confirmed" : "deviates";
  c.detail = c.computed + (skipped.empty() ? std::string() : "; not realisable with M'_x = 0 (cos eps leaves (1e-3, 0.999)): " + skipped);
  out.push_back(c);
  {
    ClaimResult d;
    d.name = "realisable";
    d.statement = "(5.3) with M'_x = 0 can be met for any motion (2B cos eps = ml w*_y/omega)";
    d.truth = "ml w*_y/(2B omega) sampled along " + std::to_string(runs.size()) + " motions";
    d.expected = static_cast<double>(runs.size());
    d.observed = used;
    d.holds = used == static_cast<int>(runs.size());
    d.detail = std::to_string(runs.size() - static_cast<std::size_t>(used)) + " of " + std::to_string(runs.size()) +
               " motions drive cos eps to 0 or past 1, where (5.1) degenerates (M'_x, free in (5.3), must then be used): " + skipped;
    out.push_back(d);
  }
  {
    // Stability: a start 1e-4 rad off in α, β, γ; the envelope over T.
    const MotionSpec m = motion_of(v);
    const double phi0 = v.at("lat0_deg") * deg;
    const double env = merkin_drift(E, G, m, phi0, T, reference_solver(ReferenceKind::smooth).c_str(), 1e-4);
    const double env78 = merkin_drift(E, G, m, phi0, T, reference_solver(ReferenceKind::tight).c_str(), 1e-4);
    const double env_small = merkin_drift(E, G, m, phi0, T, reference_solver(ReferenceKind::tight).c_str(), 1e-5);
    ClaimResult s;
    s.name = "perturbed-envelope";
    s.statement = "a start 1e-4 rad off the equilibrium stays bounded (the equilibrium of (5.1) with (5.3) is stable)";
    s.truth = "(5.1) by dopri5 and fehlberg78 at rtol 1e-10 over T, starts 1e-4 and 1e-5 rad off in alpha, beta, gamma";
    s.expected = 1e-4;
    s.observed = env;
    s.holds = env < 1e-2;  // bounded: within 100x of the start over T
    s.detail = format("envelope max |alpha, beta, gamma| over %.0f s: %.3e rad from 1e-4 (dopri5), ", T, env) +
               format("%.3e (fehlberg78); %.3e from 1e-5", env78, env_small) +
               format(": growth x%.1f and x%.1f", env78 / 1e-4, env_small / 1e-5) +
               (std::abs(env78 / 1e-4 - env_small / 1e-5) < 0.1 * env78 / 1e-4 ? " (linear: a growing mode of the equilibrium)" : " (not linear)");
    out.push_back(s);
  }
  return out;
}

// ---- Ishlinsky's moments on the true-gravity model -------------------------------------------
// The stationary equilibrium: γ = 0 and α = 0 by the second and third equations; β and c =
// 2B cos ε/ml from the first and fourth: c (ω cos β − ω1 sin β) = g sin β,
// c = R (ω sin β + ω1 cos β), with ω1 = U cos φ, ω = U sin φ at rest.  Solved by bisection.
double ishlinsky_tilt(const Ellipsoid& E, double phi, double R) {
  const double w1 = E.U * std::cos(phi), w = E.U * std::sin(phi);
  auto f = [&](double b) {
    const double c = R * (w * std::sin(b) + w1 * std::cos(b));
    return c * (w * std::cos(b) - w1 * std::sin(b)) - E.g * std::sin(b);
  };
  // f(0) = R ω1 ω ≥ 0 and f(0.02) < 0: one root in between; at the equator and the pole
  // (ω ω1 = 0) the root is β = 0 itself.
  if (!(f(0.0) > 0)) return 0.0;
  double lo = 0, hi = 0.02;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((f(mid) > 0) == (f(lo) > 0)) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<ClaimResult> ishlinsky_claims(const ParamMap& v) {
  std::vector<ClaimResult> out;
  const Ellipsoid E = case_ellipsoid(v);
  double worst = 0;
  std::string rows;
  for (double lat = 10; lat <= 80.001; lat += 10) {
    const double phi = lat * deg, tilt = ishlinsky_tilt(E, phi, R1(E, phi)), nu = deflection_exact(E, phi);
    worst = std::max(worst, std::abs(tilt - nu) / nu);
    rows += format("%.0f deg: %.4f' vs %.4f'; ", lat, tilt / constants::arcmin, nu / constants::arcmin);
  }
  ClaimResult c;
  c.name = "pseudo-horizon";
  c.source = "Merkin (1963) §5, (5.4)";
  c.statement = "with Ishlinsky's moments (5.4), made for a sphere, the frame shows the pseudo-horizon, tilted by about nu of (1.6)";
  c.truth = "the stationary equilibrium of (5.1) with (5.4) in the true-gravity model (R = R1 at the latitude) against the exact "
            "deflection, 10-80 deg";
  c.printed = "tilt ~ nu";
  c.computed = format("max |tilt - nu| / nu = %.2e", worst);
  c.expected = 0;
  c.observed = worst;
  // Both are the same first-order quantity (R1 U²/2g) sin 2φ; they differ by O(U² R1/g) = 3e-3
  // relative: a bound of 1e-2.
  c.holds = worst <= 1e-2;
  c.status = c.holds ? "confirmed" : "deviates";
  c.detail = c.computed + "; tilt vs exact nu: " + rows;
  out.push_back(c);
  {
    // The equilibrium found directly must be an equilibrium of the ODE: integrate from it.
    const double phi = v.at("lat0_deg") * deg, R = R1(E, phi), b = ishlinsky_tilt(E, phi, R);
    const double cc = R * (E.U * std::sin(phi) * std::sin(b) + E.U * std::cos(phi) * std::cos(b));
    const Gyroframe G = frame_of(v, Moments::ishlinsky, R);
    const double ce = cc * G.ml / (2 * G.B);
    if (std::abs(ce) < 1) {
      const State<6> x0{0, b, 0, std::acos(ce), phi, 0};
      const ShipMotion rest = [](double) { return ShipVelocity{0, 0, 0, 0, 0, 0}; };
      const Problem<6> pr = make_gyroframe_problem(E, G, rest, x0, uniform_times(0, v.at("T"), 100));
      SolverOptions o;
      o.rtol = 1e-12;
      o.atol = 1e-15;
      const auto r = solve_reference<6>(ReferenceKind::smooth, pr, o);
      double d = 0;
      if (r.status == SolveStatus::ok)
        for (const auto& x : r.states) d = std::max({d, std::abs(x[0]), std::abs(x[1] - b), std::abs(x[2])});
      else d = INFINITY;
      out.push_back(check_claim("equilibrium-holds", "", "the tilted equilibrium is a rest point of (5.1) with (5.4)",
                                "dopri5 at rtol 1e-12 from it, over T", "", d / b, 1e-6, format("drift / tilt = %.1e", d / b)));
    }
  }
  {
    // On a moving ship (east, the case's speed): the mean tilt over the run against ν.
    const double phi = v.at("lat0_deg") * deg, R = R1(E, phi), b = ishlinsky_tilt(E, phi, R);
    const Gyroframe G = frame_of(v, Moments::ishlinsky, R);
    const MotionSpec m{Kind::east, v.at("v"), 0, 0, 1};
    const ShipMotion sm = ship_motion(m);
    const double V = v.at("v") + R1(E, phi) * E.U * std::cos(phi);
    const double ce = G.ml * V / (2 * G.B);  // (5.4): 2B cos ε' = ml V
    if (std::abs(ce) < 1) {
      const std::vector<double> times = uniform_times(0, v.at("T"), 400);
      const State<6> x0{0, b, 0, std::acos(ce), phi, 0};
      SolverOptions o;
      o.rtol = 1e-11;
      o.atol = 1e-14;
      const auto r = solve_reference<6>(ReferenceKind::smooth, make_gyroframe_problem(E, G, sm, x0, times), o);
      double mean = 0;
      if (r.status == SolveStatus::ok)
        for (const auto& x : r.states) mean += std::hypot(x[0], x[1]) / static_cast<double>(r.states.size());
      const double nu = deflection_exact(E, phi);
      ClaimResult mv;
      mv.name = "pseudo-horizon-moving";
      mv.statement = "on a ship moving east the frame with (5.4) still shows about the pseudo-horizon";
      mv.truth = "(5.1) with (5.4) by dopri5 over T from the stationary tilt, mean tilt against nu";
      mv.expected = nu;
      mv.observed = mean;
      mv.holds = std::abs(mean - nu) / nu <= 0.2;  // a mean over a finite run: within 20%
      mv.detail = format("mean tilt %.4f' against nu %.4f' at v_E = %.3g m/s", mean / constants::arcmin, nu / constants::arcmin, v.at("v"));
      out.push_back(mv);
    }
  }
  return out;
}

std::vector<Figure> ishlinsky_figures(const ParamMap& v) {
  const Ellipsoid E = case_ellipsoid(v);
  Figure f{"tilt", "Ishlinsky's frame on the ellipsoid: equilibrium tilt against the deflection nu", "latitude [deg]",
           "angle [arcmin]", false, false, {}};
  Series a, b, c;
  a.label = "frame tilt, (5.1) with (5.4), stationary";
  b.label = "nu, exact";
  c.label = "nu, (1.6)";
  for (double lat = 0; lat <= 80.001; lat += 2) {
    a.x.push_back(lat);
    a.y.push_back(ishlinsky_tilt(E, lat * deg, R1(E, lat * deg)) / constants::arcmin);
    b.x.push_back(lat);
    b.y.push_back(deflection_exact(E, lat * deg) / constants::arcmin);
    c.x.push_back(lat);
    c.y.push_back(deflection_16(E, lat * deg) / constants::arcmin);
  }
  f.series = {a, b, c};
  return {f};
}

std::vector<ParamSpec> frame_params(double B, double ml) {
  return {{"B", B, "N m s", "momentum of each gyro", Domain::positive},
          {"ml", ml, "kg m", "pendulosity", Domain::positive},
          {"lat0_deg", 45.0, "deg", "start latitude", Domain::any},
          {"v", 10.0, "m/s", "ship speed", Domain::nonnegative},
          {"chi_deg", 90.0, "deg", "course for the accelerating motion (90: east)", Domain::any},
          {"motion", 3.0, "", "0 east, 1 north, 2 swinging heading (claims only: no exact latitude), 3 accelerating", Domain::whole, 3},
          {"T", 10000.0, "s", "end time (about two Schuler periods)", Domain::positive},
          {"n_out", 200.0, "", "number of output intervals", Domain::count},
          ellipsoid_param()};
}

}  // namespace

void register_merkin_gyroframe_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"m5-gyroframe-merkin", "Ishlinsky's gyroframe with Merkin's moments: the true vertical for any motion",
               "Merkin (1963)", "§5", "(5.1)-(5.3)", CaseKind::invariant,
               "alpha = beta = gamma = 0, eps from (5.3) along the motion, phi and lambda the exact rhumb line"},
      frame_params(15.0, 1.0),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const Ellipsoid E = case_ellipsoid(v);
        const Gyroframe G = frame_of(v, Moments::merkin);
        const MotionSpec m = motion_of(v);
        if (m.kind == Kind::curved)
          throw CaseInputError("m5-gyroframe-merkin: the run needs a rhumb-line motion (0, 1 or 3) for its exact latitude; "
                               "the curved motion is covered by the claims");
        if (!(v.at("v") > 0)) throw CaseInputError("m5-gyroframe-merkin: at rest (5.3) needs cos eps = 0 and (5.1) degenerates: give v > 0");
        if (std::abs(v.at("lat0_deg")) > 80) throw CaseInputError("m5-gyroframe-merkin: |lat0_deg| must be <= 80");
        const double phi0 = v.at("lat0_deg") * deg;
        const ShipMotion sm = ship_motion(m);
        const State<6> x0{0, 0, 0, merkin_eps(E, G, phi0, sm(0)), phi0, 0};
        // (5.3) must hold along the whole motion, not only at the start: where ml w*_y/(2B omega)
        // leaves (-1, 1) or reaches 0 the frame equations (5.1) degenerate and a solver only
        // creeps on until its step budget.  Checked on the exact latitude at 1000 instants (and
        // at every output time), so a bad input is refused before any work.
        {
          const double T = v.at("T");
          std::vector<double> ts = uniform_times(0, T, 1000);
          const std::vector<double> outs = uniform_times(0, T, static_cast<int>(v.at("n_out")));
          ts.insert(ts.end(), outs.begin(), outs.end());
          for (double t : ts) {
            const double lat = rhumb(E, m, phi0, t)[0];
            if (!(std::abs(lat) <= 80 * deg))
              throw CaseInputError(format("m5-gyroframe-merkin: the motion reaches latitude %.1f deg at t = %.6g s (beyond "
                                          "80 deg); shorten T", lat / deg, t));
            const double c = merkin_cos_eps(G, frame_inputs(E, lat, sm(t)));
            if (!std::isfinite(c) || std::abs(c) >= 0.999 || std::abs(c) < 1e-6)
              throw CaseInputError(format("m5-gyroframe-merkin: (5.3) needs 0 < |cos eps| < 1 along the motion; at t = %.6g s "
                                          "ml w*_y/(2B omega) = %.4g (raise B/ml, or change the motion)", t, c));
          }
        }
        Problem<6> pr = make_gyroframe_problem(E, G, sm, x0, uniform_times(0, v.at("T"), static_cast<int>(v.at("n_out"))));
        auto ref = [E, G, m, phi0, sm](double t) {
          const auto pl = rhumb(E, m, phi0, t);
          return State<6>{0, 0, 0, std::acos(merkin_cos_eps(G, frame_inputs(E, pl[0], sm(t)))), pl[0], pl[1]};
        };
        // Rates: the frame's own oscillation sqrt(ml g omega1/(2B cos eps)) ~ 5e-3 and the
        // motion's 3.5e-3 1/s; 1e-2 keeps the step ladder in the asymptotic range.
        return std::make_unique<ProblemCaseRun<6>>(kNames, std::move(pr), std::nullopt, ref, 1e-2);
      },
      merkin_frame_claims));
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"m5-gyroframe-ishlinsky", "Ishlinsky's moments (5.4) on the ellipsoid: the pseudo-horizon", "Merkin (1963)", "§5",
               "(5.1), (5.4), (1.6)", CaseKind::asymptotic,
               "the run: the stationary tilted equilibrium (reference: itself); claims: the tilt against nu"},
      frame_params(3000.0, 1.0),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const Ellipsoid E = case_ellipsoid(v);
        const double phi = v.at("lat0_deg") * deg;
        if (std::abs(v.at("lat0_deg")) > 80) throw CaseInputError("m5-gyroframe-ishlinsky: |lat0_deg| must be <= 80");
        const double R = R1(E, phi), b = ishlinsky_tilt(E, phi, R);
        const Gyroframe G = frame_of(v, Moments::ishlinsky, R);
        const double ce = R * E.U * (std::sin(phi) * std::sin(b) + std::cos(phi) * std::cos(b)) * G.ml / (2 * G.B);
        if (!(std::abs(ce) < 1)) throw CaseInputError("m5-gyroframe-ishlinsky: 2B cos eps' = ml V needs B/ml > V/2: raise B");
        const State<6> x0{0, b, 0, std::acos(ce), phi, 0};
        const ShipMotion rest = [](double) { return ShipVelocity{0, 0, 0, 0, 0, 0}; };
        Problem<6> pr = make_gyroframe_problem(E, G, rest, x0, uniform_times(0, v.at("T"), static_cast<int>(v.at("n_out"))));
        return std::make_unique<ProblemCaseRun<6>>(kNames, std::move(pr), std::nullopt, [x0](double) { return x0; }, 5e-3);
      },
      ishlinsky_claims, ishlinsky_figures));
}

}  // namespace gyro
