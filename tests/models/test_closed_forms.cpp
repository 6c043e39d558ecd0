// The closed forms of Roitenberg §3–§5 checked against each other and against the model:
// the paper's formula where it is printed verbatim, the general solution used as reference,
// and the algebraic claims (5.15)–(5.18).  Random parameters (seeded) plus named edge cases.
#include "gyrobench/models/roitenberg_closed_forms.hpp"
#include "gyrobench/verify/random.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

using namespace gyro;
using namespace gyro::roitenberg;

namespace {

// Relative distance of two states, scaled by the larger magnitude.
double rel_diff(const State4& a, const State4& b) {
  double d = 0, m = 0;
  for (int i = 0; i < 4; ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    m = std::max({m, std::abs(a[i]), std::abs(b[i])});
  }
  return m > 0 ? d / m : d;
}

// Residual of (2.12) for a trajectory x(t): max |x' − f(x, t)| / max |x'|, x' by a 4th-order
// central difference (error ~ h^4 |x^(5)| ≈ 1e-12 relative at h = 1e-2 s for rates ~0.05/s).
template <class F>
double residual(const PrecessionModel& model, F x, double t) {
  const double h = 1e-2;
  const State4 xm2 = x(t - 2 * h), xm1 = x(t - h), xp1 = x(t + h), xp2 = x(t + 2 * h);
  State4 f;
  model.rhs(x(t), f, t);
  double d = 0, m = 0;
  for (int i = 0; i < 4; ++i) {
    const double dx = (xm2[i] - 8 * xm1[i] + 8 * xp1[i] - xp2[i]) / (12 * h);
    d = std::max(d, std::abs(dx - f[i]));
    m = std::max(m, std::abs(dx));
  }
  return d / m;
}

VerticalParams random_params(std::mt19937& rng, bool earth) {
  PortableUniform u(0.005, 0.05);
  VerticalParams p;
  p.k = u(rng);
  p.r = u(rng);
  p.s = 0.5 * u(rng);
  if (!earth) {
    p.U = 0;
    p.R = INFINITY;
  }
  return p;
}

}  // namespace

// (5.5) as printed equals the general acceleration solution started from rest: the reading
// β = γ = 0 of (5.4) is the one that makes (5.5) true.
TEST(ClosedForms, AccelerationFromRestMatches55) {
  std::mt19937 rng(55);
  for (int trial = 0; trial < 20; ++trial) {
    VerticalParams p = random_params(rng, false);
    if (damping_regime(p.s, p.k * p.r) != Damping::under) continue;
    const double j = 0.1 * (trial + 1) / 20.0;
    for (double t : {0.0, 13.0, 170.0, 900.0}) {
      const auto bg = acceleration_from_rest(p.s, p.k, p.r, j, p.g, t);
      const State4 x = acceleration_solution(p, j, State4{}, t);
      // Both are a few flops of the same exponentials: agreement to rounding, relative to j/g.
      EXPECT_NEAR(bg[0], x[BETA], 1e-14 * j / p.g);
      EXPECT_NEAR(bg[1], x[GAMMA], 1e-14 * j / p.g);
      EXPECT_EQ(x[ALPHA], 0.0);
      EXPECT_EQ(x[DELTA], 0.0);
    }
  }
}

// (5.20), the circulation response from rest for s = 0, against the general solution.
TEST(ClosedForms, CirculationFromRestMatches520) {
  std::mt19937 rng(520);
  for (int trial = 0; trial < 20; ++trial) {
    VerticalParams p = random_params(rng, false);
    p.s = 0;
    const double w = (trial % 2 ? 1 : -1) * 0.01 * (1 + trial);  // both turning directions
    if (std::abs(w * w - p.k * p.r) < 1e-3 * p.k * p.r) continue;
    // Scale: the steady deviation of (5.36), the size of the motion.
    const State4 xp = circulation_particular(0.0, p.k, p.r, 10.0, w, p.g);
    const double scale = std::max({std::abs(xp[0]), std::abs(xp[2]), 1e-300});
    for (double t : {0.0, 7.0, 333.0, 1200.0}) {
      const State4 a = circulation_from_rest_s0(p.k, p.r, 10.0, w, p.g, t);
      const State4 b = circulation_solution(p, 10.0, w, State4{}, t);
      // Sums of O(1/(√kr − ω)) terms: cancellation near resonance costs digits, so 1e-11.
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], 1e-11 * scale) << "trial " << trial << " t " << t;
    }
  }
}

// (5.37) is the value of (5.36) at ω² = kr, s ≠ 0.
TEST(ClosedForms, ResonanceIsLimitOf536) {
  std::mt19937 rng(537);
  for (int trial = 0; trial < 20; ++trial) {
    VerticalParams p = random_params(rng, false);
    const double w = (trial % 2 ? 1 : -1) * std::sqrt(p.k * p.r);
    EXPECT_LT(
        rel_diff(circulation_particular(p.s, p.k, p.r, 10, w, p.g), circulation_resonance(p.s, p.k, p.r, 10, w, p.g)),
        1e-14);
  }
}

// (5.15) is the characteristic polynomial of (5.14): its roots are the eigenvalues of A(ω).
TEST(ClosedForms, CharacteristicPolynomialHasTheEigenvalues) {
  std::mt19937 rng(515);
  for (int trial = 0; trial < 30; ++trial) {
    VerticalParams p = random_params(rng, false);
    const double w = 0.005 * trial;
    const auto a = characteristic_polynomial(p.s, p.k * p.r, w);
    Eigen::EigenSolver<Eigen::Matrix4d> es(system_matrix(p, w));
    for (int i = 0; i < 4; ++i) {
      const std::complex<double> lam = es.eigenvalues()[i];
      const std::complex<double> val = (((a[0] * lam + a[1]) * lam + a[2]) * lam + a[3]) * lam + a[4];
      // |P(λ)| against the size of its terms: rounding of a degree-4 evaluation.
      const double size =
          a[4] + std::abs(lam) * (a[3] + std::abs(lam) * (a[2] + std::abs(lam) * (a[1] + std::abs(lam))));
      EXPECT_LT(std::abs(val), 1e-12 * size);
      EXPECT_LT(lam.real(), 0.0) << "(5.18): stable for s > 0";
    }
  }
}

// (5.17) evaluated on (5.15) equals 4s²kr(4ω² + s²); (5.18) prints kr(4ω² + s²) > 0.
TEST(ClosedForms, HurwitzExpressionClosedForm) {
  std::mt19937 rng(518);
  for (int trial = 0; trial < 30; ++trial) {
    VerticalParams p = random_params(rng, false);
    const double w = 0.007 * trial;
    const double h = hurwitz_expression(characteristic_polynomial(p.s, p.k * p.r, w));
    const double c = hurwitz_closed_form(p.s, p.k * p.r, w);
    EXPECT_NEAR(h, c, 1e-10 * c);  // cancellation among terms ~ (kr+ω²)³: 1e-10 is ample
  }
  // Edge: s = 0 gives exactly 0 — marginal stability, which (5.18) "for any parameters" misses.
  EXPECT_EQ(hurwitz_expression(characteristic_polynomial(0.0, 4e-4, 0.05)), 0.0);
}

// (4.3) with the corrected coefficient solves (4.1); as printed it does not.
TEST(ClosedForms, RollingParticularCorrectedNotPrinted) {
  VerticalParams p;  // the §4 example: k = r = 0.02, s = 0.01
  p.U = 0;
  const double m = 2 * std::numbers::pi / 10, amp = 0.123;
  ManoeuvreSegment seg;
  seg.roll_freq = m;
  seg.roll_amp = amp;
  SegmentManoeuvre man(0, 0, 0, {seg});
  PrecessionModel model(p, [&](double t) { return man.at(t); });
  auto corrected = [&](double t) {
    const auto ad = rolling_particular(p.s, p.k, p.r, m, amp, t);
    return State4{ad[0], 0, 0, ad[1]};
  };
  auto printed = [&](double t) {
    const auto ad = rolling_particular_as_printed(p.s, p.k, p.r, m, amp, t);
    return State4{ad[0], 0, 0, ad[1]};
  };
  for (double t : {1.0, 2.5, 7.0}) {
    EXPECT_LT(residual(model, corrected, t), 1e-9);  // the difference formula's error
    EXPECT_GT(residual(model, printed, t), 1e-2);    // the misprint is an O(1) error
  }
}

// The general fixed-base solution solves (2.12) in all three damping regimes.
TEST(ClosedForms, FixedBaseSolvesTheModelInEveryRegime) {
  for (double s : {0.01, 0.04 /* critical: s² = 4kr */, 0.1 /* over-damped */}) {
    VerticalParams p;
    p.s = s;
    p.phi = 0.7;
    const State4 x0{1e-3, -5e-4, 2e-4, 1e-4};
    SegmentManoeuvre man(0, 0, 0.5, {ManoeuvreSegment{}});
    PrecessionModel model(p, [&](double t) { return man.at(t); });
    auto x = [&](double t) { return fixed_base_solution(p, 0.5, 0, x0, t); };
    EXPECT_LT(rel_diff(x(0), x0), 4e-15);  // rounding of eq + (x0 − eq): a few ulps
    for (double t : {3.0, 50.0, 400.0}) EXPECT_LT(residual(model, x, t), 1e-9) << "s = " << s;
  }
}

// Edge: across critical damping the solution is continuous (no 0/0 in sin(qt)/q), and the
// over-damped form does not overflow at long times (cosh(q~t) would, near t = 1e5 s).
TEST(ClosedForms, DampedPairContinuousAndOverflowFree) {
  const double k = 0.02, r = 0.02, sc = 2 * std::sqrt(k * r);
  const auto c = damped_pair<double>(1.0, 0.5, sc, k, r, 100.0);
  for (double eps : {1e-6, 1e-9}) {
    const auto u = damped_pair<double>(1.0, 0.5, sc * (1 - eps), k, r, 100.0);
    const auto o = damped_pair<double>(1.0, 0.5, sc * (1 + eps), k, r, 100.0);
    EXPECT_NEAR(u[0], c[0], 1e3 * eps);
    EXPECT_NEAR(o[0], c[0], 1e3 * eps);
  }
  const auto far = damped_pair<double>(1.0, 0.5, 2.0, k, r, 1e5);
  EXPECT_TRUE(std::isfinite(far[0]) && std::isfinite(far[1]));
  EXPECT_GT(far[0], 0.0);  // the slow mode e^{-(s/2 - q~)t} = e^{-0.02} survives
}

// Refusals: formulas outside their assumptions throw, never return NaN.
TEST(ClosedForms, RefusesOutsideAssumptions) {
  EXPECT_THROW(q_of(0.1, 1e-4), ClosedFormDomainError);
  EXPECT_THROW(acceleration_from_rest(0.1, 0.01, 0.01, 0.1, 9.81, 1.0), ClosedFormDomainError);
  EXPECT_THROW(circulation_from_rest_s0(0.02, 0.02, 10, 0.02, 9.81, 1.0), ClosedFormDomainError);
  EXPECT_THROW(circulation_particular(0.0, 0.02, 0.02, 10, 0.02, 9.81), ClosedFormDomainError);
  EXPECT_THROW(circulation_resonance(0.0, 0.02, 0.02, 10, 0.02, 9.81), ClosedFormDomainError);
}
