// The one-gyro gyropendulum Roitenberg (1943) compares his vertical with (§4, §7, §9; Bulgakov,
// "Applied theory of gyroscopes", 1939, whose book the paper quotes): one gyro with its spin H
// vertical in a pendulous housing (pendulosity lP) with a radial correction S that precesses the
// spin axis towards the apparent vertical.  Neither paper writes its equations; they are derived
// here as Roitenberg derives his (§2): the spin axis z = (α, β, 1) moves by H (dz/dt)_abs = M, the
// moment of the weight and the support's inertial force about the suspension, lP, and the
// correction, −S, both acting on the tilt from the apparent vertical.  In the track axes of §2,
// with w = α + iβ the spin axis's tip, z = s + ik, k = lP/H, s = S/H:
//
//   w' + iωw + z (w − w_a) = −U cos φ e^{iψ} − i v/R,   w_a = (i/g)(v' + i v ω) + (ϑ/g) sin mt
//
// (w_a the apparent vertical's tilt: the support's acceleration, as in (2.12)'s right side, and the
// rolling's horizontal acceleration ϑ sin mt along ξ, as in (4.1); U sin φ dropped beside ω as in
// (2.12)).  Its free motion decays as e^{−st}: the damping time τ_s = π/s (§7).  In geographic axes
// the ballistic deviation W = w1 − w*, w* = −(V_E + i v_N)/(R z), obeys
//
//   W' + z W = i c f,   c = z/g + 1/(R z),   f = v_E' + i v_N'        (cf. (7.16))
//
// so that Schuler's condition is z² = −ν² (s = 0, k = ν, ν² = g/R: no ballistic deviation).
#pragma once

#include "gyrobench/ode/problem.hpp"

#include <array>

namespace gyro::one_gyro {

// The fixed base at sea (v = ω = 0) on rolling: w' + z w = z (ϑ/g) sin mt − U cos φ e^{iψ}.
struct Rolling {
  double s = 0, k = 0.02;        // correction S/H and pendulosity lP/H, 1/s
  double m = 0.63, amp = 0.123;  // rolling frequency (1/s) and ϑ/g (rad), §4's example
  double U = 7.3e-5, phi = 0, psi = 0;
};

// The real form, state (α, β):  α' = −sα + kβ + s a(t) − U cos φ cos ψ,
//                                β' = −kα − sβ + k a(t) − U cos φ sin ψ,   a = (ϑ/g) sin mt;
// with its Jacobian and its exact LTI form (generators 1, sin mt, cos mt).
Problem<2> rolling_problem(const Rolling& p, const State<2>& x0, std::vector<double> times);

// The closed form: the steady tilt, the forced response to the two circular parts of sin mt, and
// the free decay from x0 (exact; rounding ~1e-16 of the largest term).
State<2> rolling_solution(const Rolling& p, const State<2>& x0, double t);

// The forced response's largest tilt |w| over a period: the semi-axis |A+| + |A-| of its ellipse,
// A± = z (ϑ/g) / (2 (z ± i m)).  (k/m)(ϑ/g) to first order in k/m at s = 0.
double rolling_amplitude(const Rolling& p);

// Bulgakov's worst case (the conditions of Roitenberg §7: the ship on one line at full speed v_m,
// turning back whenever that adds to |W|), for t -> ∞: W_m(∞) = F (s/ν, k/ν) v_m / sqrt(gR), with
//   F = |z/ν + ν/z| max over φ of [ |cos φ| + |z| ∫_0^∞ e^{−sσ} |cos(kσ + φ − arg z)| dσ ]
// (the speed at the end, and each element of the integral of W's by-parts form, of one sign along
// the direction φ of W; the integral summed exactly over half-periods).  F(s, 0) = 2 (ν² + s²)/(ν s),
// Roitenberg's (9.7) for the aperiodic gyro.  Arguments in units of ν.
double worst_case_factor(double s_nu, double k_nu);

// The k (units of ν) that minimises F at fixed s, on (0, 4]: Brent's method after a grid of 400
// (F is not unimodal near the aperiodic limit); 0 when k -> 0 is best.
double best_k(double s_nu);

// The least s (units of ν) above which k = 0, the aperiodic gyro, gives the least F (Bulgakov's
// 2.058): where F's curvature in k at k = 0 changes sign, found to 1e-7.
double aperiodic_threshold();

}  // namespace gyro::one_gyro
