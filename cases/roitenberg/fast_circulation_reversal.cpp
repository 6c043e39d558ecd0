// Roitenberg (1943) §5b, after the approximations: where in a circulation the deviations are
// largest ((5.27)'s "at omega t = 180 deg", for the gyros and for the pendulum) and the free motion
// after a fast reversal (5.33), measured against the exact solution of (2.12).
#include "fast_circulation.hpp"

#include "gyrobench/models/roitenberg_asymptotics.hpp"
#include "gyrobench/verify/claim_ladder.hpp"

#include <functional>

namespace gyro::rcases {

namespace {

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

}  // namespace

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

}  // namespace gyro::rcases
