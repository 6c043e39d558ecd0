// Merkin (1963) §1–§4: kinematics of a point moving on the ellipsoidal Earth, in geographic
// axes ξηζ (east, north, up), and the first-order forms in μ = e² cos²φ.
//
// Naming follows the paper: R1 is the prime-vertical radius (the normal OC), R2 the meridian
// radius (2.3) — navigation texts often swap the names.  V_ξ = v_E + R1 U cos φ, V_η = v_N (2.5).
#pragma once

#include <array>

namespace gyro::merkin {

struct Ellipsoid {
  double a;   // equatorial radius, m
  double f;   // flattening (a − b)/a
  double e2;  // e² = 2f − f² (2.2)
  double U;   // Earth rate, rad/s
  double g;   // gravity, m/s²
};

// Merkin (2.1): a = 6378.4 km, 1/296.3, with U = 7.292115e-5 (Merkin prints no value).
Ellipsoid merkin_ellipsoid();
// WGS84: a = 6378137 m, 1/f = 298.257223563, ω = 7.292115e-5 rad/s.
Ellipsoid wgs84();

double R1(const Ellipsoid& E, double phi);           // (2.3), prime vertical
double R2(const Ellipsoid& E, double phi);           // (2.3), meridian
double dR1cos_dphi(const Ellipsoid& E, double phi);  // d(R1 cos φ)/dφ, computed directly
double dR2_dphi(const Ellipsoid& E, double phi);

// Meridian arc from the equator, ∫0^φ R2 dφ (Gauss–Legendre, 32 nodes: to rounding), and its
// inverse (Newton); isometric latitude atanh(sin φ) − e atanh(e sin φ) (dψ/dφ = R2/(R1 cos φ)).
double meridian_arc(const Ellipsoid& E, double phi);
double latitude_of_arc(const Ellipsoid& E, double M);
double isometric_latitude(const Ellipsoid& E, double phi);

// The rhumb line (constant course χ, clockwise from north) from (φs, λs) after a distance s:
// M(φ) = M(φs) + s cos χ, λ = λs + tan χ (ψ(φ) − ψ(φs)); along a parallel when cos χ = 0.
// The exact solution of (2.6) for a constant course.  Returns (φ, λ).
std::array<double, 2> rhumb_line(const Ellipsoid& E, double phis, double lams, double chi, double s);

// The motion's state at one instant: latitude and the relative velocity and its rate.
struct Motion {
  double phi;
  double vE, vN, vE_dot, vN_dot;
};

using Vec3 = std::array<double, 3>;  // (ξ, η, ζ) = (east, north, up)

Vec3 frame_rate(const Ellipsoid& E, const Motion& m);      // (2.7)
Vec3 accel_28(const Ellipsoid& E, const Motion& m);        // (2.8), in terms of V
Vec3 accel_29(const Ellipsoid& E, const Motion& m);        // (2.9), in terms of v, U
Vec3 accel_star_210(const Ellipsoid& E, const Motion& m);  // (2.10): relative + Coriolis

// Independent of (2.8)–(2.10): the point's inertial position from its geodetic coordinates on
// the rotating ellipsoid, differentiated twice in t by second-order jets (φ(t), λ(t) from
// (2.6)), projected on east-north-up.  `with_rotation_squared` false drops the U² part (the
// acceleration of the Earth-fixed point), giving w* of (1.4).
Vec3 accel_geometric(const Ellipsoid& E, const Motion& m, bool with_rotation_squared = true);

// (1.6): ν = (R1 U²/2g) sin 2φ, first order; and the exact angle between gravity P and
// attraction F = P + m w_e (1.3): atan2(U² R1 sin φ cos φ, g + U² R1 cos² φ).
double deflection_16(const Ellipsoid& E, double phi);
double deflection_exact(const Ellipsoid& E, double phi);

// First-order forms in μ = e² cos²φ (2.12) and their exact counterparts.
double mu_of(const Ellipsoid& E, double phi);
struct FirstOrder {
  double R1_over_R2;                       // (2.14): 1 + μ
  double mu_dot;                           // (2.14): −2μ V_η tan φ / R1
  double tan_theta, sin_theta, cos_theta;  // (3.2)
  double Vx, Vy;                           // (3.3): V, −μ V_ξ V_η / V
  double omega1;                           // (3.7): (V/R1)(1 + μ V_η²/V²)
  double omega;                            // (3.7): ω0 + μ(θ0' − 2 (V_η²/V²) ω0), ω0 of (3.8)
  double w_zeta;                           // (2.13): −(V*²/R1)(1 + μ V_η²/V*²)
  double w_x, w_y;                         // (3.4): w* on x°, y° to first order in μ (w_z° of (3.4) is w_zeta)
  double w_x9, w_y9, w_z9;                 // (3.9): the same with the μ terms dropped
};
FirstOrder first_order(const Ellipsoid& E, const Motion& m);
FirstOrder exact_counterparts(const Ellipsoid& E, const Motion& m);

}  // namespace gyro::merkin
