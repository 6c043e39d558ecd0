// Merkin (1963) §5: Ishlinsky's gyroframe on the ellipsoidal Earth, (5.1) with Merkin's moments
// (5.3): the true vertical for any motion.  (Ishlinsky's (5.4): ishlinsky.cpp.)
//
//   m5-gyroframe-merkin      reference α = β = γ = 0, ε from (5.3), φ, λ the exact rhumb line
#include "gyrobench/cases/merkin.hpp"
#include "gyrobench/cases/merkin/gyroframe_case.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/problem_case.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/gyroframe.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <random>

namespace gyro {

namespace {

using namespace merkin;
using namespace gyroframe_case;
using constants::deg;

// ε of (5.3) at a state of the motion; refuses the degenerate cases.
double merkin_eps(const Ellipsoid& E, const Gyroframe& G, double phi, const ShipVelocity& sv) {
  const FrameInputs in = frame_inputs(E, phi, sv);
  const double c = merkin_cos_eps(G, in);
  if (!std::isfinite(c))
    throw CaseInputError(
        fmt::format("m5-gyroframe-merkin: (5.3)'s ml w*_y/(2B omega) is not finite for B = {:g}, ml = {:g}, v = {:g}: "
                    "out of range",
                    G.B, G.ml, std::hypot(sv.vE, sv.vN)));
  if (std::abs(c) >= 0.999)
    throw CaseInputError(
        fmt::format("m5-gyroframe-merkin: (5.3) needs |cos eps| < 1; here ml w*_y/(2B omega) = {:.4g}: raise B/ml", c));
  if (std::abs(c) < 1e-6)
    throw CaseInputError(
        "m5-gyroframe-merkin: 2B cos eps = ml w*_y/omega ~ 0 (a base at rest, or no horizontal specific force): "
        "(5.1) degenerates; move the ship");
  return std::acos(c);
}

// (5.3) with M'_x = 0 is realisable only while ml w*_y/(2B ω) stays inside (−1, 1) and away
// from 0 (where (5.1) divides by cos ε).  Sampled along the motion at its start latitude.
bool merkin_condition_holds(const Ellipsoid& E, const Gyroframe& G, const MotionSpec& m, double phi0, double T,
                            double* worst) {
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
                    const Solver& solver, double pert, long* evals = nullptr) {
  const ShipMotion sm = ship_motion(m);
  const State<6> x0{pert, pert, pert, merkin_eps(E, G, phi0, sm(0)), phi0, 0.0};
  const Problem<6> pr = make_gyroframe_problem(E, G, sm, x0, uniform_times(0, T, 200));
  SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.dt = 5.0;
  const auto r = solve<6>(solver, pr, o);
  if (r.status != SolveStatus::ok) throw FailureError("m5-gyroframe-merkin: " + solver.id + ": " + r.message);
  if (evals) *evals = r.counters.rhs_evals;
  double d = 0;
  for (const auto& x : r.states) d = std::max({d, std::abs(x[0]), std::abs(x[1]), std::abs(x[2])});
  return d;
}

// (5.1) at alpha = beta = gamma = 0 with the moments (5.3) (M'_x = 0): the model's rates of alpha,
// beta, gamma vanish and its rate of eps is d/dt of (5.3)'s eps — the reduction (5.1) -> (5.2) ->
// (5.3), at random instants of random motions (latitude, velocity and its two derivatives).
ClaimRecord reduction_claim(const Ellipsoid& E, const Gyroframe& G) {
  std::mt19937 gen(5u);
  std::uniform_real_distribution<double> u(-1, 1);
  double angles = 0, eps_rate = 0;
  int used = 0;
  for (int tries = 0; used < 64 && tries < 10000; ++tries) {
    const double phi = 80 * deg * u(gen);
    const ShipVelocity sv{15 * u(gen), 15 * u(gen), 0.1 * u(gen), 0.1 * u(gen), 1e-3 * u(gen), 1e-3 * u(gen)};
    const FrameInputs in = frame_inputs(E, phi, sv);
    const double c = merkin_cos_eps(G, in);
    if (!(std::abs(c) > 1e-2 && std::abs(c) < 0.99)) continue;  // (5.3) realisable, (5.1) not degenerate
    ++used;
    const double eps = std::acos(c);
    const Problem<6> pr = make_gyroframe_problem(E, G, [sv](double) { return sv; }, {0, 0, 0, eps, phi, 0}, {0.0});
    State<6> dx;
    pr.rhs({0, 0, 0, eps, phi, 0}, dx, 0.0);
    angles = std::max({angles, std::abs(dx[0]) / std::abs(in.omega), std::abs(dx[1]) / std::abs(in.omega),
                       std::abs(dx[2]) / std::abs(in.omega)});
    // (5.3): cos eps = ml w*_y / (2B omega), so d(cos eps)/dt = ml (w*_y' omega - w*_y omega') / (2B omega^2).
    const double dcos = G.ml * (in.wy_dot * in.omega - in.wy * in.omega_dot) / (2 * G.B * in.omega * in.omega);
    const double want = -dcos / std::sin(eps);
    eps_rate = std::max(eps_rate, std::abs(dx[3] - want) / std::max(std::abs(want), std::abs(in.omega)));
  }
  // (5.4) from (5.3), as the text gets it: w* replaced by the sphere's full acceleration (3.10)
  // (w_x = V', w_y = omega0 V) and omega1 = V/R, omega = omega0.  Then (5.3) gives M'_y = d/dt(ml V)
  // - ml V' = 0, 2B cos eps = ml V and N = -2B (V/R) sin eps = -4B^2 sin eps cos eps/(R ml): each
  // evaluated at random V, V', omega0, omega0', against (5.4) (the first by its d/dt written out).
  double sphere = 0;
  for (int n = 0; n < 64; ++n) {
    const double V = 300 + 200 * u(gen), V_dot = 0.1 * u(gen), w0 = 1e-4 * (1.5 + u(gen)), w0_dot = 1e-8 * u(gen);
    const double R = E.a, wy = w0 * V, wy_dot = w0_dot * V + w0 * V_dot, eps = 0.75 + 0.6 * u(gen);
    const double My = G.ml * (wy_dot * w0 - wy * w0_dot) / (w0 * w0) - G.ml * V_dot;  // (5.3), M'_x = 0
    const double B = G.ml * wy / w0 / (2 * std::cos(eps));                            // (5.3): 2B cos eps
    const double N53 = -2 * B * (V / R) * std::sin(eps);                              // (5.3): -2B omega1 sin eps
    const double N54 = -4 * B * B * std::sin(eps) * std::cos(eps) / (R * G.ml);       // (5.4)
    sphere = std::max({sphere, std::abs(My) / (G.ml * (std::abs(V_dot) + std::abs(wy))),
                       std::abs(2 * B * std::cos(eps) - G.ml * V) / (G.ml * V), std::abs(N53 - N54) / std::abs(N54)});
  }
  const double worst = std::max({angles, eps_rate, sphere});
  // Rates built from terms ~omega by a few dozen operations and one division by 2B cos eps
  // (|cos eps| >= 1e-2): 1e-12 of omega allows 1e-16 times 1e4.
  return check_claim({.claim = "reduction-5.2-5.4",
                      .source = merkin_1963({cite::eqs(5, 2, 4)}),
                      .statement = "(5.1) at alpha = beta = gamma = 0 reduces to (5.2), solved by (5.3): with its "
                                   "moments the angles stay still and eps follows (5.3); with the sphere's (3.10) "
                                   "(5.3) gives Ishlinsky's (5.4)",
                      .truth = "the model of (5.1) solved for the rates, at 64 random instants of random motions "
                               "(latitude within 80 deg, speeds 15 m/s, their two derivatives); (5.3)'s moments "
                               "evaluated with (3.10) at 64 random V, V', omega0, omega0', eps against (5.4)"},
                     {.printed = "(5.2)-(5.3)",
                      .measured = worst,
                      .bound = 1e-12,
                      .computed = fmt::format("angle rates {:.1e} of omega; eps rate against d/dt (5.3) {:.1e}; "
                                              "on a sphere with (5.4): {:.1e}",
                                              angles, eps_rate, sphere)});
}

std::vector<ClaimRecord> merkin_frame_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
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
      skipped += std::string(kKindNames[static_cast<int>(m.kind)]) +
                 fmt::format("(course {:.0f} deg, {:.0f} deg, min |cos eps| {:.1e}) ", m.chi0 / deg, lat, low);
      continue;
    }
    ++used;
  }
  // The bound per run: the adaptive rule's 1e-8 at rtol 1e-10, amplified by 1/min|cos ε| —
  // (5.1) divides the first and third equations by 2B cos ε, so errors in the angles grow by
  // that factor.  The claim holds when every run stays inside its bound.
  double worst_ratio = 0;
  for (const Solver* panel_solver : invariant_panel()) {
    const Solver& solver = *panel_solver;
    double d = 0;
    for (const auto& [m, lat] : runs) {
      double low = 0;
      if (!merkin_condition_holds(E, G, m, lat * deg, T, &low)) continue;
      const double drift = merkin_drift(E, G, m, lat * deg, T, solver, 0.0);
      d = std::max(d, drift);
      worst_ratio = std::max(worst_ratio, drift / (1e-8 / low));
    }
    per += solver.id + fmt::format(" {:.1e}; ", d);
    worst = std::max(worst, d);
  }
  // Judged on the drift over its expected size: 1e-8 rad (the solvers' rtol 1e-10 over the run) per
  // unit of 1/min|cos eps|, where (5.1) divides by 2B cos eps.
  ClaimRecord c = check_claim(
      {.claim = "true-vertical",
       .source = merkin_1963({cite::eq(5, 3)}),
       .statement = "with the moments (5.3) the frame keeps alpha = beta = gamma = 0 (the true vertical and meridian) "
                    "for any motion",
       .truth =
           "(5.1) integrated from the equilibrium: " + std::to_string(used) +
           " runs (east, north, swinging heading, accelerating) at 10, 40, 75 deg, T = " + fmt::format("{:.0f} s", T)},
      {.printed = "alpha = beta = gamma = 0",
       .measured = worst_ratio,
       .bound = 1.0,
       .computed = "max |alpha, beta, gamma| per solver (rtol 1e-10; rk4 dt 5 s): " + per +
                   fmt::format("largest drift / (1e-8 / min|cos eps|) = {:.2f}", worst_ratio)});
  c.detail =
      c.computed +
      (skipped.empty() ? std::string() : "; not realisable with M'_x = 0 (cos eps leaves (1e-3, 0.999)): " + skipped);
  out.push_back(c);
  {
    ClaimRecord d =
        observation_claim({.claim = "realisable",
                           .statement = "(5.3) with M'_x = 0 can be met for any motion (2B cos eps = ml w*_y/omega)",
                           .truth = "ml w*_y/(2B omega) sampled along " + std::to_string(runs.size()) + " motions"},
                          {.measured = static_cast<double>(runs.size()) - used,
                           .bound = 0,
                           .computed = std::to_string(runs.size() - static_cast<std::size_t>(used)) + " of " +
                                       std::to_string(runs.size()) + " motions not realisable"});
    d.detail =
        std::to_string(runs.size() - static_cast<std::size_t>(used)) + " of " + std::to_string(runs.size()) +
        " motions drive cos eps to 0 or past 1, where (5.1) degenerates (M'_x, free in (5.3), must then be used): " +
        skipped;
    out.push_back(d);
  }
  {
    // Stability: a start 1e-4 rad off in alpha, beta, gamma; the envelope over T.
    const MotionSpec m = motion_of(v);
    const double phi0 = v.at("lat0_deg") * deg;
    const double env = merkin_drift(E, G, m, phi0, T, reference_solver(ReferenceKind::smooth), 1e-4);
    const double env78 = merkin_drift(E, G, m, phi0, T, reference_solver(ReferenceKind::tight), 1e-4);
    const double env_small = merkin_drift(E, G, m, phi0, T, reference_solver(ReferenceKind::tight), 1e-5);
    // Bounded: within 100x of the start over T.
    ClaimRecord s = observation_claim(
        {.claim = "perturbed-envelope",
         .statement =
             "a start 1e-4 rad off the equilibrium stays bounded (the equilibrium of (5.1) with (5.3) is stable)",
         .truth =
             "(5.1) by dopri5 and fehlberg78 at rtol 1e-10 over T, starts 1e-4 and 1e-5 rad off in alpha, beta, gamma"},
        {.measured = env, .bound = 1e-2, .computed = fmt::format("envelope {:.3e} rad from 1e-4", env)});
    s.detail =
        fmt::format("envelope max |alpha, beta, gamma| over {:.0f} s: {:.3e} rad from 1e-4 (dopri5), ", T, env) +
        fmt::format("{:.3e} (fehlberg78); {:.3e} from 1e-5", env78, env_small) +
        fmt::format(": growth x{:.1f} and x{:.1f}", env78 / 1e-4, env_small / 1e-5) +
        (std::abs(env78 / 1e-4 - env_small / 1e-5) < 0.1 * env78 / 1e-4 ? " (linear: a growing mode of the equilibrium)"
                                                                        : " (not linear)");
    out.push_back(s);
  }
  out.push_back(reduction_claim(E, G));
  return out;
}

}  // namespace

void register_merkin_gyroframe_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"m5-gyroframe-merkin", "Ishlinsky's gyroframe with Merkin's moments: the true vertical for any motion",
               "Merkin (1963)", "§5", merkin_1963({cite::eqs(5, 1, 3)}), CaseKind::invariant,
               "alpha = beta = gamma = 0, eps from (5.3) along the motion, phi and lambda the exact rhumb line",
               kSystemMerkin},
      frame_params(15.0, 1.0),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const Ellipsoid E = case_ellipsoid(v);
        const Gyroframe G = frame_of(v, Moments::merkin);
        const MotionSpec m = motion_of(v);
        if (m.kind == Kind::curved)
          throw CaseInputError(
              "m5-gyroframe-merkin: the run needs a rhumb-line motion (0, 1 or 3) for its exact latitude; "
              "the curved motion is covered by the claims");
        if (!(v.at("v") > 0))
          throw CaseInputError(
              "m5-gyroframe-merkin: at rest (5.3) needs cos eps = 0 and (5.1) degenerates: give v > 0");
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
              throw CaseInputError(
                  fmt::format("m5-gyroframe-merkin: the motion reaches latitude {:.1f} deg at t = {:.6g} s (beyond "
                              "80 deg); shorten T",
                              lat / deg, t));
            const double c = merkin_cos_eps(G, frame_inputs(E, lat, sm(t)));
            if (!std::isfinite(c) || std::abs(c) >= 0.999 || std::abs(c) < 1e-6)
              throw CaseInputError(
                  fmt::format("m5-gyroframe-merkin: (5.3) needs 0 < |cos eps| < 1 along the motion; at t = {:.6g} s "
                              "ml w*_y/(2B omega) = {:.4g} (raise B/ml, or change the motion)",
                              t, c));
          }
        }
        Problem<6> pr =
            make_gyroframe_problem(E, G, sm, x0, uniform_times(0, v.at("T"), static_cast<int>(v.at("n_out"))));
        auto ref = [E, G, m, phi0, sm](double t) {
          const auto pl = rhumb(E, m, phi0, t);
          return State<6>{0, 0, 0, std::acos(merkin_cos_eps(G, frame_inputs(E, pl[0], sm(t)))), pl[0], pl[1]};
        };
        // Rates: the frame's own oscillation sqrt(ml g omega1/(2B cos eps)) ~ 5e-3 and the
        // motion's 3.5e-3 1/s; 1e-2 keeps the step ladder in the asymptotic range.
        return std::make_unique<ProblemCaseRun<6>>(kNames, std::move(pr), std::nullopt, ref, 1e-2);
      },
      merkin_frame_claims));
}

}  // namespace gyro
