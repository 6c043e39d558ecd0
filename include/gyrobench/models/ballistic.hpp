// Roitenberg (1943) §7–§9: ballistic deviations of the four-gyro vertical in geographic axes.
//
// (7.7), with V_E = v_E + R U cos φ (7.8):
//   w1' + i r θ1        = −(V_E + i v_N)/R
//   θ1' + s θ1 + i k w1 = i (k/g)(v_E' + i v_N')
// Ballistic deviations (7.9)–(7.12): W = w1 − w*, Θ = θ1 − θ* with
//   w* = −(s/kr)(V_E + i v_N)/R,  θ* = i (V_E + i v_N)/(R r),
// which obey (7.16): W' + i r Θ = b f,  Θ' + s Θ + i k W = i a f,  f = v_E' + i v_N', with
// a, b of (7.17).  The functions here are the paper's closed forms; nothing here integrates.
#pragma once

#include "gyrobench/models/domain_error.hpp"

#include <complex>
#include <functional>

namespace gyro::roitenberg {

using cplx = std::complex<double>;

struct Ballistic {
  double s, k, r, g, nu;  // nu² = g/R (7.13)
};

// (7.17)
double ballistic_a(const Ballistic& p);
double ballistic_b(const Ballistic& p);

// The constants of the worst-case analysis, for kr >= s²/4 (under-damped; at the aperiodic limit
// kr = s²/4, q = 0, each is the limit of its formula as q → 0: λ = ε = π/2, D = 0, A infinite).
struct WorstCase {
  double q;                      // (3.6)
  double A;                      // (7.20)
  double sin_eps, cos_eps, eps;  // (7.20); eps in (0, 2π), cos eps < 0 (7.32)
  double sin_eps_739;            // (7.39), the paper's closed form of sin eps
  double lambda;                 // (7.23), first quadrant
  double D;                      // (7.34)
  double f1;                     // (7.38): sqrt((ν²/kr)(1 − kr/ν²)² + s²/kr)
  double f2;                     // (7.38): exp[−(π − ε − λ) tg λ]
  double B;                      // (7.38): f1 f2 / (1 − D)
  double A_cos_lambda_736;       // (7.36)
  double C1;                     // (8.14): f1 f2
  double C0;                     // (8.7): s ν / kr
  double t1;                     // (8.11): (π − (λ + ε))/q, the time of the maximum after a short manoeuvre
};

// Throws ClosedFormDomainError unless kr >= s²/4 (within rounding).
WorstCase worst_case(const Ballistic& p);

// W_m(∞) = 2 B v_m / sqrt(gR)  (7.37), with sqrt(gR) = g/ν.
double worst_case_deviation(const Ballistic& p, double vm);

// Impulse responses of (7.16) to f = Δ δ(t − τ): W(t) = gW(t − τ) Δ, Θ(t) = gΘ(t − τ) Δ (the
// kernels of the Duhamel solution (7.19)).  Zero for σ < 0.
cplx kernel_W(const Ballistic& p, double sigma);
cplx kernel_Theta(const Ballistic& p, double sigma);

// The argmin of a unimodal f on [lo, hi] by Brent's method (Boost.Math brent_find_minima) to
// half the digits of a double: near a smooth minimum f changes by only ~(dx)^2, so no search
// locates it closer than sqrt(epsilon) relative.  The one minimiser of the project: the §7
// example's claim and the calculator's --minimize-b.
double brent_min(const std::function<double(double)>& f, double lo, double hi);

// The reversal instants σ_n = (nπ − ε − λ)/q before the evaluation time (7.28).
double reversal_sigma(const WorstCase& w, int n);

}  // namespace gyro::roitenberg
