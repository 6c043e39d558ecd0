// Roitenberg (1943) §5a: the approximations for a short acceleration, measured against the
// exact solution of (2.12) (the closed forms (5.5), (3.4), verified against every solver in the
// exact cases).
//
//   r5-short-acceleration   (5.6)–(5.13), small parameter q·t1
#include "case_common.hpp"
#include "gyrobench/verify/claim_ladder.hpp"

#include "gyrobench/models/roitenberg_asymptotics.hpp"

namespace gyro {

using namespace rcases;

namespace {

// ---- short acceleration ------------------------------------------------------------------

// Exact: (5.5) during the manoeuvre [0, t1] (any damping: the general form), then free motion
// (3.4)–(3.5) from the state at t1 (U and v/R dropped as in §5).
State4 short_acc_exact(const VerticalParams& p, double dv, double t1, double t) {
  const double j = dv / t1;
  if (t <= t1) return acceleration_solution(p, j, State4{}, t);
  return fixed_base_solution(p, 0.0, 0.0, acceleration_solution(p, j, State4{}, t1), t - t1);
}

// The paper's picture: (5.5) during the manoeuvre; from t1 on, the free motion from (5.8)
// ((5.12) for s = 0).
State4 short_acc_approx(const VerticalParams& p, double dv, double t1, double t) {
  if (t <= t1) return acceleration_solution(p, dv / t1, State4{}, t);
  const auto e = short_acceleration_end(p.s, p.k, dv, p.g);
  if (p.s == 0) {
    const auto bg = short_acceleration_after_s0(p.k, p.r, dv, p.g, t - t1);
    return {0, bg[0], bg[1], 0};
  }
  return fixed_base_solution(p, 0.0, 0.0, State4{0, e[0], e[1], 0}, t - t1);
}

std::vector<ClaimRecord> short_acc_claims(const ParamMap& v) {
  const VerticalParams p = vertical(v, false);
  VerticalParams p0 = p;
  p0.s = 0;
  const double dv = v.at("dv"), t1 = v.at("t1"), g = p.g, k = p.k;
  // The scales of the two quantities the statements describe, each its own largest value over
  // the manoeuvre and the free motion after it: γ reaches k|Δv|/g at the end ((5.8): γ(t1) →
  // −kΔv/g) and decays after it; β is 0 at the end to first order and then swings with the
  // amplitude sqrt(kr)|Δv|/g of (5.13) (s = 0; with s > 0 the swing only decays from it).
  const double gamma_scale = k * std::abs(dv) / g, beta_scale = std::sqrt(p.k * p.r) * std::abs(dv) / g;
  const double q = std::sqrt(p.k * p.r - 0.25 * p.s * p.s), q0 = std::sqrt(p.k * p.r);
  const auto qt = halving(q * t1), qt0 = halving(q0 * t1);
  const std::string truth =
      "exact (5.5) over the manoeuvre, then free motion (3.4) (both verified against every solver)";
  std::vector<ClaimRecord> out;
  // γ(t1) = −(k/q)(j/g) e^{-st1/2} sin qt1 = −(kΔv/g) e^{-st1/2} sin(qt1)/(qt1): relative
  // error s t1/2 + O(t1²) — order 1 with s > 0, order 2 with s = 0.
  out.push_back(ladder_claim(
      {.claim = "end-gamma",
       .source = roitenberg_1943({cite::eq(5, 8)}),
       .statement = "(5.8): gamma = -k dv/g at the end of a short acceleration (s as set)",
       .truth = truth},
      {.quantity = "gamma",
       .interval = "the manoeuvre and the free motion after it",
       .parameter = "q t1",
       .expected_order = p.s > 0 ? 1.0 : 2.0,
       .rungs = qt,
       .rung = [&](double x) {
         const double tt = x / q;
         return LadderRung{std::abs(short_acceleration_end(p.s, k, dv, g)[1] - short_acc_exact(p, dv, tt, tt)[GAMMA]),
                           gamma_scale};
       }}));
  // β(t1) = (j/g)[1 − f(t1)] with f the free solution from (1, 0): f = 1 − kr t1²/2 + O(t1³),
  // so β(t1) = Δv kr t1/(2g) + ... → 0 with t1: order 1.  (5.8)'s −sΔv/2g is a constant: for
  // s > 0 its error cannot shrink (it keeps sin qt1 ≈ qt1 but drops e^{-st1/2}'s matching
  // first-order term).
  out.push_back(ladder_claim(
      {.claim = "end-beta",
       .source = roitenberg_1943({cite::eq(5, 8)}),
       .statement = "(5.8): beta = -s dv/(2g) at the end of a short acceleration (s as set)",
       .truth = truth},
      {.quantity = "beta",
       .interval = "the manoeuvre and the free motion after it",
       .parameter = "q t1",
       .expected_order = 1.0,
       .rungs = qt,
       .rung = [&](double x) {
         const double tt = x / q;
         return LadderRung{std::abs(short_acceleration_end(p.s, k, dv, g)[0] - short_acc_exact(p, dv, tt, tt)[BETA]),
                           beta_scale};
       }}));
  out.push_back(ladder_claim({.claim = "end-beta-s0",
                              .source = roitenberg_1943({cite::eq(5, 9)}),
                              .statement = "(5.9): beta = 0 at the end of a short acceleration (s = 0)",
                              .truth = truth},
                             {.quantity = "beta",
                              .interval = "the manoeuvre and the free motion after it",
                              .parameter = "q t1",
                              .expected_order = 1.0,
                              .rungs = qt0,
                              .rung = [&](double x) {
                                const double tt = x / q0;
                                return LadderRung{std::abs(short_acc_exact(p0, dv, tt, tt)[BETA]), beta_scale};
                              }}));
  // s = 0: the free oscillation after t1 has β amplitude sqrt(β1² + (r/k)γ1²) =
  // (Δv/(g t1))·2 sin(q t1/2) = (sqrt(kr)Δv/g)(1 − (qt1)²/24 + ...): order 2.
  out.push_back(ladder_claim({.claim = "beta-max-s0",
                              .source = roitenberg_1943({cite::eq(5, 13)}),
                              .statement = "(5.13): beta_max = sqrt(kr) dv/g after a short acceleration (s = 0)",
                              .truth = truth},
                             {.quantity = "beta_max",
                              .interval = "the free motion after the manoeuvre",
                              .parameter = "q t1",
                              .expected_order = 2.0,
                              .rungs = qt0,
                              .rung =  // The amplitude itself: its scale is (5.13)'s value.
                              [&](double x) {
                                const double tt = x / q0;
                                const State4 e = short_acc_exact(p0, dv, tt, tt);
                                const double amp = std::sqrt(e[BETA] * e[BETA] + (p.r / p.k) * e[GAMMA] * e[GAMMA]);
                                const double bm = short_acceleration_beta_max(p.k, p.r, dv, g);
                                return LadderRung{std::abs(amp - bm), bm};
                              }}));
  // (5.12) over one free period after t1: the exact motion starts with β(t1) = O(qt1) ≠ 0, a
  // phase offset of O(qt1): order 1 — for β and for γ, each judged on its own scale.
  for (const int comp : {BETA, GAMMA}) {
    const bool b = comp == BETA;
    out.push_back(ladder_claim(
        {.claim = b ? "after-s0-beta" : "after-s0-gamma",
         .source = roitenberg_1943({cite::eq(5, 12)}),
         .statement = std::string("(5.12): the free oscillation after a short acceleration (s = 0), one period: ") +
                      (b ? "beta" : "gamma"),
         .truth = truth},
        {.quantity = b ? "beta" : "gamma",
         .interval = "the manoeuvre and one free period after it",
         .parameter = "q t1",
         .expected_order = 1.0,
         .rungs = qt0,
         .rung = [&, comp, b](double x) {
           const double tt = x / q0;
           double e = 0;
           for (int i = 0; i <= 256; ++i) {
             const double t = tt + 2 * std::numbers::pi / q0 * i / 256;
             const State4 a = short_acc_approx(p0, dv, tt, t), ex = short_acc_exact(p0, dv, tt, t);
             e = std::max(e, std::abs(a[static_cast<std::size_t>(comp)] - ex[static_cast<std::size_t>(comp)]));
           }
           return LadderRung{e, b ? beta_scale : gamma_scale};
         }}));
  }
  return out;
}

}  // namespace

void register_roitenberg_short_manoeuvre_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r5-short-acceleration", "A short acceleration: impulse approximation q t1 << 1", "Roitenberg (1943)",
               "§5a", roitenberg_1943({cite::eqs(5, 6, 13)}), CaseKind::asymptotic,
               "(5.5) during the manoeuvre, then free motion from (5.8) ((5.12) for s = 0); "
               "measured against the exact (5.5) + (3.4)",
               kSystemPrecession},
      join(gyro_params(), initial_params(0, 0, 0, 0),
           std::vector<ParamSpec>{{"dv", 5.0, "m/s", "speed change of the manoeuvre", Domain::any},
                                  {"t1", 60.0, "s", "duration of the manoeuvre", Domain::positive}},
           time_params(1200, 480)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = vertical(v, false);
        const double dv = v.at("dv"), t1 = v.at("t1");
        if (!(t1 < v.at("T"))) throw CaseInputError("r5-short-acceleration: t1 must be shorter than T");
        if (damping_regime(p.s, p.k * p.r) != Damping::under)
          throw CaseInputError("r5-short-acceleration: (5.5) needs kr > s^2/4");
        ManoeuvreSegment acc, cruise;
        acc.duration = t1;
        acc.accel = dv / t1;
        auto man = std::make_shared<const SegmentManoeuvre>(0.0, 0.0, 0.0, std::vector<ManoeuvreSegment>{acc, cruise});
        return vertical_run(
            p, man, initial(v), grid(v), [=](double t) { return short_acc_approx(p, dv, t1, t); }, base_rate(p));
      },
      short_acc_claims));
}

}  // namespace gyro
