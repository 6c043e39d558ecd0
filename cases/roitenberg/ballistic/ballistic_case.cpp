#include "ballistic_case.hpp"

#include "cases/roitenberg/case_common.hpp"
#include "gyrobench/cases/roitenberg/ballistic_sim.hpp"
#include "gyrobench/verify/problem_case.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace gyro::ballistic_case {

using namespace roitenberg;
using namespace rcases;

Setup setup(const ParamMap& v) {
  Setup s;
  const double g = v.at("g"), R = v.at("R");
  const double nu = std::sqrt(g / R);
  if (!(std::isfinite(nu) && nu > 0 && nu * R < 1e150))
    throw CaseInputError(fmt::format(
        "r7-worst-case: g = {:g} m/s^2 and R = {:g} m give nu = sqrt(g/R) = {:g} 1/s: out of range", g, R, nu));
  // The instrument in units of nu.  Table 1 spans s/nu 0.3-3 and kr/nu^2 1-6; 1e-6..1e6 covers
  // every instrument (a free period of 5 s to 58 days) and keeps (7.20)-(7.38) finite.
  for (const char* name : {"s_nu", "kr_nu2", "k_over_r"})
    if (!(v.at(name) >= 1e-6 && v.at(name) <= 1e6))
      throw CaseInputError(fmt::format("r7-worst-case: {} = {:g} is outside [1e-6, 1e6]{}", name, v.at(name),
                                       std::string(name) == "s_nu" && v.at(name) == 0
                                           ? " (s = 0 gives D = 1 and a deviation that grows without bound, (7.35))"
                                           : ""));
  const double sroot = std::sqrt(v.at("kr_nu2")) * nu;  // sqrt(kr)
  const double ratio = v.at("k_over_r");
  s.bp = {v.at("s_nu") * nu, sroot * std::sqrt(ratio), sroot / std::sqrt(ratio), g, nu};
  s.gp = {s.bp.s, s.bp.k, s.bp.r, g, R, v.at("U"), v.at("phi_deg") * deg};
  try {
    s.wc = worst_case(s.bp);
  } catch (const roitenberg::ClosedFormDomainError&) {
    throw CaseInputError("r7-worst-case: needs kr > s^2/4 (an oscillatory vertical; q of (3.6) real)");
  }
  s.vm = v.at("vm");
  s.chi = v.at("chi_deg") * deg;
  s.reversals = static_cast<int>(v.at("reversals"));
  const double sigmaN = reversal_sigma(s.wc, s.reversals);
  const double span = sigmaN + std::numbers::pi / s.wc.q;  // the manoeuvre and half a free period
  s.T = v.at("T") > 0 ? v.at("T") : span;
  if (!(s.T > sigmaN))
    throw CaseInputError("r7-worst-case: T must exceed sigma_N of (7.28) = " + fmt::format("{:.6g} s", sigmaN));
  // Far beyond the manoeuvre its reversal instants T - sigma_n merge in rounding; 1e6 spans is
  // decades of decay (D^N) already.
  if (!(s.T <= 1e6 * span))
    throw CaseInputError(fmt::format(
        "r7-worst-case: T = {:g} s is more than 1e6 times the manoeuvre's span sigma_N + pi/q = {:g} s", s.T, span));
  return s;
}

// |W(T)| after the N-reversal manoeuvre, by expm on (7.7); the larger of without and with a
// final reversal at T (the paper's condition 4 decides between them: "the sign before the
// first term").
double simulated_worst(const Setup& s, int N) {
  const double T = reversal_sigma(s.wc, first_reversal(s.wc) + N - 1) + std::numbers::pi / s.wc.q;
  double best = 0;
  for (bool end : {false, true}) {
    const VelocityHistory h = worst_history(s, N, T, end);
    const Problem<4> pr = make_geographic_problem(s.gp, h, no_deviation_state(s.gp, h.velocity(0)), {0.0, T});
    const auto r = solve_reference<4>(ReferenceKind::exact, pr);
    if (r.status != SolveStatus::ok) throw FailureError("r7-worst-case: expm failed: " + r.message);
    best = std::max(best, std::abs(ballistic_deviation(s.gp, r.states.back(), h.velocity(T))[0]));
  }
  return best;
}

// The run of the ballistic cases: (7.7) along the worst-case manoeuvre for evaluation at s.T,
// from the no-deviation state, against the Duhamel solution (7.19).
std::unique_ptr<CaseRun> worst_case_run(const Setup& s, int n_out) {
  const VelocityHistory h = worst_history(s, s.reversals, s.T);
  Problem<4> pr =
      make_geographic_problem(s.gp, h, no_deviation_state(s.gp, h.velocity(0)), uniform_times(0, s.T, n_out));
  return std::make_unique<ProblemCaseRun<4>>(
      kGeoNames, std::move(pr), std::nullopt, [s, h](double t) { return geographic_state(s, h, t); },
      std::sqrt(s.bp.k * s.bp.r) + s.bp.s);
}

std::vector<ParamSpec> worst_case_params() {
  return {
      {"s_nu", 1.73, "", "s / nu (nu^2 = g/R); the paper's example 1.73", Domain::nonnegative},
      {"kr_nu2", 2.0, "", "kr / nu^2; the paper's minimum of B at 2", Domain::positive},
      {"k_over_r", 1.0, "", "k / r (W depends on kr only)", Domain::positive},
      {"g", constants::roitenberg_g, "m/s^2", "gravity", Domain::positive},
      {"R", constants::roitenberg_R, "m", "Earth radius (sqrt(gR) = 7904.46 m/s)", Domain::positive},
      {"U", constants::roitenberg_U, "rad/s", "Earth rate", Domain::nonnegative},
      {"phi_deg", 45.0, "deg", "latitude", Domain::any},
      {"vm", 15.0, "m/s", "full speed v_m (30 knots as the paper rounds it)", Domain::positive},
      {"chi_deg", 30.0, "deg", "direction of the line of motion, from east", Domain::any},
      {"reversals", 6.0, "", "number of reversals N", Domain::count, 1000},
      {"seed", 7.0, "", "seed of the random manoeuvres of the bound test", Domain::count, 1e9},
      {"T", 0.0, "s", "evaluation time (0: sigma_N + half a free period)", Domain::nonnegative},
      {"n_out", 400.0, "", "number of output intervals on [0, T]", Domain::count},
  };
}

}  // namespace gyro::ballistic_case

namespace gyro {

WorstCasePoint worst_case_point(double s_nu, double kr_nu2, double vm, int reversals) {
  const ParamMap v = resolve_params("r7-worst-case", ballistic_case::worst_case_params(),
                                    {{"s_nu", s_nu}, {"kr_nu2", kr_nu2}, {"vm", vm}});
  const ballistic_case::Setup s = ballistic_case::setup(v);
  return {s.wc.B, s.wc.D, worst_case_deviation(s.bp, s.vm), ballistic_case::simulated_worst(s, reversals)};
}

}  // namespace gyro
