// Boost 1.74's rosenbrock4 coefficient d4 has the wrong sign (+0.0362 for Hairer's RODAS
// D4 = −0.0362).  On the non-autonomous scalar problem y' = cos t, y(0) = 0 (y = sin t) —
// where ∂f/∂t ≠ 0, so the d_i matter — the fixed-step order of the stock coefficients drops,
// and the corrected ones give the method's order 4.  This test fails if a Boost update fixes
// the stock coefficients (then solvers/rodas_coefficients.hpp can go) or if the fix breaks.
#include "solvers/rodas_coefficients.hpp"

#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>

#include <cmath>

namespace odeint = boost::numeric::odeint;
using Vec = boost::numeric::ublas::vector<double>;
using Mat = boost::numeric::ublas::matrix<double>;

namespace {

template <class Coefficients>
double error_at_2(double h) {
  odeint::rosenbrock4<double, Coefficients> stepper;
  auto sys = std::make_pair([](const Vec&, Vec& dx, double t) { dx[0] = std::cos(t); },
                            [](const Vec&, Mat& J, double t, Vec& dfdt) {
                              J(0, 0) = 0;
                              dfdt[0] = -std::sin(t);
                            });
  Vec x(1);
  x[0] = 0;
  const int n = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i < n; ++i) stepper.do_step(sys, x, i * h, h);
  return std::abs(x[0] - std::sin(2.0));
}

template <class Coefficients>
double observed_order() {
  const double e1 = error_at_2<Coefficients>(0.1), e2 = error_at_2<Coefficients>(0.05);
  return std::log2(e1 / e2);
}

}  // namespace

TEST(RosenbrockCoefficients, StockD4LosesOrderOnNonAutonomousProblems) {
  const double stock = observed_order<odeint::default_rosenbrock_coefficients<double>>();
  const double fixed = observed_order<gyro::detail::rodas_coefficients>();
  // The corrected method is (at least) 4th order; on this pure quadrature (J = 0) it shows 5.
  EXPECT_GE(fixed, 3.7);
  // The stock one is not: at least one order lower.
  EXPECT_LT(stock, 3.0) << "stock order " << stock;
  std::printf("rosenbrock4 observed order on y' = cos t: stock %.2f, corrected %.2f\n", stock, fixed);
}
