// The closed-form step of two complex equations (solvers/closed_form_step.hpp)
// against the Van Loan exponential of the same segment, exp([[A h, G h], [0, F h]]) by Eigen's
// scaled Padé (the general path's kernel), on random segments and named edge cases.
//
// Precision: each block (Φ, Γ, Ψ) agrees within 64 eps · max(1, ||M h||_1) of its largest
// entry.  Both sides are scaling-and-squaring methods whose rounding grows with the number of
// squarings, about log2 ||M h||, and whose relative error is a modest multiple of eps at
// ||M h|| <= 1: 64 eps covers both at the segment norms used here (up to about 60), and a wrong
// coefficient anywhere (a sign, a factor 1/2, a missing φ2) is off by O(1).
#include "gyrobench/models/manoeuvre.hpp"
#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"
#include "solvers/closed_form_step.hpp"

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace gyro;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The largest |difference| of the closed form's blocks from Van Loan's, each over its block's
// largest entry, and ||M h||_1.
struct Agreement {
  double phi = 0, gamma = 0, psi = 0, norm = 0;
};

Agreement compare(const LtiSegment<4>& s, double h) {
  ClosedFormSegment c;
  EXPECT_TRUE(closed_form(s, c));
  Eigen::Matrix4d Phi;
  ClosedFormGamma Gamma;
  ClosedFormPsi Psi;
  PhiCache cache;
  closed_form_step(c, h, Phi, Gamma, Psi, cache);
  const Eigen::Index p = s.z0.size();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(4 + p, 4 + p);
  M.topLeftCorner(4, 4) = s.A * h;
  M.topRightCorner(4, p) = s.G * h;
  M.bottomRightCorner(p, p) = s.F * h;
  const Eigen::MatrixXd E = M.exp();
  auto rel = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    const double scale = std::max(b.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
    return (a - b).cwiseAbs().maxCoeff() / scale;
  };
  Agreement r;
  r.phi = rel(Phi, E.topLeftCorner(4, 4));
  r.gamma = rel(Gamma, E.topRightCorner(4, p));
  r.psi = rel(Psi, E.bottomRightCorner(p, p));
  r.norm = M.cwiseAbs().colwise().sum().maxCoeff();
  return r;
}

void expect_agree(const LtiSegment<4>& s, double h, const char* why) {
  const Agreement a = compare(s, h);
  const double tol = 64 * kEps * std::max(1.0, a.norm);
  EXPECT_LE(a.phi, tol) << why << ", h = " << h;
  EXPECT_LE(a.gamma, tol) << why << ", h = " << h;
  EXPECT_LE(a.psi, tol) << why << ", h = " << h;
}

// A realified complex 2 x 2 matrix.
Eigen::Matrix4d realify(const Eigen::Matrix2cd& C) {
  Eigen::Matrix4d A;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      A(2 * a, 2 * b) = C(a, b).real();
      A(2 * a, 2 * b + 1) = -C(a, b).imag();
      A(2 * a + 1, 2 * b) = C(a, b).imag();
      A(2 * a + 1, 2 * b + 1) = C(a, b).real();
    }
  return A;
}

// Generators 1, τ, cos W1 τ, sin W1 τ, cos W2 τ, sin W2 τ (the vertical's, rolling included).
LtiSegment<4> segment(const Eigen::Matrix4d& A, const Eigen::Matrix<double, 4, 6>& G, double W1, double W2) {
  LtiSegment<4> s;
  s.t_begin = 0;
  s.t_end = 1;
  s.A = A;
  s.G = G;
  s.F.setZero(6, 6);
  s.F(1, 0) = 1;
  s.F(2, 3) = -W1;
  s.F(3, 2) = W1;
  s.F(4, 5) = -W2;
  s.F(5, 4) = W2;
  s.z0.setZero(6);
  s.z0 << 1, 0, 1, 0, 1, 0;
  s.scale_group = {0, 1, 2, 2, 3, 3};
  // Stated as the vertical's model states it: the pairing of its entries, the generators' kinds.
  ComplexLtiSegment c = paired(s);
  set_ramp(c, 1, 0, 1.0);
  set_rotation(c, 2, 3, W1);
  set_rotation(c, 4, 5, W2);
  s.complex = c;
  return s;
}

}  // namespace

TEST(ClosedFormStep, AgreesWithVanLoanOnRandomSegments) {
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> u(-1, 1), lg(-3, 1.5);
  double worst = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    // Entries over a few decades, as the models' rates (1e-3 to 1 1/s) and the inputs' sizes.
    const double scale = std::pow(10.0, lg(rng));
    Eigen::Matrix2cd C;
    for (int i = 0; i < 4; ++i) C(i / 2, i % 2) = std::complex<double>(u(rng), u(rng)) * scale;
    C(1, 1) -= std::abs(u(rng)) * scale;  // damped, as the instruments are
    Eigen::Matrix<double, 4, 6> G;
    for (int i = 0; i < 24; ++i) G(i / 6, i % 6) = u(rng) * std::pow(10.0, lg(rng));
    const double W1 = u(rng) * scale * 2, W2 = u(rng) * 3;
    const double h = std::pow(10.0, 3 * u(rng));
    const LtiSegment<4> s = segment(realify(C), G, W1, W2);
    const Agreement a = compare(s, h);
    if (a.norm > 60) continue;  // beyond the norms the bound is stated for
    const double tol = 64 * kEps * std::max(1.0, a.norm);
    ASSERT_LE(a.phi, tol) << "trial " << trial << ", ||M h|| = " << a.norm;
    ASSERT_LE(a.gamma, tol) << "trial " << trial << ", ||M h|| = " << a.norm;
    ASSERT_LE(a.psi, tol) << "trial " << trial << ", ||M h|| = " << a.norm;
    worst = std::max({worst, a.phi / (kEps * std::max(1.0, a.norm)), a.gamma / (kEps * std::max(1.0, a.norm))});
  }
  RecordProperty("worst_in_eps_times_norm", std::to_string(worst));
  std::cout << "worst difference: " << worst << " eps max(1, ||M h||)\n";
}

TEST(ClosedFormStep, NamedEdgeCases) {
  Eigen::Matrix<double, 4, 6> G;
  G.setOnes();
  G.col(1) *= -0.3;
  roitenberg::VerticalParams p;
  p.k = 0.02;
  p.r = 0.02;
  // The aperiodic limit s² = 4kr: C's eigenvalues coincide and C is not diagonalisable; a method
  // through eigenvectors or divided differences would divide by zero here.
  p.s = 2 * std::sqrt(p.k * p.r);
  expect_agree(segment(roitenberg::system_matrix(p, 0.05), G, 0.05, 0.7), 5.0, "aperiodic limit");
  // Near it (eigenvalues 1e-9 apart): the divided differences would lose half the digits.
  p.s = 2 * std::sqrt(p.k * p.r) * (1 + 1e-15);
  expect_agree(segment(roitenberg::system_matrix(p, 0.05), G, 0.05, 0.7), 5.0, "next to the aperiodic limit");
  p.s = 0.01;
  // A step far shorter than every period (a 1 Hz log's 1 s against minutes): the series alone.
  expect_agree(segment(roitenberg::system_matrix(p, 0.05), G, 0.05, 0.7), 1e-6, "short step");
  // A long step (strong damping over it, ten doublings): the squaring phase.
  expect_agree(segment(roitenberg::system_matrix(p, 0.01), G, 0.01, 0.0), 2000.0, "long step");
  // A rotation at C's own frequency (resonance: C − iW singular, φ1 of it still finite).
  expect_agree(segment(roitenberg::system_matrix(p, 0.0), G, std::sqrt(p.k * p.r), 0.7), 300.0, "resonance");
  // h = 0: the identity, and no input.
  ClosedFormSegment c;
  ASSERT_TRUE(closed_form(segment(roitenberg::system_matrix(p, 0.05), G, 0.05, 0.7), c));
  Eigen::Matrix4d Phi;
  ClosedFormGamma Gamma;
  ClosedFormPsi Psi;
  PhiCache cache;
  closed_form_step(c, 0.0, Phi, Gamma, Psi, cache);
  EXPECT_EQ(Phi, Eigen::Matrix4d::Identity());
  EXPECT_TRUE(Gamma.isZero(0.0));
  EXPECT_EQ(Psi, ClosedFormPsi::Identity(6, 6));
}

TEST(ClosedFormStep, TakesOnlyAStatedForm) {
  roitenberg::VerticalParams p;
  Eigen::Matrix<double, 4, 6> G;
  G.setOnes();
  ClosedFormSegment c;
  const LtiSegment<4> s = segment(roitenberg::system_matrix(p, 0.03), G, 0.03, 0.5);
  EXPECT_TRUE(closed_form(s, c));
  EXPECT_FALSE(c.constant_inputs);
  // The typed form realifies to the very segment it was paired from: A, G, F, z0 and the groups.
  const LtiSegment<4> back = realified(*s.complex);
  EXPECT_EQ(back.A, s.A);
  EXPECT_EQ(back.G, s.G);
  EXPECT_EQ(back.F, s.F);
  EXPECT_EQ(back.z0, s.z0);
  EXPECT_EQ(back.scale_group, s.scale_group);
  // The same real matrices without the model's word: the general path, whatever they look like.
  LtiSegment<4> unstated = s;
  unstated.complex.reset();
  EXPECT_FALSE(closed_form(unstated, c));
  // A complex form whose generator count disagrees with the real segment's: refused, not read.
  LtiSegment<4> inconsistent = s;
  inconsistent.complex->p = 5;
  EXPECT_FALSE(closed_form(inconsistent, c));
  // A partner out of range cannot be realified.
  ComplexLtiSegment bad = *s.complex;
  bad.gen[1].partner = 7;
  EXPECT_THROW((void)realified(bad), std::invalid_argument);
  // Constants alone: Ψ = I.
  LtiSegment<4> constant = s;
  constant.F.setZero();
  for (auto& g : constant.complex->gen) g.kind = ComplexLtiSegment::Kind::constant;
  ASSERT_TRUE(closed_form(constant, c));
  EXPECT_TRUE(c.constant_inputs);
}

// The whole solve: a turning, accelerating, rolling-free recorded track through expm's closed
// form, against the same problem with its state stored as (α, γ, β, δ), which is no longer two
// complex equations in the pairing (x0 + i x1, x2 + i x3), has no complex form and so goes the general path
// (balanced Van Loan exponential).  Both are exact to rounding; over 300 s of 1 s segments the
// roundings of 300 steps add up, so the bound is 300 · 64 eps of the state's scale.
TEST(ClosedFormStep, SolveAgreesWithTheGeneralPath) {
  roitenberg::VerticalParams p;
  p.phi = 60 * constants::deg;
  std::vector<double> t, v, c;
  for (int i = 0; i <= 300; ++i) {
    t.push_back(i);
    v.push_back(8 + std::sin(i / 40.0));
    c.push_back((45 + 20 * std::sin(2 * std::numbers::pi * i / 97.0)) * constants::deg);
  }
  const roitenberg::State4 x0{1e-3, -2e-3, 5e-4, 1e-4};
  const Problem<4> fast = roitenberg::make_problem(p, track_manoeuvre(t, v, c), x0, uniform_times(0, 300, 450));
  Eigen::PermutationMatrix<4> P;
  P.indices() << 0, 2, 1, 3;
  Problem<4> general = fast;
  const PiecewiseLti<4> lti = *fast.lti;
  general.lti->count = lti.size();
  general.lti->segment = [lti, P](std::size_t i) {
    LtiSegment<4> s = lti.at(i);
    s.A = P * s.A * P.transpose();
    s.G = P * s.G;
    s.complex.reset();  // in the order (α, γ, β, δ) it is no longer two complex equations
    return s;
  };
  auto permute = [&](const State<4>& x) {
    const Eigen::Vector4d y = P * Eigen::Vector4d(x[0], x[1], x[2], x[3]);
    return State<4>{y[0], y[1], y[2], y[3]};
  };
  general.x0 = permute(fast.x0);
  for (auto& j : general.jumps) j.delta = permute(j.delta);
  ClosedFormSegment cf;
  ASSERT_TRUE(closed_form(fast.lti->at(0), cf));
  ASSERT_FALSE(closed_form(general.lti->at(0), cf));
  const SolveResult<4> a = solve<4>(get_solver("expm"), fast, SolverOptions{});
  const SolveResult<4> b = solve<4>(get_solver("expm"), general, SolverOptions{});
  ASSERT_EQ(a.status, SolveStatus::ok) << a.message;
  ASSERT_EQ(b.status, SolveStatus::ok) << b.message;
  ASSERT_EQ(a.states.size(), b.states.size());
  EXPECT_EQ(a.counters.matrix_exponentials, b.counters.matrix_exponentials);
  double scale = 0, diff = 0;
  for (std::size_t k = 0; k < a.states.size(); ++k) {
    const State<4> y = permute(a.states[k]);
    for (int i = 0; i < 4; ++i) {
      scale = std::max(scale, std::abs(y[i]));
      diff = std::max(diff, std::abs(y[i] - b.states[k][i]));
    }
  }
  EXPECT_LE(diff, 300 * 64 * kEps * scale);
  std::cout << "closed form against the general path: " << diff / (kEps * scale) << " eps of the state's scale\n";
}
