// The coefficients gyrobench's rosenbrock4 uses: Boost.Odeint's, with the sign of d4 fixed.
//
// Boost 1.74's default_rosenbrock_coefficients print d4 = +0.0362; the method is Hairer and
// Wanner's RODAS (rodas.f, METH = 1), whose D4 = γ_4 = −0.3620000000000023e-01.  The d_i
// multiply h ∂f/∂t, so the wrong sign shows only on non-autonomous problems, where it costs the
// method its order (tests/solvers/test_rosenbrock_coefficients.cpp measures it).  The
// member below hides the base class's d4 for rosenbrock4's `m_coef.d4`.
//
// C++17 only: Boost 1.74's uBLAS calls std::allocator::construct, removed in C++20.
#pragma once

#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>

namespace gyro::detail {

struct rodas_coefficients : boost::numeric::odeint::default_rosenbrock_coefficients<double> {
  const double d4 = -0.3620000000000023e-01;
};

}  // namespace gyro::detail
