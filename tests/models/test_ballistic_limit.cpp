// Roitenberg (7.20)-(7.38) at and near the aperiodic limit kr = s²/4 (q = 0).
//
// The limit, derived by hand (units of ν, k = r = ρ, s = 2ρ, so a = (ρ² − 1)/ρ, b = 2/ρ,
// 2ar + bs = 2(ρ² + 1)): λ, ε → π/2, D → 0, and (π − ε − λ) tg λ → (s/2)(2/s − 2b/(2ar + bs))
// = (ρ² − 1)/(ρ² + 1), so f2 → exp(−(ρ² − 1)/(ρ² + 1)), f1 = (1 + ρ²)/ρ and
//   B(limit) = ((1 + ρ²)/ρ) exp(−(ρ² − 1)/(ρ² + 1)),
// which tends to the paper's (9.5) ρ/e only as ρ → ∞ (relative gap ≈ 3/ρ²).
// The regression behind it: the calculator used (9.5) at the limit, a jump from B = 2.000 to
// 0.368 at s = 2ν, kr = ν².
#include "gyrobench/models/ballistic.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gyro::roitenberg;

namespace {

double B_limit(double rho) { return (1 + rho * rho) / rho * std::exp(-(rho * rho - 1) / (rho * rho + 1)); }

WorstCase at(double s, double kr) {
  const double root = std::sqrt(kr);
  return worst_case({s, root, root, 1.0, 1.0});
}

}  // namespace

// Exactly at the limit: the formulas' own q → 0 values, equal to the hand-derived closed form.
// Named points: ρ = 1 (kr = ν², f2 = 1, B = 2), ρ = 0.5 and 6 (the examples, 4.555 and
// 2.3946), ρ = 20 (far in the short-period range).
TEST(BallisticLimit, AtTheLimitEqualsTheHandDerivedLimit) {
  for (double rho : {0.5, 1.0, 2.0, 6.0, 20.0}) {
    const WorstCase w = at(2 * rho, rho * rho);
    EXPECT_EQ(w.q, 0.0) << rho;
    EXPECT_EQ(w.D, 0.0) << rho;
    EXPECT_NEAR(w.lambda, M_PI / 2, 1e-15) << rho;
    EXPECT_NEAR(w.eps, M_PI / 2, 1e-15) << rho;
    // A few roundings of exp and sqrt: 8 ulp of the value.
    EXPECT_NEAR(w.B, B_limit(rho), 8 * 2.2e-16 * B_limit(rho)) << rho;
    EXPECT_TRUE(std::isfinite(w.t1) && std::isfinite(w.C1)) << rho;
  }
  EXPECT_NEAR(at(2.0, 1.0).B, 2.0, 1e-15);
  EXPECT_NEAR(at(1.0, 0.25).B, 4.5553, 5e-5);   // the 4.555
  EXPECT_NEAR(at(12.0, 36.0).B, 2.3946, 5e-4);  // and 2.3946 just above the limit
}

// Continuous from above: B(kr = ρ²(1 + δ)) − B(limit) = O(q²) = O(δ) (the corrections of
// atan2(q, s/2)/q and of f1 are in q², D is exponentially small), so the gap must fall in
// proportion to δ; the bound 10 δ B is an O(1) coefficient with margin (measured: at most 1.01 δ B, at ρ = 0.5).
// δ = 1e-12 is the rounding band of the calculator; 1e-3 is well outside it.
TEST(BallisticLimit, ContinuousFromAbove) {
  for (double rho : {0.5, 1.0, 2.0, 6.0, 20.0}) {
    const double lim = B_limit(rho);
    for (double delta : {1e-3, 1e-6, 1e-9, 1e-12}) {
      const double B = at(2 * rho, rho * rho * (1 + delta)).B;
      EXPECT_LE(std::abs(B - lim), 10 * delta * lim + 1e-14 * lim) << "rho " << rho << " delta " << delta;
    }
  }
}

// Tiny s: 1 − D is taken as −expm1(−π tg λ), so B stays finite and accurate (1/(1 − D) ≈
// 2q/(π s)), where 1 − exp(...) would be 0 and B infinite.
TEST(BallisticLimit, SmallDampingStaysFinite) {
  const WorstCase w = at(1e-17, 2.0);
  ASSERT_TRUE(std::isfinite(w.B));
  const double q = std::sqrt(2.0);
  // B ≈ f1 f2 · 2q/(π s) to first order in s.
  EXPECT_NEAR(w.B, w.f1 * w.f2 * 2 * q / (M_PI * 1e-17), 1e-6 * w.B);
}

// Below the limit (over-damped, no reversals) the analysis does not apply: refused.
TEST(BallisticLimit, BeyondTheLimitIsRefused) {
  EXPECT_THROW(at(2.0, 1.0 - 1e-9), gyro::roitenberg::ClosedFormDomainError);
}
