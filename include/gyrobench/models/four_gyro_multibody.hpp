// An independent model of Roitenberg's four-gyro vertical (1943, §1): the instrument as rigid
// bodies, its equations of motion by Kane's method, exact in the angles (no linearisation, no use
// of the paper's equations (2.1)–(2.11), which it checks).
//
// Bodies, with the track frame F = ξηζ (ξ normal to the track, η along it, ζ up) rotating at
// Ω_f(t) and its origin O, the suspension point, accelerating at a_O(t):
//   outer ring    massless, turns by α about η (the ship's longitudinal axis);
//   pendulum      the inner ring and all that is rigid with it, turns by −β about the inner axis
//                 x' (so that its axis z has direction cosines (α, β, 1) to first order, §2's
//                 table); mass m_P with its centre at −l_P z, principal inertias about x', y', z;
//   gyro units    housing with its rotor, one about each of four axes parallel to z, at distance
//                 a from O in the pendulum's equatorial plane: units 1 and 2 at y' = ±a with their
//                 spins along +x' and −x', turned by δ and −δ (the antiparallelogram); units 3 and
//                 4 at x' = ±a with spins along −y' and +y', turned by γ and −γ.  Each has the
//                 rotor's own angular momentum H relative to its housing (a motor holds the spin
//                 rate) and the unit's principal inertias (spin axis, transverse, housing axis).
// Forces: gravity and the support's inertial force on every mass (the field G = −a_O − g ζ); the
// springs −R1 δ between unit 1 and the pendulum and −R2 γ between unit 3 and the pendulum; the
// correction moments −S δ on the outer axis and −S γ on the inner axis (§1).  The linkage of each
// pair is workless: it enters only through the coordinates.
//
// The support's motion is that of §2's frame: Ω_f = (−U cos φ sin ψ − v/R, U cos φ cos ψ,
// U sin φ + ω) with ψ = ψ0 − ω t (6.4), v = v0 + v' t, φ fixed; a_O = (−v ω, v', 0), the
// accelerations (2.3) names (the Coriolis and transport accelerations of the support, ~1e-4 g,
// belong to the support's kinematics, not to the instrument, and are left out of both).
//
// Accuracy: the equations are exact for these bodies; time derivatives are taken by forward-mode
// jets (exact to rounding), and the accelerations solve a 4×4 system (rounding ~1e-15 relative).
#pragma once

#include <Eigen/Dense>

#include <array>

namespace gyro::multibody {

using Vec3 = std::array<double, 3>;
using Coordinates = std::array<double, 4>;  // (α, β, γ, δ), as the precession state

struct Instrument {
  double pendulum_mass = 2.0;       // kg
  double pendulum_cg_depth = 0.05;  // l_P: the pendulum's centre of mass below O, m
  Vec3 pendulum_inertia{};          // about its centre, along x', y', z, kg m²
  double unit_mass = 0.5;           // each gyro unit, kg
  double unit_radius = 0.1;         // a: each unit's axis from O, m
  Vec3 unit_inertia{};              // (spin axis, transverse, housing axis) of each unit, kg m²
  double H = 1.0;                   // each rotor's angular momentum relative to its housing, N m s
  double S = 0, R1 = 0, R2 = 0;     // correction (N m/rad) and springs (N m/rad)
};

struct Support {
  double U = 0, phi = 0, psi0 = 0;  // Earth rate (rad/s), latitude and course at t = 0 (rad)
  double v0 = 0, v_dot = 0;         // speed (m/s) at t = 0, its rate (m/s²)
  double omega = 0;                 // turn rate, rad/s (ψ' = −ω)
  double R = 6.37e6, g = 9.81;      // Earth radius (m), gravity (m/s²)
};

// The support's frame rate Ω_f(t) and the field G(t) = −a_O − g ζ, in F.
Vec3 frame_rate(const Support& s, double t);
Vec3 field(const Support& s, double t);

// The instrument's coefficients in the paper's terms, from its parts at the zero state:
// inertia about x' (A) and about y' (B) of the pendulum with everything on it, the units' axial
// inertias per pair (C1: units 1 and 2, C2: units 3 and 4), and the pendulosity lP (P the weight,
// l the depth of the whole system's centre of mass: lP = m_P g l_P, the units being at O's level).
struct Coefficients {
  double A, B, C1, C2, lP;
};
Coefficients coefficients(const Instrument& m, double g);

// What the step checks of §2 compare with, exact at (q, q', t), in the pendulum's axes x', y', z:
// each unit's absolute angular velocity Ω_i, its rotor's angular momentum H_i, the rotor's
// gyroscopic moment H_i × Ω_i (2.2), and the external moment about O of gravity, the support's
// inertial force and the correction (without the springs, internal to the pendulum and units).
struct Kinematics {
  std::array<Vec3, 4> omega, H, gamma;
  Vec3 external_moment;
};
Kinematics kinematics(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd, double t);

// The energy relative to F without the rotors' own spin, T2 + V: the bodies' kinetic energy at
// H = 0 and the potential of the field G and of the springs.  A first integral (Jacobi's) where F
// neither turns nor accelerates (Ω_f = 0, G constant) and S = 0: the motors hold the spins, the
// rotors' momentum H enters the motion only through gyroscopic forces, which do no work.
double jacobi_integral(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd, double t);

// Kane's equations E(q, q', q'', t) = 0 in the order of the coordinates: the generalized active
// force plus the generalized inertia force of each coordinate (moments, N m).
Coordinates equations(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd,
                      const Coordinates& qdd, double t);

// q'' from the equations (they are affine in q'').
Coordinates accelerations(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd, double t);

// The equations at the zero state to first order: M q'' + D q' + K q = f (moments): M exact (the
// equations are affine in q''), D and K by central differences at 1e-5 (error ~1e-10 relative).
struct Linearization {
  Eigen::Matrix4d M, D, K;
  Eigen::Vector4d f;
};
Linearization linearize(const Instrument& m, const Support& s, double t);

}  // namespace gyro::multibody
