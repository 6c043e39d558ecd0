// The multibody model of the four-gyro vertical (models/four_gyro_multibody.hpp) checked on what
// holds for any rigid bodies, independently of Roitenberg's equations:
//   - Jacobi's integral T2 + V is conserved on a fixed support without correction, at large
//     angles (0.3 rad: the kinematics exact, not linearised), the energy computed from the bodies
//     directly, not from Kane's equations;
//   - on a support that neither turns nor accelerates, the linearised equations hold exactly the
//     gyroscopic coupling 2H, the pendulosity lP and the springs, and nothing else (no frame rate,
//     so none of the inertia-times-rate terms the paper drops);
//   - the mass matrix at the zero state is diag(B, A, C2, C1) of the parts (coefficients()).
#include "gyrobench/models/four_gyro_multibody.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mb = gyro::multibody;

namespace {

mb::Instrument instrument() {
  mb::Instrument m;
  m.H = 1;
  m.pendulum_inertia = {0.7, 0.5, 0.75};  // unequal: a swap of axes shows
  m.unit_inertia = {0.2, 0.15, 0.5};
  m.pendulum_cg_depth = 0.04 / (m.pendulum_mass * 9.81);
  m.R1 = 0.04;
  m.R2 = 0.05;  // unequal springs: a swap of gamma and delta shows
  return m;
}

mb::Coordinates add(const mb::Coordinates& a, const mb::Coordinates& b, double h) {
  return {a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2], a[3] + h * b[3]};
}

}  // namespace

TEST(FourGyroMultibody, JacobiIntegralConservedAtLargeAngles) {
  const mb::Instrument m = instrument();
  const mb::Support still{.U = 0, .phi = 0, .psi0 = 0, .v0 = 0, .v_dot = 0, .omega = 0, .R = 6.37e6, .g = 9.81};
  mb::Coordinates q{0.3, -0.2, 0.25, -0.15}, qd{0.05, 0.02, -0.1, 0.08};
  const double E0 = mb::jacobi_integral(m, still, q, qd, 0);
  // RK4 at h = 2e-3 s over 20 s: the nutation (~2H/sqrt(A C) ~ 3 1/s) has h omega ~ 6e-3, and
  // RK4's local error ~ (h omega)^5/120 ~ 7e-14 a step, 7e-10 over the 1e4 steps: 1e-8 allows
  // 15 times that (measured 4e-14).
  const double h = 2e-3;
  double worst = 0;
  for (int n = 0; n < 10000; ++n) {
    auto f = [&](const mb::Coordinates& x, const mb::Coordinates& v) { return mb::accelerations(m, still, x, v, 0); };
    const auto a1 = f(q, qd);
    const auto q2 = add(q, qd, h / 2), v2 = add(qd, a1, h / 2);
    const auto a2 = f(q2, v2);
    const auto q3 = add(q, v2, h / 2), v3 = add(qd, a2, h / 2);
    const auto a3 = f(q3, v3);
    const auto q4 = add(q, v3, h), v4 = add(qd, a3, h);
    const auto a4 = f(q4, v4);
    for (int i = 0; i < 4; ++i) {
      q[i] += h / 6 * (qd[i] + 2 * v2[i] + 2 * v3[i] + v4[i]);
      qd[i] += h / 6 * (a1[i] + 2 * a2[i] + 2 * a3[i] + a4[i]);
    }
    worst = std::max(worst, std::abs(mb::jacobi_integral(m, still, q, qd, 0) - E0));
  }
  EXPECT_LT(worst / std::abs(E0), 1e-8);
  // The motion is not trivial: the gyros turned (a frozen state conserves anything).
  EXPECT_GT(std::abs(q[2] - 0.25) + std::abs(q[3] + 0.15), 1e-2);
}

// Edge case: with the correction on (S > 0) the integral must drift: the test can fail.
TEST(FourGyroMultibody, CorrectionDoesWork) {
  mb::Instrument m = instrument();
  m.S = 0.02;
  const mb::Support still{.U = 0, .phi = 0, .psi0 = 0, .v0 = 0, .v_dot = 0, .omega = 0, .R = 6.37e6, .g = 9.81};
  mb::Coordinates q{0.3, -0.2, 0.25, -0.15}, qd{0.05, 0.02, -0.1, 0.08};
  const double E0 = mb::jacobi_integral(m, still, q, qd, 0);
  const double h = 2e-3;
  for (int n = 0; n < 2000; ++n) {  // Euler is enough to see a drift of the correction's size
    const auto a = mb::accelerations(m, still, q, qd, 0);
    q = add(q, qd, h);
    qd = add(qd, a, h);
  }
  EXPECT_GT(std::abs(mb::jacobi_integral(m, still, q, qd, 0) - E0) / std::abs(E0), 1e-4);
}

TEST(FourGyroMultibody, StillSupportLinearisationIsTheGyroscopicSystem) {
  const mb::Instrument m = instrument();
  const mb::Support still{.U = 0, .phi = 0, .psi0 = 0, .v0 = 0, .v_dot = 0, .omega = 0, .R = 6.37e6, .g = 9.81};
  const mb::Linearization L = mb::linearize(m, still, 0);
  const mb::Coefficients c = mb::coefficients(m, still.g);
  const double H2 = 2 * m.H;
  Eigen::Matrix4d D = Eigen::Matrix4d::Zero(), K = Eigen::Matrix4d::Zero();
  D(0, 3) = H2;  // alpha: 2H delta'
  D(1, 2) = -H2;
  D(2, 1) = H2;
  D(3, 0) = -H2;
  K.diagonal() << c.lP, c.lP, m.R2, m.R1;
  // Central differences at 1e-5 of equations whose cubic terms are ~H: 1e-9 absolute.
  EXPECT_LT((L.D - D).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((L.K - K).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(L.f.cwiseAbs().maxCoeff(), 1e-15);
  Eigen::Vector4d diag;
  diag << c.B, c.A, c.C2, c.C1;
  // The mass matrix is exact (affine in q''): rounding of sums of ~1.
  EXPECT_LT((Eigen::Matrix4d(L.M) - Eigen::Matrix4d(diag.asDiagonal())).cwiseAbs().maxCoeff(), 1e-14);
}
