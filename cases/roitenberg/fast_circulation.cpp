// Roitenberg (1943) §5b: the approximations for a fast circulation, measured against the exact
// solution of (2.12) ((5.20), verified against every solver in r5-circulation).
//
//   r5-fast-circulation     (5.21)–(5.34), small parameter sqrt(kr)/ω
#include "case_common.hpp"
#include "gyrobench/cases/roitenberg.hpp"
#include "gyrobench/verify/claim_ladder.hpp"

#include "gyrobench/models/roitenberg_asymptotics.hpp"

#include <functional>

namespace gyro {

using namespace rcases;

namespace {

// ---- fast circulation ----------------------------------------------------------------------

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

// Where f has its largest value in [lo, hi] (one maximum there), by golden-section search to 1e-13.
double argmax(const std::function<double(double)>& f, double lo, double hi) {
  const double gr = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    const double a = hi - gr * (hi - lo), b = lo + gr * (hi - lo);
    const bool right = f(a) < f(b);  // the maximum lies in [a, hi]
    (right ? lo : hi) = right ? a : b;
  }
  return 0.5 * (lo + hi);
}

// The instants and the motion after them: where in a circulation the deviation is largest
// ((5.27)'s "at omega t = 180 deg"), and the free motion after a fast reversal (5.33).
std::vector<ClaimRecord> reversal_claims(const ParamMap& v) {
  const VerticalParams p = fast_circ_params(v);
  const double k = p.k, r = p.r, g = p.g, vs = v.at("v"), w0 = v.at("omega"), n = std::sqrt(k * r);
  const std::vector<double> eps = halving(n / std::abs(w0));
  auto omega_of = [&](double e) { return (w0 < 0 ? -1 : 1) * n / e; };
  auto exact = [&](double w, double t) { return circulation_from_rest_s0(k, r, vs, w, g, t); };
  const std::string truth = "exact (5.20) (verified against every solver in r5-circulation)";
  std::vector<ClaimRecord> out;
  // (5.27): "the largest deviations are at omega t = 180 deg", one claim per deviation the sentence
  // speaks of: `modulus` the deviation's size in the exact state, `search` where in the phase its
  // maximum is found.
  auto largest_at_180 = [&](const char* id, const char* whose, const char* quantity, const std::string& how,
                            std::function<double(const State4&)> modulus,
                            std::function<double(const std::function<double(double)>&)> search) {
    return ladder_claim(
        {.claim = id,
         .source = roitenberg_1943({cite::eq(5, 27)}),
         .statement = std::string("the largest deviation in a circulation is at omega t = 180 deg") + whose,
         .truth = truth + ", its largest " + how},
        {.quantity = quantity,
         .interval = "one circulation",
         .parameter = "sqrt(kr)/omega",
         .expected_order = 2.0,
         .rungs = eps,
         .rung = [&, modulus, search](double e) {
           const double w = omega_of(e), aw = std::abs(w);
           const double at = search([&](double phase) { return modulus(exact(w, phase / aw)); });
           return LadderRung{std::abs(at - std::numbers::pi), std::numbers::pi};
         }});
  };
  // The gyros': the exact |theta| is 2(kv/g)|sin(omega t/2)| times 1 + O(eps^2) terms that vary
  // with omega t (from (5.20): the O(eps) terms cancel in the modulus), so its maximum moves by
  // O(eps^2) from pi: order 2, on the scale pi of the phase.  Searched on [pi/2, 3pi/2], where
  // |theta| has one maximum for small eps.
  out.push_back(largest_at_180(
      "max-at-180", " (the reversal)", "omega t at the largest |theta|", "|theta| by golden-section search",
      [](const State4& x) { return std::hypot(x[GAMMA], x[DELTA]); },
      [](const std::function<double(double)>& f) { return argmax(f, std::numbers::pi / 2, 1.5 * std::numbers::pi); }));
  // The pendulum's: (5.27) gives |w| the same |sin(omega t/2)|, but the exact |w| is largest near
  // omega t = 360 deg (327 deg at sqrt(kr)/omega = 0.1, 358 deg at 0.00625): its maximum is found
  // on a grid over the whole circulation, then refined.
  out.push_back(largest_at_180(
      "max-at-180-pendulum", ": the pendulum's", "omega t at the largest |w|",
      "|w| on a grid of 4096 over the circulation, then golden-section",
      [](const State4& x) { return std::hypot(x[ALPHA], x[BETA]); },
      [](const std::function<double(double)>& f) {
        constexpr int kGrid = 4096;
        const double h = 2 * std::numbers::pi / kGrid;
        int best = 1;
        double top = f(h);
        for (int i = 2; i <= kGrid; ++i)
          if (const double y = f(i * h); y > top) best = i, top = y;
        return argmax(f, (best - 1) * h, std::min(2 * std::numbers::pi, (best + 1) * h));
      }));
  // "The pendulum's largest deviation comes t = pi/(2q) after the manoeuvre, a quarter of the free
  // period" (before (5.34)): the exact free motion from the exact reversal state has beta = beta1
  // cos qt - (r/q) gamma1 sin qt, whose maximum is moved from qt = pi/2 by atan(beta1 q/(r gamma1)),
  // beta1 = O(eps) of its scale: order 1, on the scale pi/2 of the phase.
  {
    VerticalParams pf = p;
    pf.s = 0;
    out.push_back(ladder_claim(
        {.claim = "max-quarter-period",
         .source = roitenberg_1943({cite::eqs(5, 33, 34)}),
         .statement = "after a fast reversal the pendulum's largest deviation comes t = pi/(2q) later",
         .truth = truth + " to the reversal, then the free motion (3.4)-(3.5) at s = 0"},
        {.quantity = "q t at the largest |beta|",
         .interval = "half a free period after the reversal",
         .parameter = "sqrt(kr)/omega",
         .expected_order = 1.0,
         .rungs = eps,
         .rung = [&](double e) {
           const double w = omega_of(e);
           const State4 x1 = exact(w, std::numbers::pi / std::abs(w));
           auto beta = [&](double phase) { return std::abs(fixed_base_solution(pf, 0.0, 0.0, x1, phase / n)[BETA]); };
           // One maximum of |beta| in (0, pi) for small eps.
           const double at = argmax(beta, 0.1, std::numbers::pi - 0.1);
           return LadderRung{std::abs(at - std::numbers::pi / 2), std::numbers::pi / 2};
         }}));
  }
  // (5.33): the free motion (s = 0, omega = 0) from the exact state at the reversal, against
  // (5.33) over one free period, each of beta and gamma on its own scale (2 sqrt(kr) v/g and 2kv/g,
  // their amplitudes).  The reversal state's errors, O(eps) in beta (reversal-state-pendulum) and
  // O(eps^2) in gamma, both reach beta and gamma through the free motion's coupling
  // (gamma' = k beta): order 1 for both.
  VerticalParams p0 = p;
  p0.s = 0;
  const double q = n;
  for (const int comp : {BETA, GAMMA}) {
    const bool b = comp == BETA;
    out.push_back(
        ladder_claim({.claim = b ? "law-5.33-beta" : "law-5.33-gamma",
                      .source = roitenberg_1943({cite::eq(5, 33)}),
                      .statement = b ? "(5.33): beta = 2 (sqrt(kr) v/g) sin qt after a fast reversal"
                                     : "(5.33): gamma = -2 (kv/g) cos qt after a fast reversal",
                      .truth = truth + " to the reversal, then the free motion (3.4)-(3.5) at s = 0 from that state"},
                     {.quantity = b ? "beta" : "gamma",
                      .interval = "one free period after the reversal",
                      .parameter = "sqrt(kr)/omega",
                      .expected_order = 1.0,
                      .rungs = eps,
                      .rung = [&, b](double e) {
                        const double w = omega_of(e);
                        const State4 x1 = exact(w, std::numbers::pi / std::abs(w));
                        const double beta_amp = 2 * n * std::abs(vs) / g, gamma_amp = 2 * k * std::abs(vs) / g;
                        double err = 0;
                        for (int i = 0; i <= 512; ++i) {
                          const double t = 2 * std::numbers::pi / q * i / 512;
                          const State4 x = fixed_base_solution(p0, 0.0, 0.0, x1, t);
                          // (5.33) with the sign of v: beta = 2 sqrt(kr) v/g sin qt, gamma = -2 k v/g cos qt.
                          const double law = b ? 2 * n * vs / g * std::sin(q * t) : -2 * k * vs / g * std::cos(q * t);
                          err = std::max(err, std::abs(x[b ? BETA : GAMMA] - law));
                        }
                        return LadderRung{err, b ? beta_amp : gamma_amp};
                      }}));
  }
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
