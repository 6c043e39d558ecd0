// Roitenberg (1943): printed approximations as cases whose reference is the approximation and
// whose verdict is a measurement against the exact solution of the model.
//
//   r4-rolling-fast   (4.4) for m ≫ k, r, s; the §4 example (25″, 13.4′, m/r ≈ 30)
#include "case_common.hpp"

#include "gyrobench/models/roitenberg_asymptotics.hpp"
#include "gyrobench/verify/claim_ladder.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace gyro {

using namespace rcases;

namespace {

// The error of (4.4) against (4.3) over one rolling period, pendulum (α) and gyro (δ)
// separately: max_t |approx − exact|, each on its own scale max_t |exact| (the forced swing's
// amplitude, what (4.4) describes).
std::array<LadderRung, 2> rolling_fast_error(double s, double k, double r, double m, double amp) {
  double ea = 0, ed = 0, ma = 0, md = 0;
  const int n = 512;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi / m * i / n;
    const auto ex = rolling_particular(s, k, r, m, amp, t);  // (4.3), corrected
    const auto ap = rolling_fast(k, r, m, amp, t);           // (4.4)
    ea = std::max(ea, std::abs(ap[0] - ex[0]));
    ed = std::max(ed, std::abs(ap[1] - ex[1]));
    ma = std::max(ma, std::abs(ex[0]));
    md = std::max(md, std::abs(ex[1]));
  }
  return {LadderRung{ea, ma}, LadderRung{ed, md}};
}

// The ladder: k, r and s scaled together by λ = 1, 1/2, ..., 1/16 at fixed m, so the small
// parameter k/m halves at each rung.
ClaimRecord rolling_order(const ParamMap& v, int component, bool with_s) {
  const double m = 2 * std::numbers::pi / v.at("roll_period"), amp = v.at("roll_amp");
  const double k = v.at("k"), r = v.at("r"), s = with_s ? v.at("s") : 0.0;
  const char* who = component == 0 ? "pendulum alpha" : "gyro delta";
  // Expected order.  With s ∝ ε = k/m the neglected quadrature terms of (4.3) are
  // −(m s kr/Den)(ϑ/g) cos mt in α and (m² s k/Den)(ϑ/g) sin mt in δ: relative size s/m = O(ε).
  // With s = 0 only the in-phase corrections remain: α's coefficient is −(kr/m²)(1 + kr/m² +
  // O(ε⁴)), δ's −(k/m)(1 + kr/m² + ...): relative O(kr/m²) = O(ε²).
  return ladder_claim({.claim = std::string(component == 0 ? "pendulum" : "gyro") + (with_s ? "-order" : "-order-s0"),
                       .source = roitenberg_1943({cite::eq(4, 4)}),
                       .statement = std::string("(4.4) approximates (4.3) for m >> k, r, s: ") + who +
                                    (with_s ? " (k, r, s scaled together)" : " (s = 0)"),
                       .truth = "(4.3) with the corrected coefficient (exact forced response of (4.1))"},
                      {.quantity = component == 0 ? "alpha" : "delta",
                       .interval = "one rolling period",
                       .parameter = "k/m",
                       .expected_order = with_s ? 1.0 : 2.0,
                       .rungs = halving(k / m),
                       .rung = [&](double eps) {
                         const double lam = eps / (k / m);
                         return rolling_fast_error(lam * s, lam * k, lam * r, m, amp)[component];
                       }});
}

std::vector<ClaimRecord> rolling_fast_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  for (int comp : {0, 1})
    for (bool with_s : {true, false}) out.push_back(rolling_order(v, comp, with_s));
  // The printed example: T = 300 s, k = r = 0.02, s = 0.01, m = 0.63 (2π/10 rounded, as the
  // paper prints it), ϑ/g = 0.123.  The paper's numbers come from (4.4).
  const double k = 0.02, r = 0.02, s = 0.01, m = 0.63, amp = 0.123;
  const auto ap = rolling_fast(k, r, m, amp, std::numbers::pi / (2 * m));  // sin mt = 1
  const double alpha_44 = std::abs(ap[0]) / constants::arcsec, delta_44 = k / m * amp / constants::arcmin;
  double alpha_43 = 0, delta_43 = 0;
  for (int i = 0; i < 4096; ++i) {
    const auto ex = rolling_particular(s, k, r, m, amp, 2 * std::numbers::pi / m * i / 4096);
    alpha_43 = std::max(alpha_43, std::abs(ex[0]));
    delta_43 = std::max(delta_43, std::abs(ex[1]));
  }
  const Source ex = roitenberg_1943({cite::sec(4, "example")});
  // The example's inputs that it rounds from stated data carry half their last digit (rule (b), as
  // bulgakov-tau's s): m = 0.63 from T1 = 10 s (+-0.005), theta/g = 0.123 from 7 deg (+-0.0005); the
  // instrument's chosen k = r = 0.02 and s = 0.01 are exact.  alpha ~ (theta/g)/m^2, delta ~
  // (theta/g)/m.
  const double dm = 0.005 / m, damp = 0.0005 / amp;
  out.push_back(number_claim(
      {.claim = "example-pendulum",
       .source = ex,
       .statement = "pendulum amplitude alpha = 25\" by (4.4)",
       .truth = "(4.4) at the printed parameters (m = 0.63 1/s)"},
      {.printed = "25",
       .computed = alpha_44,
       .propagated = alpha_44 * (2 * dm + damp),
       .unit = "\"",
       .detail = fmt::format("(4.4) gives {:.2f}\", exact (4.3) {:.2f}\"; printed 25\" (the 25.6 truncated)", alpha_44,
                             alpha_43 / constants::arcsec)}));
  out.push_back(number_claim({.claim = "example-gyro",
                              .source = ex,
                              .statement = "gyro amplitude delta = 13.4' by (4.4)",
                              .truth = "(4.4) at the printed parameters (m = 0.63 1/s)"},
                             {.printed = "13.4",
                              .computed = delta_44,
                              .propagated = delta_44 * (dm + damp),
                              .unit = "'",
                              .detail = fmt::format("(4.4) gives {:.3f}', exact (4.3) {:.3f}'; printed 13.4'", delta_44,
                                                    delta_43 / constants::arcmin)}));
  // "m/r ~ 30": read 'about', one significant digit.
  out.push_back(
      number_claim({.claim = "ellipse-ratio",
                    .source = roitenberg_1943({cite::sec(4)}),
                    .statement = "the gyro-1 vertex ellipse has axis ratio m/r, about 30",
                    .truth = "ratio of the delta and alpha amplitudes of (4.3)"},
                   {.printed = "30", .computed = delta_43 / alpha_43, .reading = Reading::about, .unit = ""}));
  // The example's inputs: sqrt(kr) = 2 pi/T = 0.02 for T = 300 s, m = 2 pi/T1 = 0.63 for
  // T1 = 10 s, and theta/g = 0.123 rad for a wave slope of 7 degrees (tan 7°).
  out.push_back(number_claim({.claim = "example-sqrt-kr",
                              .source = ex,
                              .statement = "sqrt(kr) = 2 pi/T = 0.02 1/s for T = 300 s",
                              .truth = "2 pi / 300"},
                             {.printed = "0.02", .computed = 2 * std::numbers::pi / 300, .unit = " 1/s"}));
  out.push_back(number_claim(
      {.claim = "example-m", .source = ex, .statement = "m = 2 pi/T1 = 0.63 1/s for T1 = 10 s", .truth = "2 pi / 10"},
      {.printed = "0.63", .computed = 2 * std::numbers::pi / 10, .unit = " 1/s"}));
  out.push_back(number_claim({.claim = "example-wave-slope",
                              .source = ex,
                              .statement = "theta/g = 0.123 rad corresponds to a wave slope of 7 degrees",
                              .truth = "tan 7 deg"},
                             {.printed = "0.123", .computed = std::tan(7 * constants::deg), .unit = ""}));
  return out;
}

}  // namespace

void register_roitenberg_asymptotic_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r4-rolling-fast", "Rolling, fast-wave approximation m >> k, r, s", "Roitenberg (1943)", "§4",
               roitenberg_1943({cite::eq(4, 4)}), CaseKind::asymptotic,
               "the approximation (4.4); the truth it is measured against is (4.3) (exact forced "
               "response), the start being (4.3) at t = 0 with U = 0",
               kSystemPrecession},
      join(gyro_params(),
           std::vector<ParamSpec>{{"roll_period", constants::roitenberg_roll_period, "s",
                                   "orbital (rolling) period 2 pi/m", Domain::positive},
                                  {"roll_amp", constants::roitenberg_roll_amplitude, "rad", "theta/g", Domain::any}},
           time_params(60, 600)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        VerticalParams p = vertical(v, false);
        const double m = 2 * std::numbers::pi / v.at("roll_period"), amp = v.at("roll_amp");
        if (p.s == 0 && std::abs(m * m - p.k * p.r) <= 1e-12 * p.k * p.r)
          throw CaseInputError("r4-rolling-fast: m^2 = kr with s = 0 is resonant; (4.3) does not exist");
        ManoeuvreSegment seg;
        seg.roll_freq = m;
        seg.roll_amp = amp;
        const auto ex0 = rolling_particular(p.s, p.k, p.r, m, amp, 0.0);
        const State4 x0{ex0[0], 0, 0, ex0[1]};
        return vertical_run(
            p, single_segment(seg, 0.0, 0.0), x0, grid(v),
            [=](double t) {
              const auto a = rolling_fast(p.k, p.r, m, amp, t);
              return State4{a[0], 0, 0, a[1]};
            },
            base_rate(p) + m);
      },
      rolling_fast_claims));
}

}  // namespace gyro
