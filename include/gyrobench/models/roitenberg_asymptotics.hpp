// Roitenberg (1943): the printed approximations, valid in a limit.  The harness measures their
// error against the exact solution of the model and how fast it shrinks with the small
// parameter; nothing here is taken as true.
#pragma once

#include <array>

namespace gyro::roitenberg {

// (4.4): the forced rolling response (4.3) for m ≫ k, r, s:
//   α = −(kr/m²)(ϑ/g) sin mt,   δ = −(k/m)(ϑ/g) cos mt.   Returns (α, δ).
std::array<double, 2> rolling_fast(double k, double r, double m, double amp, double t);

// ---- §5a: a short acceleration, q t1 ≪ 1 (sin qt1 ≈ qt1, cos qt1 ≈ 1, e^{-st1/2} ≈ 1 (5.6)) ---

// (5.8): deviations at the end of the manoeuvre, (β, γ) = (−sΔv/2g, −kΔv/g); (5.9) for s = 0.
std::array<double, 2> short_acceleration_end(double s, double k, double dv, double g);
// (5.12): the free oscillation after it (s = 0), τ = t − t1.  Returns (β, γ).
std::array<double, 2> short_acceleration_after_s0(double k, double r, double dv, double g, double tau);
// (5.13): β_max = sqrt(kr) Δv / g.
double short_acceleration_beta_max(double k, double r, double dv, double g);

// ---- §5b: a fast circulation, sqrt(kr) ≪ ω (5.21), s = 0 --------------------------------

// (5.23): (α, β, γ, δ) from rest.
std::array<double, 4> fast_circulation(double k, double r, double v, double omega, double g, double t);
// (5.28): the moduli (|w|, |θ|) of the pendulum vertex and the gyro vector.
std::array<double, 2> fast_circulation_moduli(double k, double r, double v, double omega, double g, double t);
// (5.32): the state after a very fast half circulation (reversal): α = β = δ = 0, γ = −2kv/g.
std::array<double, 4> reversal_state(double k, double v, double g);
// (5.34): the pendulum's largest deviation after it, β_max = 2 sqrt(kr) v / g.
double reversal_beta_max(double k, double r, double v, double g);

}  // namespace gyro::roitenberg
