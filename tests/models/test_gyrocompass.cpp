// The pendulous gyrocompass (models/gyrocompass.hpp): its equilibrium is the model's fixed point,
// its closed form returns to the start after one free period and keeps the invariant
// U cos(phi) alpha^2 + K (beta - beta*)^2, and Schuler's tuning gives the period 2 pi sqrt(R1/g).
#include "gyrobench/models/gyrocompass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gc = gyro::gyrocompass;

TEST(Gyrocompass, EquilibriumPeriodAndInvariant) {
  const double U = 7.292115e-5, g = 9.81, R1 = 6.39e6;
  for (double phi : {0.2, 0.8, 1.3}) {  // 11, 46, 74 deg: the tuning depends on cos(phi)
    const gc::Params p{.U = U, .phi = phi, .lP_over_H = gc::schuler_pendulosity(U, phi, g, R1)};
    const auto pr = gc::problem(p, {0, 0}, {0.0, 1.0});
    gyro::State<2> f;
    pr.rhs(gc::equilibrium(p), f, 0);
    EXPECT_LT(std::hypot(f[0], f[1]), 1e-20);  // U sin(phi) - K beta*: one rounding of ~1e-4 terms
    const double T = 2 * std::numbers::pi / gc::frequency(p);
    EXPECT_NEAR(T / (2 * std::numbers::pi * std::sqrt(R1 / g)), 1.0, 1e-14);
    const gyro::State<2> x0{1e-3, 2e-4};
    const auto back = gc::solution(p, x0, T);
    EXPECT_NEAR(back[0], x0[0], 1e-15);
    EXPECT_NEAR(back[1], x0[1], 1e-15);
    const double K = p.lP_over_H + U * std::cos(phi), bs = gc::equilibrium(p)[1];
    auto inv = [&](const gyro::State<2>& x) { return U * std::cos(phi) * x[0] * x[0] + K * (x[1] - bs) * (x[1] - bs); };
    const auto mid = gc::solution(p, x0, 0.37 * T);
    EXPECT_NEAR(inv(mid) / inv(x0), 1.0, 1e-12);
  }
}
