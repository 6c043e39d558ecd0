// Merkin (1963) §5: Ishlinsky's gyroframe (two gyros of momentum B at ±ε, pendulosity ml) in
// the axes x°y°z° (z° the true vertical, y° along the horizontal part of the frame rate, (3.1)),
// equations (5.1) solved for the rates of α, β, γ, ε.  The ship's latitude and longitude ride
// along in the state so that the inputs follow the motion: state (α, β, γ, ε, φ, λ).
//
// The specific-force terms w* (2.10) are projected on the exact x°y°z° axes (tan ϑ = R1 V_η /
// (R2 V_ξ), (3.1)); ω1 is the horizontal frame rate and ω = u_ζ + ϑ' (3.6) — the exact
// expressions, of which (3.4) and (3.7) are the first order in μ.
#pragma once

#include "gyrobench/models/ellipsoid.hpp"
#include "gyrobench/ode/problem.hpp"

#include <functional>
#include <memory>

namespace gyro::merkin {

// The ship's velocity relative to the Earth with two time derivatives (smooth motions only:
// Merkin's moments need d/dt of w*, i.e. v'').
struct ShipVelocity {
  double vE, vN, vE1, vN1, vE2, vN2;
};
using ShipMotion = std::function<ShipVelocity(double t)>;

// The inputs of (5.1) at one instant, with the derivatives Merkin's moments need.
struct FrameInputs {
  double wx, wy, wz;        // w* on x°, y°, z° (2.10) → (3.4) exactly
  double wy_dot;            // d w*_y°/dt
  double omega1;            // (3.7), exact
  double omega, omega_dot;  // (3.7)/(3.8), exact, and its derivative
};
FrameInputs frame_inputs(const Ellipsoid& E, double phi, const ShipVelocity& v);

enum class Moments { merkin, ishlinsky };

struct Gyroframe {
  double B;   // each gyro's momentum, N m s
  double ml;  // pendulosity, kg m
  Moments moments;
  double R_sphere;  // Ishlinsky's (5.4): the radius of the sphere the device is made for
};

// cos ε of Merkin's condition (5.3): 2B cos ε = ml w*_y / ω (M'_x = 0).
double merkin_cos_eps(const Gyroframe& G, const FrameInputs& in);

// The Problem for (5.1) with the chosen moments from x0 = (α, β, γ, ε, φ, λ).
Problem<6> make_gyroframe_problem(const Ellipsoid& E, const Gyroframe& G, ShipMotion motion, const State<6>& x0,
                                  std::vector<double> times);

}  // namespace gyro::merkin
