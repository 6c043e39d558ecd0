#include "exact_claims.hpp"

#include "gyrobench/verify/random.hpp"

#include "gyrobench/verify/claim_ladder.hpp"

#include "case_common.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <random>

namespace gyro::rcases {

namespace {

PrecessionModel model_for(const VerticalParams& p, const ManoeuvreSegment& seg, double v0, double psi0) {
  return PrecessionModel(p, single_segment(seg, v0, psi0));
}

double max_over(const std::vector<double>& ts, const std::function<double(double)>& f) {
  double m = 0;
  for (double t : ts) m = std::max(m, f(t));
  return m;
}

const std::vector<double> kProbe = {5.0, 37.0, 120.0, 333.0};  // times for residual checks

}  // namespace

std::vector<ClaimRecord> claims_fixed_base(const ParamMap& v) {
  const VerticalParams p = vertical(v, true);
  const double psi = v.at("psi_deg") * deg;
  const State4 x0 = initial(v);
  const PrecessionModel model = model_for(p, ManoeuvreSegment{}, 0.0, psi);
  std::vector<ClaimRecord> out;
  if (damping_regime(p.s, p.k * p.r) == Damping::under) {
    // (3.4) for δ as read: δ = e^{-st/2}[{(δ0−δ*) cos qt − (...) sin qt} + δ*], the speed
    // deviation inside the decaying factor; the solution has it outside.
    const State4 eq = speed_deviation(p, psi);
    const double q = q_of(p.s, p.k * p.r);
    auto printed = [&](double t) {
      State4 x = fixed_base_solution(p, psi, 0, x0, t);
      const double a0 = x0[ALPHA] - eq[ALPHA], d0 = x0[DELTA] - eq[DELTA];
      x[DELTA] = std::exp(-0.5 * p.s * t) *
                 ((d0 * std::cos(q * t) - ((p.s / (2 * q)) * d0 + (p.k / q) * a0) * std::sin(q * t)) + eq[DELTA]);
      return x;
    };
    auto fixed = [&](double t) { return fixed_base_solution(p, psi, 0, x0, t); };
    if (eq[DELTA] != 0)
      out.push_back(erratum_claim(
          {.claim = "delta-bracket",
           .source = roitenberg_1943({cite::eq(3, 4)}),
           .statement = "(3.4), delta: the speed deviation delta* inside the factor exp(-st/2)"},
          {.printed = "delta = exp(-st/2)[{...} + delta*]",
           .corrected = "delta = exp(-st/2){...} + delta*",
           .residual_printed = max_over(kProbe, [&](double t) { return model_residual(model, printed, t); }),
           .residual_fixed = max_over(kProbe, [&](double t) { return model_residual(model, fixed, t); })}));
  }
  {
    // (3.7): the speed deviations are the model's equilibrium: f(x*) = 0.
    const State4 eq = speed_deviation(p, psi);
    State4 f;
    model.rhs(eq, f, 0.0);
    double r = 0;
    for (double x : f) r = std::max(r, std::abs(x));
    out.push_back(check_claim({.claim = "speed-deviations",
                               .source = roitenberg_1943({cite::eq(3, 7)}),
                               .statement = "(3.7): the speed deviations are the equilibrium of (3.2)-(3.3)",
                               .truth = "|f(x*)| / (U cos phi)"},
                              {.printed = "alpha*, beta*, gamma*, delta* of (3.7)",
                               .measured = r / (p.U * std::cos(p.phi) + 1e-300),
                               .bound = 1e-14,
                               .computed = "f(x*) = 0 to rounding"}));
  }
  return out;
}

std::vector<ClaimRecord> claims_straight_run(const ParamMap& v) {
  const VerticalParams p = vertical(v, true);
  const double psi = v.at("psi_deg") * deg, speed = v.at("v");
  const PrecessionModel model = model_for(p, ManoeuvreSegment{}, speed, psi);
  const State4 eq = speed_deviation(p, psi, speed);
  State4 f;
  model.rhs(eq, f, 0.0);
  double r = 0;
  for (double x : f) r = std::max(r, std::abs(x));
  const double size = p.U * std::cos(p.phi) + std::abs(speed) / p.R;
  return {check_claim({.claim = "speed-deviations-run",
                       .source = roitenberg_1943({cite::eq(3, 8)}),
                       .statement = "(3.8): with straight uniform motion v/R joins U cos phi sin psi in beta*, gamma*",
                       .truth = "|f(x*)| / (U cos phi + v/R)"},
                      {.printed = "beta*, gamma* of (3.8)",
                       .measured = r / size,
                       .bound = 1e-14,
                       .computed = "f(x*) = 0 to rounding"})};
}

std::vector<ClaimRecord> claims_rolling(const ParamMap& v) {
  VerticalParams p = vertical(v, true);
  p.U = 0;  // the particular solution (4.3) answers the rolling term alone
  const double m = 2 * std::numbers::pi / v.at("roll_period"), amp = v.at("roll_amp");
  ManoeuvreSegment seg;
  seg.roll_freq = m;
  seg.roll_amp = amp;
  const PrecessionModel model = model_for(p, seg, 0.0, 0.0);
  auto as = [&](bool printed) {
    return [&, printed](double t) {
      const auto ad = printed ? rolling_particular_as_printed(p.s, p.k, p.r, m, amp, t)
                              : rolling_particular(p.s, p.k, p.r, m, amp, t);
      return State4{ad[0], 0, 0, ad[1]};
    };
  };
  const std::vector<double> ts = {0.3, 1.7, 4.1, 8.8};
  return {
      erratum_claim({.claim = "forced-delta-cos",
                     .source = roitenberg_1943({cite::eq(4, 3)}),
                     .statement = "(4.3): the coefficient of cos mt in delta"},
                    {.printed = "(m k^2 r - m^2 k)/Den",
                     .corrected = "(m k^2 r - m^3 k)/Den",
                     .residual_printed = max_over(ts, [&](double t) { return model_residual(model, as(true), t); }),
                     .residual_fixed = max_over(ts, [&](double t) { return model_residual(model, as(false), t); })})};
}

std::vector<ClaimRecord> claims_acceleration(const ParamMap& v) {
  const VerticalParams p = vertical(v, false);
  const double j = v.at("j");
  std::vector<ClaimRecord> out;
  if (damping_regime(p.s, p.k * p.r) == Damping::under) {
    // (5.5) verbatim against the model's solution from rest (β = γ = 0).
    double d = 0;
    for (double t : {0.0, 10.0, 100.0, 700.0}) {
      const auto bg = acceleration_from_rest(p.s, p.k, p.r, j, p.g, t);
      const State4 x = acceleration_solution(p, j, State4{}, t);
      d = std::max({d, std::abs(bg[0] - x[BETA]), std::abs(bg[1] - x[GAMMA])});
    }
    out.push_back(check_claim({.claim = "formula-5.5",
                               .source = roitenberg_1943({cite::eq(5, 5)}),
                               .statement = "(5.5): the straight-run response to a constant acceleration from rest",
                               .truth = "the solution of (5.2) (verified against every solver)"},
                              {.printed = "beta, gamma of (5.5)",
                               .measured = d / (std::abs(j) / p.g),
                               .bound = 1e-13,
                               .computed = "equal to rounding"}));
    // (5.4) reads α = γ = 0 at t = 0; (5.5) at t = 0 gives β = γ = 0 (α is not in (5.2)).
    const auto b0 = acceleration_from_rest(p.s, p.k, p.r, j, p.g, 0.0);
    // As a condition on (5.2) the printed alpha = gamma = 0 leaves beta(0) free (alpha is not one of
    // its unknowns): no residual can be formed, counted O(1); the corrected beta = gamma = 0 is (5.5)'s.
    ClaimRecord c = erratum_claim({.claim = "initial-condition",
                                   .source = roitenberg_1943({cite::eq(5, 4)}),
                                   .statement = "(5.4): the initial condition of (5.5) is alpha = gamma = 0"},
                                  {.printed = "alpha = gamma = 0",
                                   .corrected = "beta = gamma = 0",
                                   .residual_printed = 1.0,
                                   .residual_fixed = std::abs(b0[0]) + std::abs(b0[1])});
    c.truth = "(5.5) at t = 0";
    c.detail = "(5.2) has beta, gamma only; (5.5) at t = 0 gives beta = gamma = 0: read beta = gamma = 0";
    out.push_back(c);
  }
  return out;
}

std::vector<ClaimRecord> claims_circulation(const ParamMap& v) {
  const VerticalParams p = vertical(v, false);
  const double speed = v.at("v"), w = v.at("omega"), kr = p.k * p.r;
  std::vector<ClaimRecord> out;
  std::mt19937 rng(515);
  PortableUniform u(0.002, 0.1);
  double poly = 0, hur = 0;
  bool s0_zero = true, premise = true, same_sign = true;
  for (int i = 0; i < 50; ++i) {
    VerticalParams q = p;
    q.k = u(rng);
    q.r = u(rng);
    q.s = u(rng);
    const double ww = u(rng);
    const auto a = characteristic_polynomial(q.s, q.k * q.r, ww);
    Eigen::EigenSolver<Eigen::Matrix4d> es(system_matrix(q, ww));
    for (int e = 0; e < 4; ++e) {
      const std::complex<double> l = es.eigenvalues()[e];
      const std::complex<double> val = (((a[0] * l + a[1]) * l + a[2]) * l + a[3]) * l + a[4];
      const double size = a[4] + std::abs(l) * (a[3] + std::abs(l) * (a[2] + std::abs(l) * (a[1] + std::abs(l))));
      poly = std::max(poly, std::abs(val) / size);
    }
    const double h = hurwitz_expression(a), c = hurwitz_closed_form(q.s, q.k * q.r, ww);
    hur = std::max(hur, std::abs(h - c) / c);
    // The paper's premise for (5.18): every coefficient of (5.15) positive (which needs s > 0).
    // Under it the printed condition kr(4 omega^2 + s^2) > 0 has the sign of (5.17) itself.
    for (double coef : a) premise = premise && coef > 0;
    same_sign = same_sign && ((h > 0) == (q.k * q.r * (4 * ww * ww + q.s * q.s) > 0));
    s0_zero = s0_zero && hurwitz_expression(characteristic_polynomial(0.0, q.k * q.r, ww)) == 0.0;
  }
  out.push_back(
      check_claim({.claim = "characteristic-polynomial",
                   .source = roitenberg_1943({cite::eq(5, 15)}),
                   .statement = "(5.15) is the characteristic polynomial of (5.14)",
                   .truth = "the eigenvalues of the (5.14) matrix, 50 random parameter sets"},
                  {.printed = "(5.15)", .measured = poly, .bound = 1e-12, .computed = "|P(lambda)| at rounding"}));
  {
    // Judged under the paper's premise: with every coefficient positive the factor 4 s^2 > 0 can
    // be dropped, and (5.18) is the condition.  Outside it (s = 0) the expression vanishes.
    ClaimRecord c = check_claim(
        {.claim = "hurwitz",
         .source = roitenberg_1943({cite::eqs(5, 17, 18)}),
         .statement = "(5.18): the Hurwitz condition is kr(4 omega^2 + s^2) > 0, true for any parameters",
         .truth = "(5.17) evaluated on (5.15), 50 random parameter sets; premise (the paper's): every coefficient of "
                  "(5.15) positive, i.e. s > 0"},
        {.printed = "kr(4 omega^2 + s^2) > 0",
         .measured = premise && same_sign ? hur : INFINITY,
         .bound = 1e-12,
         .computed = "(5.17) = 4 s^2 kr (4 omega^2 + s^2): the same sign for s > 0; = 0 for s = 0"});
    c.detail = fmt::format(
        "under the paper's premise (every coefficient of (5.15) positive: s > 0, all 50 sets {}), (5.17) = 4 s^2 "
        "kr(4 omega^2 + s^2) to {:.1e} and has the printed condition's sign on every set; the factor 4 s^2 is "
        "dropped, so outside the premise, at s = 0, (5.17) is 0 ({}): marginal, not asymptotic, stability",
        premise ? "do" : "do not", hur, s0_zero ? "exactly, all 50 sets" : "not always");
    out.push_back(c);
  }
  if (w * w != kr) {
    // (5.20) verbatim (s = 0) against the general solution.
    VerticalParams p0 = p;
    p0.s = 0;
    const State4 xp = circulation_particular(0.0, p.k, p.r, speed, w, p.g);
    const double scale = std::max({std::abs(xp[ALPHA]), std::abs(xp[GAMMA]), 1e-300});
    double d = 0;
    for (double t : {0.0, 50.0, 400.0, 1100.0}) {
      const State4 a = circulation_from_rest_s0(p.k, p.r, speed, w, p.g, t),
                   b = circulation_solution(p0, speed, w, State4{}, t);
      for (int i = 0; i < 4; ++i) d = std::max(d, std::abs(a[i] - b[i]));
    }
    out.push_back(
        check_claim({.claim = "formula-5.20",
                     .source = roitenberg_1943({cite::eq(5, 20)}),
                     .statement = "(5.20): the circulation response from rest, s = 0",
                     .truth = "the solution of (5.14) (verified against every solver)"},
                    {.printed = "(5.20)", .measured = d / scale, .bound = 1e-11, .computed = "equal to rounding"}));
  }
  if ((kr - w * w) * (kr - w * w) + p.s * p.s * w * w > 0 && p.s > 0) {
    // (5.36) as printed has rω/g in β and γ: dimensionally 1/m, not rad.
    ManoeuvreSegment seg;
    seg.turn_rate = w;
    const PrecessionModel model = model_for(p, seg, speed, 0.0);
    auto steady = [&](bool printed) {
      return [&, printed](double) {
        State4 x = circulation_particular(p.s, p.k, p.r, speed, w, p.g);
        if (printed) {  // β and γ scale with rω/g instead of vω/g
          x[BETA] *= p.r / speed;
          x[GAMMA] *= p.r / speed;
        }
        return x;
      };
    };
    out.push_back(erratum_claim(
        {.claim = "steady-factor",
         .source = roitenberg_1943({cite::eq(5, 36)}),
         .statement = "(5.36): the factor of beta and gamma"},
        {.printed = "r omega/g",
         .corrected = "v omega/g",
         .residual_printed = max_over(kProbe, [&](double t) { return model_residual(model, steady(true), t); }),
         .residual_fixed = max_over(kProbe, [&](double t) { return model_residual(model, steady(false), t); })}));
  }
  return out;
}

std::vector<ClaimRecord> claims_resonance(const ParamMap& v) {
  const VerticalParams p = vertical(v, false);
  if (!(p.s > 0)) return {};
  const double speed = v.at("v"), w = v.at("omega_sign") * std::sqrt(p.k * p.r);
  ManoeuvreSegment seg;
  seg.turn_rate = w;
  const PrecessionModel model = model_for(p, seg, speed, 0.0);
  auto steady = [&](bool printed) {
    return [&, printed](double) {
      State4 x = circulation_resonance(p.s, p.k, p.r, speed, w, p.g);
      if (printed) x[DELTA] *= p.r / speed;  // δ = −(k/s) rω/g as printed
      return x;
    };
  };
  return {erratum_claim(
      {.claim = "resonance-factor",
       .source = roitenberg_1943({cite::eq(5, 37)}),
       .statement = "(5.37): the factor of delta at resonance"},
      {.printed = "-(k/s) r omega/g",
       .corrected = "-(k/s) v omega/g",
       .residual_printed = max_over(kProbe, [&](double t) { return model_residual(model, steady(true), t); }),
       .residual_fixed = max_over(kProbe, [&](double t) { return model_residual(model, steady(false), t); })})};
}

}  // namespace gyro::rcases
