// The gyrocompass Merkin (1963) §1 compares the gyro-horizon-compass with: a pendulous gyrocompass
// on a fixed base (Merkin cites [16] for it; neither paper writes its equations).  Derived here
// as Roitenberg derives his (§2), by Resal's theorem H (dn/dt)_abs = M for the spin axis n, in the
// local east-north-up axes of the ellipsoid's normal at geodetic latitude φ, which turn at
// Ω = (0, U cos φ, U sin φ): with α the axis's azimuth east of north and β its elevation above the
// true horizon (n = (α, 1, β) to first order), and the pendulous moment −lP β about east,
//
//   α' = U sin φ − K β,   K = lP/H + U cos φ
//   β' = U cos φ α
//
// (nutation neglected).  It swings about the equilibrium α* = 0, β* = U sin φ / K at
// ω² = K U cos φ.  "Schuler's period": ω² = g/R1, the free frequency of a pendulum of length R1
// (the prime-vertical radius); then β* = R1 U² sin φ cos φ / g, Merkin's (1.6) exactly.
#pragma once

#include "gyrobench/ode/problem.hpp"

namespace gyro::gyrocompass {

struct Params {
  double U = 7.292115e-5, phi = 0;  // Earth rate (rad/s), geodetic latitude (rad)
  double lP_over_H = 0;             // pendulosity over the spin momentum, 1/s
};

// lP/H for Schuler's period at φ: K U cos φ = g/R1 (tuned on the model's own frequency), or, with
// `approximate`, the common lP/H U cos φ = g/R1 that leaves out the U cos φ in K.
double schuler_pendulosity(double U, double phi, double g, double R1, bool approximate = false);

// The equilibrium (α*, β*) and the free frequency ω.
State<2> equilibrium(const Params& p);
double frequency(const Params& p);

// The problem, state (α, β), with its Jacobian and its exact LTI form (one segment).
Problem<2> problem(const Params& p, const State<2>& x0, std::vector<double> times);

// The closed form: the equilibrium plus the free swing from x0 (exact; rounding ~1e-16).
State<2> solution(const Params& p, const State<2>& x0, double t);

}  // namespace gyro::gyrocompass
