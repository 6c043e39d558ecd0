// Roitenberg (1943) §5b: the approximations for a fast circulation, measured against the exact
// solution of (2.12) ((5.20), verified against every solver in r5-circulation).
//
//   r5-fast-circulation     (5.21)–(5.34), small parameter sqrt(kr)/ω
#include "fast_circulation.hpp"
#include "case_common.hpp"
#include "gyrobench/cases/roitenberg.hpp"
#include "gyrobench/verify/claim_ladder.hpp"

#include "gyrobench/models/roitenberg_asymptotics.hpp"

#include <functional>

namespace gyro {

namespace rcases {

// (5.20)–(5.34) are for s = 0, with U and v/R dropped (§5).
VerticalParams fast_circ_params(const ParamMap& v) {
  VerticalParams p;
  p.k = v.at("k");
  p.r = v.at("r");
  p.g = v.at("g");
  p.s = 0;
  p.U = 0;
  p.R = std::numeric_limits<double>::infinity();
  return p;
}

}  // namespace rcases

using namespace rcases;

namespace {

// ---- fast circulation ----------------------------------------------------------------------

std::vector<ClaimRecord> fast_circ_claims(const ParamMap& v) {
  const VerticalParams p = fast_circ_params(v);
  const double k = p.k, r = p.r, g = p.g, vs = v.at("v"), w0 = v.at("omega"), n = std::sqrt(k * r);
  std::vector<double> eps = halving(n / std::abs(w0));
  const double sign = w0 < 0 ? -1 : 1;
  auto omega_of = [&](double e) { return sign * n / e; };
  const std::string truth = "exact (5.20) (verified against every solver in r5-circulation)";
  auto exact = [&](double w, double t) { return circulation_from_rest_s0(k, r, vs, w, g, t); };
  std::vector<ClaimRecord> out;
  // Expected orders, from (5.20) with ε = sqrt(kr)/ω ≪ 1 and nt ≤ 2πNε over N circulations
  // (n = sqrt(kr), c = vω/g):
  //  gyros:    γ = (kc/ω)[cos ωt cos nt + ε sin ωt sin nt] + kωc/(kr − ω²) + O(ε²); (5.22) keeps
  //            cos ωt only, an error (kc/ω)[cos ωt (cos nt − 1) + ε sin ωt sin nt] = O(ε²)
  //            relative: order 2.
  //  pendulum: the two terms of (5.20) have coefficients ±ε/2 and nearly cancel:
  //            β = −εc cos ωt sin nt + O(ε²c), a slow secular swing at the free frequency,
  //            while (5.23) gives β = O(ε²c) sin ωt — the leading behaviour is the difference
  //            (5.22) discards.  Expected order 1 is what a consistent approximation would give;
  //            the measurement decides.
  for (int circ : {1, 4})
    for (int part : {0, 1}) {
      const std::string who = part == 0 ? "pendulum" : "gyro";
      out.push_back(ladder_claim(
          {.claim = who + "-" + std::to_string(circ) + "-circ",
           .source = roitenberg_1943({cite::eq(5, 23)}),
           .statement =
               "(5.23): the " + who + " in a fast circulation, over " + std::to_string(circ) + " circulation(s)",
           .truth = truth},
          {.quantity = part == 0 ? "w" : "theta",
           .interval = circ == 1 ? "one circulation" : std::to_string(circ) + " circulations",
           .parameter = "sqrt(kr)/omega",
           .expected_order = part == 0 ? 1.0 : 2.0,
           .rungs = eps,
           .rung =
               [&, part, circ](double e) {
                 const double w = omega_of(e);
                 return max_over(
                     [&](double t) -> std::array<double, 2> {
                       const State4 x = exact(w, t);
                       const auto a = fast_circulation(k, r, vs, w, g, t);
                       const int i = 2 * part;
                       return {std::hypot(a[i] - x[i], a[i + 1] - x[i + 1]), std::hypot(x[i], x[i + 1])};
                     },
                     2 * std::numbers::pi * circ / std::abs(w));
               },
           // The error is a phase drift (the free frequency sqrt(kr) beside omega) that
           // accumulates over the circulations: rule (a)'s bound grows with their number.
           .periods = static_cast<double>(circ)}));
    }
  // (5.28): the moduli of (5.23) with kr − ω² ≈ −ω² (a further O(ε²)): orders as (5.23).
  for (int part : {0, 1}) {
    const std::string who = part == 0 ? "pendulum" : "gyro";
    out.push_back(ladder_claim({.claim = who + "-modulus",
                                .source = roitenberg_1943({cite::eq(5, 28)}),
                                .statement = "(5.28): |" + std::string(part == 0 ? "w" : "theta") +
                                             "| = 2|...| |sin(omega t/2)| in a fast circulation",
                                .truth = truth},
                               {.quantity = part == 0 ? "|w|" : "|theta|",
                                .interval = "one circulation",
                                .parameter = "sqrt(kr)/omega",
                                .expected_order = part == 0 ? 1.0 : 2.0,
                                .rungs = eps,
                                .rung = [&, part](double e) {
                                  const double w = omega_of(e);
                                  return max_over(
                                      [&](double t) -> std::array<double, 2> {
                                        const State4 x = exact(w, t);
                                        const double m =
                                            part == 0 ? std::hypot(x[ALPHA], x[BETA]) : std::hypot(x[GAMMA], x[DELTA]);
                                        return {std::abs(fast_circulation_moduli(k, r, vs, w, g, t)[part] - m), m};
                                      },
                                      2 * std::numbers::pi / std::abs(w));
                                }}));
  }
  // A statement that a part is 0 (whose own value is the error) is judged on that part's scale
  // over the manoeuvre and the free motion it leaves (s = 0: the pairs (alpha, delta) and
  // (beta, gamma) swing with amplitudes sqrt(alpha^2 + (r/k) delta^2), sqrt(beta^2 + (r/k) gamma^2),
  // so the pendulum's after-swing is at most sqrt(|w|^2 + (r/k)|theta|^2) from the end state):
  //  the gyros: |theta| reaches 2kv/g at the reversal ((5.32): gamma = -2kv/g), their own largest
  //    value over a circulation;
  //  the pendulum after a reversal: the swing 2 sqrt(kr) v/g it is left with ((5.34)), its own
  //    largest deviation over the half circulation and the motion after it (not the gyros': the
  //    two differ by sqrt(r/k));
  //  the pendulum after a full circulation: its own largest |w| over the circulation, or the
  //    after-swing if larger — computed, since the motion after is not (5.34)'s.
  const double gyro_scale = 2 * k * std::abs(vs) / g, pendulum_scale = 2 * n * std::abs(vs) / g;
  auto after_swing = [&](const State4& x) {
    return std::sqrt(x[ALPHA] * x[ALPHA] + x[BETA] * x[BETA] + (r / k) * (x[GAMMA] * x[GAMMA] + x[DELTA] * x[DELTA]));
  };
  // (5.29): |w| = 0 for a very fast circulation, on the swing a reversal at the same speed
  // leaves the pendulum (5.34): the exact max |w| over a circulation is about 2 pi eps sqrt(kr)v/g,
  // pi eps of that scale: order 1.
  out.push_back(
      ladder_claim({.claim = "pendulum-vanishes",
                    .source = roitenberg_1943({cite::eq(5, 29)}),
                    .statement = "(5.29): |w| = 0 for a very fast circulation",
                    .truth = truth},
                   {.quantity = "|w|",
                    .interval = "one circulation, on the pendulum's swing after a reversal at the same speed (5.34)",
                    .parameter = "sqrt(kr)/omega",
                    .expected_order = 1.0,
                    .rungs = eps,
                    .rung = [&](double e) {
                      const double w = omega_of(e);
                      return LadderRung{max_over(
                                            [&](double t) -> std::array<double, 2> {
                                              const State4 x = exact(w, t);
                                              return {std::hypot(x[ALPHA], x[BETA]), 0.0};
                                            },
                                            2 * std::numbers::pi / std::abs(w))
                                            .error,
                                        pendulum_scale};
                    }}));
  // (5.28)'s largest pendulum deviation in a circulation, 2 eps sqrt(kr) v/g at omega t = 180 deg,
  // against the exact largest |w| over the circulation: the quantity is that maximum, its scale
  // its exact value.  Expected order 1, as (5.23) from which it comes.
  {
    auto exact_max = [&](double w) {
      return max_over(
                 [&](double t) -> std::array<double, 2> {
                   const State4 x = exact(w, t);
                   return {0.0, std::hypot(x[ALPHA], x[BETA])};
                 },
                 2 * std::numbers::pi / std::abs(w), 4096)
          .scale;
    };
    auto printed_max = [&](double w) {
      return fast_circulation_moduli(k, r, vs, w, g, std::numbers::pi / std::abs(w))[0];
    };
    ClaimRecord c = ladder_claim(
        {.claim = "pendulum-max-ratio",
         .source = roitenberg_1943({cite::eq(5, 28)}),
         .statement =
             "(5.28): the pendulum's largest deviation in a fast circulation is 2 (sqrt(kr)/omega) sqrt(kr) v/g",
         .truth = truth},
        {.quantity = "max |w|",
         .interval = "one circulation",
         .parameter = "sqrt(kr)/omega",
         .expected_order = 1.0,
         .rungs = eps,
         .rung = [&](double e) {
           const double w = omega_of(e), m = exact_max(w);
           return LadderRung{std::abs(m - printed_max(w)), m};
         }});
    const double wf = omega_of(eps.back());
    c.detail += fmt::format("; exact max |w| / printed = {:.3f} at sqrt(kr)/omega = {:.3g} (pi = 3.142)",
                            exact_max(wf) / printed_max(wf), eps.back());
    out.push_back(c);
  }
  // (5.30): back on the same course (ωt = 2π) the exact state is O(ε)·scale (phases 2πε).
  // Per part, each on its own scale (above): the pendulum's |w| is O(ε) of its scale (phases
  // 2πε), the gyros' |θ| O(ε²) (the O(ε) terms of (5.20)'s θ cancel over a whole circulation).
  for (int part : {0, 1}) {
    const bool pend = part == 0;
    out.push_back(ladder_claim(
        {.claim = pend ? "same-course-pendulum" : "same-course-gyro",
         .source = roitenberg_1943({cite::eq(5, 30)}),
         .statement = std::string("(5.30): ") + (pend ? "|w|" : "|theta|") + " = 0 after a full fast circulation",
         .truth = truth},
        {.quantity = pend ? "|w|" : "|theta|",
         .interval = "the circulation and the free motion after it",
         .parameter = "sqrt(kr)/omega",
         .expected_order = pend ? 1.0 : 2.0,
         .rungs = eps,
         .rung = [&, pend](double e) {
           const double w = omega_of(e), T = 2 * std::numbers::pi / std::abs(w);
           const State4 x = exact(w, T);
           if (!pend) return LadderRung{std::hypot(x[GAMMA], x[DELTA]), gyro_scale};
           const LadderRung own = max_over(
               [&](double t) -> std::array<double, 2> {
                 const State4 y = exact(w, t);
                 return {0.0, std::hypot(y[ALPHA], y[BETA])};
               },
               T);
           return LadderRung{std::hypot(x[ALPHA], x[BETA]), std::max(own.scale, after_swing(x))};
         }}));
  }
  // (5.32): at the reversal (ωt = π) β = O(ε)·(sqrt(kr) v/g) and γ = −2kv/g (1 + O(ε²)): order 1
  // for the pendulum (alpha = beta = 0), order 2 for the gyros (gamma = -2kv/g, delta = 0).
  for (int part : {0, 1}) {
    const bool pend = part == 0;
    out.push_back(ladder_claim({.claim = pend ? "reversal-state-pendulum" : "reversal-state-gyro",
                                .source = roitenberg_1943({cite::eq(5, 32)}),
                                .statement = pend ? "(5.32): alpha = beta = 0 after a fast half circulation"
                                                  : "(5.32): gamma = -2kv/g, delta = 0 after a fast half circulation",
                                .truth = truth},
                               {.quantity = pend ? "w" : "theta",
                                .interval = "the half circulation and the free motion after it",
                                .parameter = "sqrt(kr)/omega",
                                .expected_order = pend ? 1.0 : 2.0,
                                .rungs = eps,
                                .rung = [&, pend](double e) {
                                  const double w = omega_of(e);
                                  const State4 x = exact(w, std::numbers::pi / std::abs(w));
                                  const auto a = reversal_state(k, vs, g);
                                  const int i0 = pend ? ALPHA : GAMMA;
                                  const double d = std::hypot(
                                      a[static_cast<std::size_t>(i0)] - x[static_cast<std::size_t>(i0)],
                                      a[static_cast<std::size_t>(i0 + 1)] - x[static_cast<std::size_t>(i0 + 1)]);
                                  return LadderRung{d, pend ? pendulum_scale : gyro_scale};
                                }}));
  }
  // (5.34): after the reversal, ω = 0 and s = 0: β swings with amplitude
  // sqrt(β1² + (r/k)γ1²); β1 = O(ε) enters squared, γ1's error is O(ε²): order 2.
  out.push_back(ladder_claim({.claim = "reversal-beta-max",
                              .source = roitenberg_1943({cite::eq(5, 34)}),
                              .statement = "(5.34): beta_max = 2 sqrt(kr) v/g after a fast reversal",
                              .truth = truth},
                             {.quantity = "beta_max",
                              .interval = "the free motion after the reversal",
                              .parameter = "sqrt(kr)/omega",
                              .expected_order = 2.0,
                              .rungs = eps,
                              .rung =  // The amplitude itself: its scale is (5.34)'s value.
                              [&](double e) {
                                const double w = omega_of(e);
                                const State4 x = exact(w, std::numbers::pi / std::abs(w));
                                const double amp = std::sqrt(x[BETA] * x[BETA] + (r / k) * x[GAMMA] * x[GAMMA]);
                                const double bm = reversal_beta_max(k, r, vs, g);
                                return LadderRung{std::abs(amp - bm), bm};
                              }}));
  return out;
}

}  // namespace

void register_roitenberg_fast_circulation_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r5-fast-circulation", "A fast circulation, sqrt(kr) << omega, s = 0", "Roitenberg (1943)", "§5b",
               roitenberg_1943({cite::eqs(5, 21, 34)}), CaseKind::asymptotic,
               "(5.23) from rest; measured against the exact (5.20)", kSystemPrecession},
      join(
          std::vector<ParamSpec>{
              {"k", constants::roitenberg_k, "1/s", "pendulosity lP/2H (2.13)", Domain::positive},
              {"r", constants::roitenberg_r, "1/s", "spring stiffness over 2H (2.13)", Domain::positive},
              {"g", constants::roitenberg_g, "m/s^2", "gravity", Domain::positive},
              {"v", 10.0, "m/s", "ship speed", Domain::any},
              {"omega", 0.2, "rad/s", "turn rate (sqrt(kr)/omega is the small parameter)", Domain::any}},
          time_params(2 * std::numbers::pi / 0.2, 400)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = fast_circ_params(v);
        const double vs = v.at("v"), w = v.at("omega");
        if (std::abs(w * w - p.k * p.r) <= 1e-12 * p.k * p.r || w == 0)
          throw CaseInputError("r5-fast-circulation: needs omega != 0 and omega^2 != kr");
        ManoeuvreSegment seg;
        seg.turn_rate = w;
        return vertical_run(
            p, single_segment(seg, vs, 0.0), State4{}, grid(v),
            [=](double t) {
              const auto a = fast_circulation(p.k, p.r, vs, w, p.g, t);
              return State4{a[0], a[1], a[2], a[3]};
            },
            base_rate(p) + std::abs(w));
      },
      [](const ParamMap& v) {
        std::vector<ClaimRecord> c = fast_circ_claims(v), after = reversal_claims(v);
        c.insert(c.end(), after.begin(), after.end());
        return c;
      }));
}

}  // namespace gyro
