// Roitenberg (1943) §9: a short free period, kr >> nu^2.
//
//   r9-short-period  the run: the worst-case manoeuvre of §7 at kr >> nu^2 (reference: the
//                    Duhamel solution (7.19)); the claims: (9.3)-(9.4) against (7.38), the
//                    aperiodic limit (9.5)-(9.6), the one-gyro pendulum (9.7)-(9.8) and the ratio e.
#include "ballistic_case.hpp"
#include "cases/roitenberg/case_common.hpp"
#include "gyrobench/cases/roitenberg.hpp"
#include "gyrobench/models/constants.hpp"
#include "gyrobench/verify/claim_ladder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace gyro {

using namespace rcases;
using namespace ballistic_case;

namespace {

// ---- §9: a short free period, kr ≫ ν² ---------------------------------------------------------
// (9.4): B1 = (1/(1 − D)) (sqrt(kr)/ν) exp[−(π/2 − λ) tg λ], from (9.1)–(9.2) (a ≈ k/g, b ≈ 0,
// ε = π/2).  Units of ν.
double B1_of(double x, double lam) {
  const double tl = std::tan(lam);
  const double D = std::exp(-std::numbers::pi * tl);  // (7.34) with s/(2q) = tg λ
  return std::sqrt(x) / (1 - D) * std::exp(-(std::numbers::pi / 2 - lam) * tl);
}

// The case's worst-case setting at s/nu = s_nu, kr/nu^2 = x.
ParamMap worst_case_params(const ParamMap& v, double x, double s_nu) {
  return {{"s_nu", s_nu},
          {"kr_nu2", x},
          {"k_over_r", 1.0},
          {"g", constants::roitenberg_g},
          {"R", constants::roitenberg_R},
          {"U", constants::roitenberg_U},
          {"phi_deg", 45.0},
          {"vm", v.at("vm")},
          {"chi_deg", 0.0},
          {"reversals", 6.0},
          {"seed", 1.0},
          {"T", v.at("T")},
          {"n_out", v.at("n_out")}};
}

// "For arbitrarily small q the reasoning that gives (7.35) holds, and so does (9.3)": the worst
// case by simulation — (7.7) by expm along the (7.28) manoeuvre, enough reversals for D^N < 1e-12
// — against (7.38), as q -> 0 (pi/2 - lambda halving from 0.2 at the case's kr).  The limit is
// reached to 1e-9 as for worst-case-limit (the partial sums are exact to rounding).
ClaimRecord small_q_claim(const ParamMap& v) {
  const double x = v.at("kr_nu2");
  double worst = 0;
  std::string per;
  for (double d : halving(0.2)) {
    // s = 2 sqrt(kr) sin lambda (7.23)
    const Setup s = setup(worst_case_params(v, x, 2 * std::sin(std::numbers::pi / 2 - d) * std::sqrt(x)));
    if (first_reversal(s.wc) != 1)
      throw CaseInputError(
          fmt::format("r9-short-period: at pi/2 - lambda = {:.3g} the first reversal is not at "
                      "sigma_1 > 0",
                      d));
    int N = 1;
    while (std::pow(s.wc.D, N) > 1e-12 && N < 60) ++N;
    const double Wm = worst_case_deviation(s.bp, s.vm), e = std::abs(simulated_worst(s, N) - Wm) / Wm;
    worst = std::max(worst, e);
    per += fmt::format("{}{:.3g}: {:.1e}", per.empty() ? "" : ", ", d, e);
  }
  ClaimRecord c = check_claim(
      {.claim = "9.3-as-q-to-0",
       .source = roitenberg_1943({cite::eq(9, 3)}),
       .statement = "(9.3) stays valid for arbitrarily small q, down to the aperiodic limit",
       .truth = fmt::format("(7.7) by expm along the worst-case manoeuvre (7.28) at kr = {:.0f} nu^2, as q -> 0", x)},
      {.printed = "W_m(inf) = 2 B v_m/sqrt(gR) as q -> 0",
       .measured = worst,
       .bound = 1e-9,
       .computed = fmt::format("largest |simulated / (7.38) - 1| = {:.1e}", worst)});
  c.detail = "simulated / (7.38) - 1 at pi/2 - lambda = " + per + fmt::format(" (bound {:.0e})", *c.bound);
  return c;
}

std::vector<ClaimRecord> short_period_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  const double lam = std::asin(0.5 * v.at("s_over_sqrt_kr"));  // sin λ = s/(2 sqrt(kr)) (7.23)
  const double x0 = v.at("kr_nu2");
  // (9.3)–(9.4) against (7.38) at fixed λ as ν²/kr shrinks.  Derivation of the order, with
  // x = kr/ν² and units of ν: A = sqrt((x − 1)² + s²)/q, so cos ε = −(s/x) q/sqrt((x−1)² + s²)
  // ≈ −sin 2λ/x and ε − π/2 ≈ sin 2λ / x: f2 = f2(9.4)·(1 + 2 sin²λ/x).  f1 = sqrt(x − 2 + 1/x +
  // 4 sin²λ) = sqrt(x)(1 − cos 2λ/x).  Together B/B1 = 1 + (4 sin²λ − 1)/x + O(1/x²): order 1,
  // and order 2 at sin λ = 1/2 (s = sqrt(kr)), where the first-order terms cancel.
  const double first = 4 * std::sin(lam) * std::sin(lam) - 1;
  out.push_back(ladder_claim(
      {.claim = "B1-short-period",
       .source = roitenberg_1943({cite::eqs(9, 1, 4)}),
       .statement = "(9.3)-(9.4): B1 replaces B for kr >> nu^2",
       .truth = "(7.38) at the same s, kr"},
      {.quantity = "B",
       .interval = "the limit t -> inf (one number)",
       .parameter = "nu^2/kr",
       .expected_order = std::abs(first) < 1e-9 ? 2.0 : 1.0,
       .rungs = halving(1 / x0),
       .rung =  // The quantity is B itself (a single number at each kr): its scale is its exact value (7.38).
       [&](double e) {
         const double x = 1 / e, root = std::sqrt(x), sn = 2 * root * std::sin(lam);
         const double B = worst_case({sn, root, root, 1.0, 1.0}).B;
         return LadderRung{std::abs(B1_of(x, lam) - B), B};
       },
       // Rule (c): the expansion above gives the leading coefficient |4 sin^2 lambda - 1|.
       .next_term = std::abs(first) < 1e-9 ? std::optional<double>() : std::abs(first)}));
  // (9.5): the limit of (9.4) as q → 0 (λ → π/2): (π/2 − λ) tg λ = δ cot δ → 1 − δ²/3 and
  // D = e^{−π tg λ} → 0, so B1 → sqrt(kr)/(e ν) with error O(δ²): order 2 in δ = π/2 − λ.
  out.push_back(ladder_claim({.claim = "aperiodic-limit",
                              .source = roitenberg_1943({cite::eqs(9, 5, 6)}),
                              .statement = "(9.5): at sqrt(kr) = s/2, B1 = sqrt(kr)/(e nu)",
                              .truth = "(9.4) evaluated as lambda -> pi/2"},
                             {.quantity = "B1",
                              .interval = "the limit t -> inf (one number)",
                              .parameter = "pi/2 - lambda",
                              .expected_order = 2.0,
                              .rungs = halving(0.2),
                              .rung =  // B1 at the limit, (9.5)'s value, is the quantity's scale.
                              [&](double d) {
                                const double b95 = std::sqrt(x0) / std::numbers::e;
                                return LadderRung{std::abs(B1_of(x0, std::numbers::pi / 2 - d) - b95), b95};
                              },
                              // Rule (c): exp(-delta cot delta) = e^-1 (1 + delta^2/3 + ...).
                              .next_term = 1.0 / 3}));
  // (9.6) against the exact (7.38) at the aperiodic limit s = 2 sqrt(kr) (q = 0, where
  // worst_case takes each constant's limit), as ν²/kr shrinks: B(7.38)/B(9.6) = 1 + (4 sin²λ −
  // 1)/x + O(1/x²) at λ = π/2 (the expansion above), so (9.6)'s error is 3/x of B: order 1 in
  // ν²/kr with the derived coefficient 3.  The quantity is B at the limit, its scale its exact
  // value.
  // The rule (c) ladders in nu^2/kr: a derived limit's error against the exact number (its scale),
  // order 1 with the derived leading coefficient `next`.
  auto in_nu2_over_kr = [&](std::string quantity, std::function<LadderRung(double)> rung, double next) {
    return Ladder{.quantity = std::move(quantity),
                  .interval = "the limit t -> inf (one number)",
                  .parameter = "nu^2/kr",
                  .expected_order = 1.0,
                  .rungs = halving(1 / x0),
                  .rung = std::move(rung),
                  .next_term = next};
  };
  auto B_aperiodic = [](double x) {
    const double root = std::sqrt(x);
    return worst_case({2 * root, root, root, 1.0, 1.0}).B;
  };
  out.push_back(ladder_claim(
      {.claim = "9.6-vs-exact",
       .source = roitenberg_1943({cite::eq(9, 6)}),
       .statement = "(9.6): W_m(inf) = 2 (sqrt(kr)/nu)(1/e) v_m/sqrt(gR) at the aperiodic limit sqrt(kr) = s/2",
       .truth = "(7.38) at s = 2 sqrt(kr), q = 0"},
      in_nu2_over_kr(
          "B",
          [&](double e) {
            const double x = 1 / e, B = B_aperiodic(x);
            return LadderRung{std::abs(std::sqrt(x) / std::numbers::e - B), B};
          },
          3.0)));
  // (9.7)-(9.8): the one-gyro pendulum with the same damping time, s1 = sqrt(kr): its worst case
  // is 2 (nu^2 + s1^2)/(nu s1) v_m/sqrt(gR) (9.7), the four-gyro vertical's 2 B v_m/sqrt(gR) with
  // B of (7.38) at the aperiodic limit (exact, not (9.6)).  Their ratio is e only as kr/nu^2 -> inf
  // ((9.8) over (9.6) is e by construction): a derived limit, rule (c).  With B = (sqrt(x)/e)(1 +
  // 3/x + ...) (above) and (9.7)'s (1 + x)/sqrt(x) = sqrt(x)(1 + 1/x), the ratio is
  // e (1 - 2/x + O(1/x^2)): its error relative to itself has the leading coefficient 2.
  {
    auto ratio = [&](double x) { return ((1 + x) / std::sqrt(x)) / B_aperiodic(x); };
    ClaimRecord c =
        ladder_claim({.claim = "ratio-e",
                      .source = roitenberg_1943({cite::eqs(9, 6, 8)}),
                      .statement = "the four-gyro vertical is e = 2.7 times better than the one-gyro pendulum",
                      .truth = "(9.7) over (7.38) at the aperiodic limit"},
                     in_nu2_over_kr(
                         "the ratio",
                         [&](double e) {
                           const double x = 1 / e, q = ratio(x);
                           return LadderRung{std::abs(q - std::numbers::e), q};
                         },
                         2.0));
    c.detail += fmt::format(
        "; over the paper's periods the ratio is {:.3f} at kr = 36 nu^2, {:.3f} at 81 nu^2; "
        "e = {:.4f} printed as 2.7",
        ratio(36), ratio(81), std::numbers::e);
    out.push_back(c);
  }
  // "Comparing (9.6) with (9.3), W_m(inf) is least at lambda = pi/2 against lambda < pi/2": at the
  // case's kr, on 400 values of lambda in (0, pi/2] — with (9.4) (the paper's approximation, where
  // the statement is made) and with the exact (7.38) at s = 2 sqrt(kr) sin lambda.
  {
    const int n = 400;
    double b_end = 0, b_min = INFINITY, lam_min = 0, e_end = 0, e_min = INFINITY, elam_min = 0;
    for (int i = 1; i <= n; ++i) {
      const double l = std::numbers::pi / 2 * i / n, root = std::sqrt(x0);
      const double b = i == n ? root / std::numbers::e : B1_of(x0, l);  // (9.5) at the limit itself
      const double ex = worst_case({2 * root * std::sin(l), root, root, 1.0, 1.0}).B;
      if (b < b_min) b_min = b, lam_min = l;
      if (ex < e_min) e_min = ex, elam_min = l;
      if (i == n) b_end = b, e_end = ex;
    }
    const double deg = 180 / std::numbers::pi;
    ClaimRecord c = check_claim(
        {.claim = "least-at-pi-2",
         .source = roitenberg_1943({cite::eqs(9, 3, 6)}),
         .statement = "W_m(inf) is least at lambda = pi/2 (the aperiodic limit), against lambda < pi/2",
         .truth = fmt::format("(9.4) and the exact (7.38) at kr = {:.0f} nu^2 on {} values of lambda in (0, 90] deg",
                              x0, n)},
        {.printed = "least at lambda = 90 deg",
         .measured = (b_end - b_min) / b_min,
         .bound = 0.0,
         .computed = fmt::format(
             "(9.4): least at lambda = {:.2f} deg (B1 = {:.4f}); exact (7.38): least at {:.2f} deg (B = {:.4f}, "
             "{:.4f} at 90 deg)",
             lam_min * deg, b_min, elam_min * deg, e_min, e_end)});
    c.detail = c.computed;
    out.push_back(c);
  }
  // The paper's range of periods: "periods of the order of 10-15 min, which corresponds to
  // sqrt(kr) from 6 nu to 9 nu" (§9), with 2 pi/nu = 84.4 min the Schuler period:
  // sqrt(kr)/nu = 84.4 min / T.  "Of the order of" (порядка) reads the periods to one
  // significant digit (10 and 15: +-5 min), and that spread carries to sqrt(kr)/nu as
  // 84.4 min * 5 min / T^2 (rule (b): a computed value inherits its printed inputs' rounding).
  // One statement, one verdict: both ends, the worse one deciding.
  {
    const double schuler_min = 2 * std::numbers::pi / std::sqrt(constants::roitenberg_g / constants::roitenberg_R) / 60;
    const double at15 = schuler_min / 15, at10 = schuler_min / 10;
    const double tol = printed_precision("9", Reading::as_printed);
    const double spread15 = schuler_min * printed_precision("15", Reading::about) / (15.0 * 15.0);
    const double spread10 = schuler_min * printed_precision("10", Reading::about) / (10.0 * 10.0);
    const bool worse_is_10 = std::abs(at10 - 9) - tol - spread10 > std::abs(at15 - 6) - tol - spread15;
    out.push_back(number_claim(
        {.claim = "periods-10-15-min",
         .source = roitenberg_1943({cite::sec(9)}),
         .statement = "periods of the order of 10-15 min correspond to sqrt(kr) = 6 nu to 9 nu",
         .truth = "sqrt(kr)/nu = (2 pi/nu)/T at both ends; the worse end judged"},
        {.printed = worse_is_10 ? "9" : "6",
         .computed = worse_is_10 ? at10 : at15,
         .propagated = worse_is_10 ? spread10 : spread15,
         .unit = " nu",
         .detail =
             fmt::format("15 min is {:.3f} nu (printed 6), 10 min is {:.3f} nu (printed 9): both "
                         "{:.2f}% below, the ratio 90 min/84.4 min of taking 2 pi/nu as 90 min; 6 nu and "
                         "9 nu are periods of {:.2f} and {:.2f} min; 'of the order of' 10 and 15 min (+-5 "
                         "min) moves sqrt(kr) by +-{:.2f} nu at 10 min and +-{:.2f} nu at 15 min",
                         at15, at10, 100 * (at15 / 6 - 1), schuler_min / 6, schuler_min / 9, spread10, spread15)}));
  }
  {
    // (9.7): (ν² + s1²)/(ν s1) ≈ s1/ν with s1 = sqrt(kr): relative error ν²/kr, order 1.
    out.push_back(ladder_claim({.claim = "one-gyro-approx",
                                .source = roitenberg_1943({cite::eq(9, 7)}),
                                .statement = "(9.7): 2 (nu^2 + s1^2)/(nu s1) ~ 2 s1/nu for the one-gyro pendulum",
                                .truth = "the exact (9.7)"},
                               // The coefficient itself: its scale is its exact value.  Rule (c):
                               // 1 - s1^2/(1 + s1^2) = nu^2/(nu^2 + kr), coefficient 1.
                               in_nu2_over_kr(
                                   "the one-gyro coefficient",
                                   [&](double e) {
                                     const double s1 = std::sqrt(1 / e);
                                     const double exact = (1 + s1 * s1) / s1;
                                     return LadderRung{std::abs(s1 - exact), exact};
                                   },
                                   1.0)));
  }
  out.push_back(small_q_claim(v));
  return out;
}

}  // namespace

void register_roitenberg_short_period_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r9-short-period", "Short free period kr >> nu^2: the ballistic coefficient B1", "Roitenberg (1943)",
               "§9", roitenberg_1943({cite::eqs(9, 1, 8)}), CaseKind::asymptotic,
               "the run is the worst-case manoeuvre at kr >> nu^2 (reference: (7.19)); the claims measure "
               "(9.3)-(9.8) against (7.38) and the limits",
               kSystemPrecession},
      std::vector<ParamSpec>{
          {"kr_nu2", 36.0, "", "kr / nu^2 (the paper's 10-15 min periods: 36-81)", Domain::positive},
          {"s_over_sqrt_kr", 1.4, "", "s / sqrt(kr) = 2 sin lambda, in (0, 2)", Domain::positive},
          {"vm", 15.0, "m/s", "full speed", Domain::positive},
          {"T", 0.0, "s", "evaluation time (0: sigma_N + half a free period)", Domain::nonnegative},
          {"n_out", 400.0, "", "number of output intervals on [0, T]", Domain::count},
      },
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        if (!(v.at("s_over_sqrt_kr") < 2))
          throw CaseInputError("r9-short-period: s/sqrt(kr) must be < 2 (oscillatory)");
        const ParamMap w = worst_case_params(v, v.at("kr_nu2"), v.at("s_over_sqrt_kr") * std::sqrt(v.at("kr_nu2")));
        return worst_case_run(setup(w), static_cast<int>(v.at("n_out")));
      },
      short_period_claims));
}

}  // namespace gyro
