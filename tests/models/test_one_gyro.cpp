// The one-gyro gyropendulum's worst case (models/one_gyro_pendulum.hpp) against the Duhamel sum of
// the ballistic deviation over explicit manoeuvres, which uses none of the closed-form integral:
//   W(T) = i c sum_j ΔV_j e^{-z (T - t_j)},  c = z + 1/z  (units of nu; v_m = 1),
// for a ship on one line at full speed whose reversals are the jumps ΔV_j = ±2.
//   - the manoeuvre that turns back whenever the element of W along a direction phi changes sign
//     reaches F (the maximum over phi): the formula is attained;
//   - random manoeuvres (reversals at random times) never exceed it: the formula is a bound.
// Named cases: the aperiodic gyro (k = 0, Roitenberg's (9.7): F = 2 (1 + s^2)/s) and Bulgakov's
// s = 0.866 at two k.
#include "gyrobench/models/one_gyro_pendulum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

namespace og = gyro::one_gyro;
using cplx = std::complex<double>;

namespace {

// |W(T)| / |c| for the speed history u(T - sigma) = sign(g(sigma)) with reversals where g
// changes sign, from sigma = 0 back to sigma_max (before it the ship ran at u(T - sigma_max)).
template <class Sign>
double duhamel(cplx z, Sign sign, double sigma_max, int n) {
  // Going back from T: a reversal at T − σ is a jump of V by (u after − u before) = (prev − u);
  // the ship started from rest at T − sigma_max (its jump to full speed: u there).
  cplx sum = 0;
  double prev = sign(0.0);
  for (int i = 1; i <= n; ++i) {
    const double sigma = sigma_max * i / n, u = sign(sigma);
    if (u != prev) sum += (prev - u) * std::exp(-z * sigma);
    prev = u;
  }
  return std::abs(sum + prev * std::exp(-z * sigma_max));
}

}  // namespace

TEST(OneGyro, WorstManoeuvreReachesTheFactorAndNoneExceedsIt) {
  for (const auto& [s, k] : {std::pair{0.866, 1.118}, std::pair{0.866, 0.9528}, std::pair{1.5, 0.4}}) {
    const cplx z(s, k), c = z + 1.0 / z;
    const double F = og::worst_case_factor(s, k);
    // The best direction by a fine grid, each with its bang-bang manoeuvre.
    double reached = 0;
    for (int j = 0; j < 120; ++j) {
      const double phi = std::numbers::pi * j / 120;
      auto sign = [&](double sigma) {
        if (sigma == 0) return std::cos(phi) >= 0 ? 1.0 : -1.0;
        return (std::exp(cplx(0, -phi)) * z * std::exp(-z * sigma)).real() <= 0 ? 1.0 : -1.0;
      };
      reached = std::max(reached, std::abs(c) * duhamel(z, sign, 40 / s, 100000));
    }
    // Below F by the grid over phi ((pi/120)^2/2 = 3.4e-4 at most) and by the reversals placed on
    // a grid of h = 4e-4/s (each moves its term by up to |z| h/2 ~ 3e-4, decaying): measured 4e-4.
    EXPECT_NEAR(reached / F, 1.0, 2e-3) << "s " << s << " k " << k;
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int trial = 0; trial < 100; ++trial) {
      std::vector<double> flips;
      for (double t = 0; t < 40 / s; t += 3 * u(gen) / std::abs(z)) flips.push_back(t);
      auto sign = [&](double sigma) {
        const auto n = std::upper_bound(flips.begin(), flips.end(), sigma) - flips.begin();
        return n % 2 ? 1.0 : -1.0;
      };
      EXPECT_LE(std::abs(c) * duhamel(z, sign, 40 / s, 20000), F * (1 + 1e-9)) << "trial " << trial;
    }
  }
}

// (9.7), the aperiodic gyro: F = 2 (1 + s^2)/s; and Bulgakov's threshold 2.058 above which it is
// the best (the model's: where F's curvature in k at k = 0 changes sign).
TEST(OneGyro, AperiodicLimitAndThreshold) {
  for (double s : {0.3, 1.0, 2.5}) EXPECT_NEAR(og::worst_case_factor(s, 0), 2 * (1 + s * s) / s, 1e-13);
  const double sc = og::aperiodic_threshold();
  EXPECT_NEAR(sc, 2.058, 5e-4);  // Bulgakov's number, to its printed digits
  EXPECT_EQ(og::best_k(sc + 0.01), 0.0);
  EXPECT_GT(og::best_k(sc - 0.05), 0.1);
}

// The rolling problem's closed form against its own right-hand side (a residual by central
// differences: h = 1e-3 s against rates up to m = 0.63: error (m h)^2/6 ~ 7e-8 of the rate).
TEST(OneGyro, RollingClosedFormSolvesTheModel) {
  const og::Rolling p{.s = 0.01, .k = 0.02, .m = 0.63, .amp = 0.123, .U = 7.3e-5, .phi = 0.7, .psi = 0.5};
  const gyro::State<2> x0{1e-3, -5e-4};
  const auto pr = og::rolling_problem(p, x0, {0.0, 100.0});
  const double h = 1e-3;
  for (double t : {0.0 + 2 * h, 7.3, 55.0, 99.0}) {
    const auto a = og::rolling_solution(p, x0, t - h), b = og::rolling_solution(p, x0, t + h);
    gyro::State<2> f;
    pr.rhs(og::rolling_solution(p, x0, t), f, t);
    const double scale = std::hypot(f[0], f[1]);
    EXPECT_LT(std::hypot((b[0] - a[0]) / (2 * h) - f[0], (b[1] - a[1]) / (2 * h) - f[1]) / scale, 1e-6) << t;
  }
  const auto s0 = og::rolling_solution(p, x0, 0.0);
  EXPECT_DOUBLE_EQ(s0[0], x0[0]);
  EXPECT_DOUBLE_EQ(s0[1], x0[1]);
}
