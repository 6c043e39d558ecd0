// Roitenberg (1943), the closed forms of §3–§5: exact solutions of the precession model (2.12)
// in the special motions the paper treats.  Each function cites the equation it implements.
// Where a formula assumes something (kr > s²/4 in (3.4), ω² ≠ kr in (5.20)) the function
// refuses other input with ClosedFormDomainError, never returning NaN.
#pragma once

#include "gyrobench/models/domain_error.hpp"
#include "gyrobench/models/vertical_model.hpp"

#include <array>
#include <complex>
#include <stdexcept>

namespace gyro::roitenberg {

// ---- §3: fixed base, straight uniform run ------------------------------------------------

// Damping regime of x'' + s x' + kr x = 0, the characteristic equation of (3.2) and (3.3).
enum class Damping { under, critical, over };
Damping damping_regime(double s, double kr);

// q of (3.6): sqrt(kr − s²/4); requires kr > s²/4.
double q_of(double s, double kr);

// Speed deviations (equilibria) (3.7); with v ≠ 0, straight uniform motion, (3.8).
State4 speed_deviation(const VerticalParams& p, double psi, double v = 0.0);

// The pair  a' = r d,  d' = −s d − k a  (the α–δ system (3.2) about its equilibrium; the β–γ
// system (3.3) maps onto it with a = β − β*, d = −(γ − γ*)).  Initial (a0, d0), time t.
// Under-damped: (3.4).  Critically damped (kr = s²/4) and over-damped: the same solution with
// cos qt → 1 or cosh, sin(qt)/q → t or sinh(q̃t)/q̃ (q̃² = s²/4 − kr), evaluated without
// overflow.  Works for complex a, d as well (used by the circulation solution).
template <class T>
std::array<T, 2> damped_pair(T a0, T d0, double s, double k, double r, double t);

// (3.4)–(3.8): the fixed-base (v = 0) or straight-uniform-run solution from any initial state.
State4 fixed_base_solution(const VerticalParams& p, double psi, double v, const State4& x0, double t);

// ---- §4: rolling ----------------------------------------------------------------------------

// (4.3), the forced response of (4.1) to k(ϑ/g) sin mt, with the corrected coefficient of
// cos mt in δ: (m k² r − m³ k)/Den (the paper prints m k² r − m² k).  Returns (α, δ).
std::array<double, 2> rolling_particular(double s, double k, double r, double m, double amp, double t);
// (4.3) exactly as printed, for the audit of the misprint.
std::array<double, 2> rolling_particular_as_printed(double s, double k, double r, double m, double amp, double t);
// Full solution of (4.1)–(4.2) from x0: equilibrium (3.7)/(3.8) + (4.3) + free motion (3.4).
State4 rolling_solution(const VerticalParams& p, double psi, double v, double m, double amp, const State4& x0,
                        double t);

// ---- §5a: straight run with constant acceleration ---------------------------------------

// (5.5): from β = γ = 0 (the intended reading of (5.4)), with U and v/R neglected as in §5.
// Returns (β, γ).  Requires kr > s²/4.
std::array<double, 2> acceleration_from_rest(double s, double k, double r, double j, double g, double t);
// Solution of (5.2)–(5.3) from any initial state (the (5.5) response about β* = j/g plus free
// motion (3.4)); any damping regime.
State4 acceleration_solution(const VerticalParams& p, double j, const State4& x0, double t);

// ---- §5b: steady circulation --------------------------------------------------------------

// Coefficients a0..a4 of the characteristic polynomial (5.15).
std::array<double, 5> characteristic_polynomial(double s, double kr, double omega);
// The Hurwitz expression a1 a2 a3 − a0 a3² − a1² a4 of (5.17).
double hurwitz_expression(const std::array<double, 5>& a);
// Its closed value: 4 s² kr (4ω² + s²); (5.18) prints the condition kr(4ω² + s²) > 0, which
// drops the factor 4s² (and with it the fact that s = 0 gives 0: marginal, not asymptotic,
// stability).
double hurwitz_closed_form(double s, double kr, double omega);

// (5.36): the steady (constant) solution of (5.14), with vω/g where the text prints rω/g.
// Requires (kr − ω²)² + s²ω² > 0.  At ω² = kr, s ≠ 0 it equals (5.37).
State4 circulation_particular(double s, double k, double r, double v, double omega, double g);
// (5.37): the value of (5.36) at resonance ω² = kr, s ≠ 0.
State4 circulation_resonance(double s, double k, double r, double v, double omega, double g);
// (5.20): the response from rest for s = 0, ω² ≠ kr.
State4 circulation_from_rest_s0(double k, double r, double v, double omega, double g, double t);
// Solution of (5.14) from any initial state, any s: (5.36) plus the free motion, which in the
// frame turning with the ship, w = w~ e^{−iωt}, θ = θ~ e^{−iωt}, is the fixed-base pair (3.4)
// for (a, d) = (w~, −iθ~).
State4 circulation_solution(const VerticalParams& p, double v, double omega, const State4& x0, double t);

}  // namespace gyro::roitenberg
