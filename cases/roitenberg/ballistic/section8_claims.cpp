// Roitenberg (1943) §8: the r7 claims of one velocity change and of §8's formulas themselves
// (see ballistic_claims.hpp).
#include "ballistic_claims.hpp"
#include "gyrobench/verify/random.hpp"

#include <fmt/format.h>
#include "cases/roitenberg/case_common.hpp"
#include "gyrobench/cases/roitenberg.hpp"
#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/models/geographic_model.hpp"
#include "gyrobench/models/roitenberg_table1.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include <algorithm>
#include <cstdio>
#include <random>
#include <string_view>

namespace gyro::ballistic_case {

using namespace rcases;

// ---- §8: one instantaneous velocity change ---------------------------------------------------
std::vector<ClaimRecord> single_change_claims(const Setup& s) {
  std::vector<ClaimRecord> out;
  const cplx dir = std::polar(1.0, s.chi);
  const double tj = 100.0, dv = 2 * s.vm;  // a reversal: |Δv| = 2 v_m (8.3)
  const VelocityHistory h(
      {{0.0, -s.vm * dir.real(), -s.vm * dir.imag(), 0, 0}, {tj, s.vm * dir.real(), s.vm * dir.imag(), 0, 0}});
  const double t1 = s.wc.t1, period = 2 * std::numbers::pi / s.wc.q;
  std::vector<double> times = {tj, tj + t1 * (1 - 1e-3), tj + t1, tj + t1 * (1 + 1e-3)};
  for (int i = 0; i <= 4000; ++i) times.push_back(tj + 2 * period * i / 4000);
  std::sort(times.begin(), times.end());
  const Problem<4> pr = make_geographic_problem(s.gp, h, no_deviation_state(s.gp, h.velocity(0)), times);
  const auto r = solve_reference<4>(ReferenceKind::exact, pr);
  if (r.status != SolveStatus::ok) throw FailureError("r7-worst-case: expm failed: " + r.message);
  auto W_at = [&](double t) {
    const auto it = std::find(times.begin(), times.end(), t);
    return std::abs(
        ballistic_deviation(s.gp, r.states[static_cast<std::size_t>(it - times.begin())], h.velocity(t))[0]);
  };
  double grid_max = 0;
  for (std::size_t i = 0; i < times.size(); ++i)
    grid_max = std::max(grid_max, std::abs(ballistic_deviation(s.gp, r.states[i], h.velocity(times[i]))[0]));
  const double scale = dv * s.bp.nu / s.bp.g;  // |Δv| / sqrt(gR)
  const double W0 = W_at(tj), W1 = W_at(tj + t1);
  out.push_back(check_claim({.claim = "W0-C0",
                             .source = roitenberg_1943({cite::eqs(8, 5, 7)}),
                             .statement = "right after a short manoeuvre W(0) = C0 |dv|/sqrt(gR)",
                             .truth = "(7.7) by expm, one reversal applied exactly"},
                            {.printed = "C0 = s nu/kr",
                             .measured = std::abs(W0 / scale - s.wc.C0) / s.wc.C0,
                             .bound = 1e-12,
                             .computed = fmt::format("W(0) sqrt(gR)/|dv| = {:.10f}", W0 / scale)}));
  const bool peak =
      W1 >= W_at(tj + t1 * (1 - 1e-3)) && W1 >= W_at(tj + t1 * (1 + 1e-3)) && W1 >= grid_max * (1 - 1e-12);
  ClaimRecord c =
      check_claim({.claim = "Wmax-C1-t1",
                   .source = roitenberg_1943({cite::eqs(8, 8, 14)}),
                   .statement = "the largest deviation after it is C1 |dv|/sqrt(gR), at t1 of (8.11)",
                   .truth = "(7.7) by expm on 4000 points over two free periods and at t1 +- 0.1%"},
                  {.printed = "C1 of (8.14) at t1 of (8.11)",
                   .measured = peak ? std::abs(W1 / scale - s.wc.C1) / s.wc.C1 : INFINITY,  // t1 must be the peak
                   .bound = 1e-12,
                   .computed = fmt::format("W(t1) sqrt(gR)/|dv| = {:.10f} at t1 = {:.2f} s", W1 / scale, t1) +
                               (peak ? ", the maximum" : ", NOT the maximum")});
  out.push_back(c);
  // (8.15): W_m(∞) / W(t1) at |Δv| = 2 v_m is 1/(1 − D); W_m(∞) from the worst-case manoeuvre.
  Setup s2 = s;
  int N = 1;
  while (std::pow(s.wc.D, N) > 1e-13 && N < 60) ++N;
  const double ratio = simulated_worst(s2, N) / W1;
  out.push_back(check_claim({.claim = "accumulation-factor",
                             .source = roitenberg_1943({cite::eq(8, 15)}),
                             .statement = "W_m(inf) / W(t1) = 1/(1 - D), the accumulation factor",
                             .truth = "both by expm: the worst-case manoeuvre and one reversal"},
                            {.printed = "1/(1 - D)",
                             .measured = std::abs(ratio * (1 - s.wc.D) - 1),
                             .bound = 1e-10,
                             .computed = fmt::format("ratio {:.10f}, 1/(1-D) = {:.10f}", ratio, 1 / (1 - s.wc.D))}));
  return out;
}

// (8.1): over a manoeuvre of finite duration t1 the kernel of (7.21) is frozen at the manoeuvre's
// start, which makes the response that of an instantaneous change at that start.  Measured on
// (7.7) by expm: a reversal (|dv| = 2 v_m) by a uniform acceleration over t1 against the same
// reversal made at once at its start, over one free period after the longest manoeuvre of the
// ladder (a window the same for every rung), on the deviation's own largest value there.  Freezing at the start, not
// the middle, leaves the kernel's change (t1/2) K' in the error: order 1 in q t1.
ClaimRecord finite_duration_claim(const Setup& s) {
  const cplx dir = std::polar(1.0, s.chi);
  // "A few minutes" (§8): t1 = 300 s at the coarse end of the ladder.
  const double tj = 100.0, q = s.wc.q, period = 2 * std::numbers::pi / q, t1_max = 300.0;
  auto deviation = [&](const VelocityHistory& h, const std::vector<double>& times) {
    const auto r = solve_reference<4>(ReferenceKind::exact,
                                      make_geographic_problem(s.gp, h, no_deviation_state(s.gp, h.velocity(0)), times));
    if (r.status != SolveStatus::ok) throw FailureError("r7-worst-case: expm failed: " + r.message);
    std::vector<cplx> W;
    for (std::size_t i = 0; i < times.size(); ++i)
      W.push_back(ballistic_deviation(s.gp, r.states[i], h.velocity(times[i]))[0]);
    return W;
  };
  const Leg before{0.0, -s.vm * dir.real(), -s.vm * dir.imag(), 0, 0};
  const VelocityHistory at_once({before, {tj, s.vm * dir.real(), s.vm * dir.imag(), 0, 0}});
  return ladder_claim({.claim = "finite-duration-8.1",
                       .source = roitenberg_1943({cite::eqs(8, 1, 4)}),
                       .statement = "(8.1): over a short manoeuvre the exponential and cosine of (7.21) are frozen",
                       .truth = "(7.7) by expm: the reversal by a uniform acceleration over t1"},
                      {.quantity = "W",
                       .interval = "one free period after the longest manoeuvre (t1 = 300 s)",
                       .parameter = "q t1",
                       .expected_order = 1.0,
                       .rungs = halving(q * t1_max),
                       .rung = [&](double x) {
                         const double t1 = x / q;
                         const VelocityHistory finite(
                             {before,
                              {tj, before.vE, before.vN, 2 * s.vm * dir.real() / t1, 2 * s.vm * dir.imag() / t1},
                              {tj + t1, s.vm * dir.real(), s.vm * dir.imag(), 0, 0}});
                         std::vector<double> times;
                         for (int i = 0; i <= 400; ++i) times.push_back(tj + t1_max + period * i / 400);
                         const auto exact = deviation(finite, times), frozen = deviation(at_once, times);
                         double e = 0, m = 0;
                         for (std::size_t i = 0; i < times.size(); ++i) {
                           e = std::max(e, std::abs(frozen[i] - exact[i]));
                           m = std::max(m, std::abs(exact[i]));
                         }
                         return LadderRung{e, m};
                       }});
}

// ---- §8: the formulas' own statements -----------------------------------------------------------
std::vector<ClaimRecord> section8_claims(const Setup& s) {
  std::vector<ClaimRecord> out;
  out.push_back(finite_duration_claim(s));
  const Ballistic& bp = s.bp;
  const WorstCase& wc = s.wc;
  // (8.1) prints exp(+s t/2); (8.2), (8.4) and the impulse response of (7.16), the kernel of the
  // Duhamel solution (7.19), decay as exp(-s t/2).  Measured: |kernel_W| against A e^{-st/2}
  // |cos(qt + eps)| over two free periods (the paper says (8.1) is exact for an instantaneous
  // manoeuvre), and the printed form's factor at the end.
  {
    const double T = 4 * std::numbers::pi / wc.q;
    double dev = 0, size = 0;
    for (int i = 0; i <= 400; ++i) {
      const double t = T * i / 400;
      const double corrected = wc.A * std::exp(-0.5 * bp.s * t) * std::abs(std::cos(wc.q * t + wc.eps));
      const double kernel = std::abs(kernel_W(bp, t));
      dev = std::max(dev, std::abs(kernel - corrected));
      size = std::max(size, kernel);
    }
    // The printed exp(+s t/2) against the kernel, over the same two free periods.
    double printed_dev = 0;
    for (int i = 0; i <= 400; ++i) {
      const double t = T * i / 400;
      const double printed = wc.A * std::exp(0.5 * bp.s * t) * std::abs(std::cos(wc.q * t + wc.eps));
      printed_dev = std::max(printed_dev, std::abs(printed - std::abs(kernel_W(bp, t))));
    }
    ClaimRecord c = erratum_claim({.claim = "8.1-exponent",
                                   .source = roitenberg_1943({cite::eq(8, 1)}),
                                   .statement = "(8.1): W(t) = -A exp(s t/2) cos(qt + eps) times the velocity change"},
                                  {.printed = "exp(+s t/2)",
                                   .corrected = "exp(-s t/2), as (8.2) and (8.4) have it",
                                   .residual_printed = printed_dev / size,
                                   .residual_fixed = dev / size});
    c.truth = "the impulse response of (7.16) (the kernel of (7.19)) over two free periods";
    c.detail = fmt::format(
        "with exp(-s t/2) the kernel is matched to {:.1e} of its size; the printed exp(+s t/2) is e^(s t) = {:.3g} "
        "times too large after two free periods",
        dev / size, std::exp(bp.s * T));
    out.push_back(c);
  }
  // (8.10): sin(lambda + eps) = (kr - nu^2)/(A g sqrt(kr)), cos(lambda + eps) = -(kr + nu^2)/(A g sqrt(kr))
  // (s/2q), and "for kr > nu^2 the angle lambda + eps lies in the second quadrant" — over the
  // Table 1 plane s/nu in [0.3, 3], kr/nu^2 from past 1 (and past s^2/4) to 6.
  {
    double formula = 0, outside = 0;
    int points = 0, second = 0;
    for (int i = 0; i <= 27; ++i)
      for (int j = 1; j <= 25; ++j) {
        const double sn = 0.3 + 0.1 * i, lo = std::max(1.0, 0.25 * sn * sn), x = lo + (6.0 - lo) * j / 25;
        if (x <= 0.25 * sn * sn * (1 + 1e-9)) continue;
        Ballistic b = bp;
        b.s = sn * bp.nu;
        b.r = x * bp.nu * bp.nu / b.k;
        const WorstCase w = worst_case(b);
        const double kr = b.k * b.r, nu2 = bp.nu * bp.nu, rk = std::sqrt(kr);
        const double le = w.lambda + w.eps;
        const double s810 = (kr - nu2) / (w.A * b.g * rk), c810 = -(kr + nu2) / (w.A * b.g * rk) * (b.s / (2 * w.q));
        formula = std::max({formula, std::abs(std::sin(le) - s810), std::abs(std::cos(le) - c810)});
        ++points;
        const bool in_second = std::sin(le) > 0 && std::cos(le) < 0;
        second += in_second;
        if (!in_second) outside = std::max(outside, x);
      }
    ClaimRecord c = check_claim(
        {.claim = "8.10-second-quadrant",
         .source = roitenberg_1943({cite::eq(8, 10)}),
         .statement = "(8.10) gives sin and cos of lambda + eps; for kr > nu^2 the angle lies in the second quadrant",
         .truth = fmt::format("(7.20), (7.23) at {} points of s/nu in [0.3, 3], kr/nu^2 in (1, 6]", points)},
        {.printed = "(8.10)",
         .measured = second == points ? formula : INFINITY,  // a point outside the second quadrant fails
         .bound = 1e-12,
         .computed = fmt::format("(8.10) to {:.1e}; lambda + eps in the second quadrant at {} of {} points", formula,
                                 second, points)});
    c.detail = c.computed;
    c.computed = fmt::format("(8.10) to {:.1e}; second quadrant at {} of {} points", formula, second, points);
    out.push_back(c);
  }
  // (8.12) -> (8.13): "after substituting A cos lambda from (7.37)" — A cos lambda is (7.36)
  // ((7.37) is W_m(inf) = 2B v_m/sqrt(gR)).  Measured: A cos lambda from (7.20), (7.23) against
  // (7.36); the reference is the misprint.
  {
    const double from_720 = wc.A * std::cos(wc.lambda), d = std::abs(from_720 - wc.A_cos_lambda_736) / from_720;
    // The cited (7.37) is another quantity (W_m(inf), not A cos lambda): its residual is O(1).
    ClaimRecord c = erratum_claim({.claim = "8.13-reference",
                                   .source = roitenberg_1943({cite::eqs(8, 12, 13)}),
                                   .statement = "(8.13) follows from (8.12) with A cos lambda from (7.37)"},
                                  {.printed = "A cos lambda from (7.37)",
                                   .corrected = "A cos lambda from (7.36)",
                                   .residual_printed = 1.0,
                                   .residual_fixed = d});
    c.truth = "A cos lambda of (7.20), (7.23) against (7.36)";
    c.detail = fmt::format("A cos lambda = (7.36) to {:.1e}; (7.37) is W_m(inf) = 2B v_m/sqrt(gR): read (7.36)", d);
    out.push_back(c);
  }
  // (8.15): "the accumulation factor 1/(1 - D) is the larger the weaker the radial correction,
  // i.e. the smaller s": D = exp(-pi s/(2q)), q = sqrt(kr - s^2/4), at fixed kr on 200 values of s
  // from 0.01 sqrt(kr) to the aperiodic limit 2 sqrt(kr), for kr/nu^2 = 0.5, 2, 6.
  {
    int pairs = 0, decreasing = 0;
    double at_small = 0;
    for (double x : {0.5, 2.0, 6.0}) {
      double prev = INFINITY;
      for (int i = 0; i < 200; ++i) {
        const double sn = std::sqrt(x) * (0.01 + 1.98 * i / 199.0);  // s/nu up to 1.99 sqrt(kr)/nu
        Ballistic b = bp;
        b.s = sn * bp.nu;
        b.r = x * bp.nu * bp.nu / b.k;
        const double f = 1 / (1 - worst_case(b).D);
        if (i == 0 && x == 2.0) at_small = f;
        if (i > 0) {
          ++pairs;
          decreasing += f < prev;
        }
        prev = f;
      }
    }
    ClaimRecord c = check_claim(
        {.claim = "accumulation-grows",
         .source = roitenberg_1943({cite::eq(8, 15)}),
         .statement = "the accumulation factor 1/(1 - D) grows as s falls (weaker radial correction)",
         .truth = "(7.34) at fixed kr = 0.5, 2, 6 nu^2, 200 values of s each"},
        {.printed = "grows as s falls",
         .measured = static_cast<double>(pairs - decreasing),
         .bound = 0.0,
         .computed = fmt::format("falls with s at {} of {} steps; at s = 0.01 sqrt(kr), kr = 2 nu^2: {:.1f}",
                                 decreasing, pairs, at_small)});
    c.detail = c.computed;
    out.push_back(c);
  }
  // "exp(pi) = 23.14" (the damping time's definition, §7 example).
  out.push_back(number_claim({.claim = "e-pi",
                              .source = roitenberg_1943({cite::sec(7)}),
                              .statement = "exp(pi) = 23.14",
                              .truth = "std::exp(pi)"},
                             {.printed = "23.14", .computed = std::exp(std::numbers::pi), .unit = ""}));
  // Bulgakov's one-gyro pendulum: s = 0.866 nu and tau_s = pi/s = 48 min 44 s.  With 1/nu =
  // sqrt(R/g) = sqrt(gR)/g: pi/(0.866 nu); the printed s has 3 digits, so tau_s is known to
  // 0.0005/0.866 of itself (1.7 s), plus the printed second.
  {
    const double tau = std::numbers::pi / (0.866 * bp.nu), printed = 48 * 60 + 44;
    const double spread = tau * printed_precision("0.866", Reading::as_printed) / 0.866;
    out.push_back(
        number_claim({.claim = "bulgakov-tau",
                      .source = roitenberg_1943({cite::sec(7)}),
                      .statement = "Bulgakov's s = 0.866 nu gives tau_s = pi/s = 48 min 44 s",
                      .truth = "pi/(0.866 nu), 1/nu = sqrt(gR)/g"},
                     {.printed = fmt::format("{:.0f}", printed),
                      .computed = tau,
                      .propagated = spread,
                      .unit = " s",
                      .detail = fmt::format("pi/(0.866 nu) = {:.1f} s = 48 min {:.1f} s; the printed s's rounding "
                                            "(+-0.0005) moves it by +-{:.1f} s",
                                            tau, tau - 48 * 60, tau * 0.0005 / 0.866)}));
  }
  return out;
}

}  // namespace gyro::ballistic_case
