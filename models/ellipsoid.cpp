#include "gyrobench/models/ellipsoid.hpp"

#include "gyrobench/models/constants.hpp"
#include "jet.hpp"

#include <cmath>
#include <stdexcept>

namespace gyro::merkin {

Ellipsoid merkin_ellipsoid() {
  const double f = constants::merkin_flattening;
  return {constants::merkin_a, f, 2 * f - f * f, constants::wgs84_omega, constants::roitenberg_g};
}

Ellipsoid wgs84() {
  const double f = 1.0 / constants::wgs84_inv_flattening;
  return {constants::wgs84_a, f, 2 * f - f * f, constants::wgs84_omega, constants::roitenberg_g};
}

double R1(const Ellipsoid& E, double phi) {
  const double s = std::sin(phi);
  return E.a / std::sqrt(1 - E.e2 * s * s);  // Merkin (2.3)
}

double R2(const Ellipsoid& E, double phi) {
  const double s = std::sin(phi);
  return E.a * (1 - E.e2) / std::pow(1 - E.e2 * s * s, 1.5);  // Merkin (2.3)
}

double dR1cos_dphi(const Ellipsoid& E, double phi) {
  // d/dφ [a cos φ (1 − e² sin²φ)^{-1/2}], differentiated directly (not via (2.4)).
  const double s = std::sin(phi), c = std::cos(phi), w = 1 - E.e2 * s * s;
  return E.a * (-s / std::sqrt(w) + c * E.e2 * s * c / std::pow(w, 1.5));
}

double dR2_dphi(const Ellipsoid& E, double phi) {
  const double s = std::sin(phi), c = std::cos(phi), w = 1 - E.e2 * s * s;
  return E.a * (1 - E.e2) * 3 * E.e2 * s * c / std::pow(w, 2.5);
}

namespace {
// 32-point Gauss–Legendre nodes and weights on [−1, 1] would be long to list; two 16-point
// panels give the same accuracy here (the integrand is analytic and varies by 0.7%).
const double kX16[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                        0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
const double kW16[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                        0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};
}  // namespace

double meridian_arc(const Ellipsoid& E, double phi) {
  double sum = 0;
  for (int panel = 0; panel < 2; ++panel) {
    const double lo = phi * panel / 2, hi = phi * (panel + 1) / 2, mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (int i = 0; i < 8; ++i) sum += half * kW16[i] * (R2(E, mid - half * kX16[i]) + R2(E, mid + half * kX16[i]));
  }
  return sum;
}

double latitude_of_arc(const Ellipsoid& E, double M) {
  double phi = M / E.a;
  for (int i = 0; i < 50; ++i) {
    const double step = (meridian_arc(E, phi) - M) / R2(E, phi);
    phi -= step;
    if (std::abs(step) < 1e-16) break;
  }
  return phi;
}

double isometric_latitude(const Ellipsoid& E, double phi) {
  const double e = std::sqrt(E.e2), s = std::sin(phi);
  return std::atanh(s) - e * std::atanh(e * s);
}

std::array<double, 2> rhumb_line(const Ellipsoid& E, double phis, double lams, double chi, double s) {
  const double c = std::cos(chi);
  if (std::abs(c) < 1e-12) return {phis, lams + s * std::sin(chi) / (R1(E, phis) * std::cos(phis))};
  const double phi = latitude_of_arc(E, meridian_arc(E, phis) + s * c);
  return {phi, lams + std::tan(chi) * (isometric_latitude(E, phi) - isometric_latitude(E, phis))};
}

Vec3 frame_rate(const Ellipsoid& E, const Motion& m) {
  const double r1 = R1(E, m.phi), r2 = R2(E, m.phi);
  const double Vx = m.vE + r1 * E.U * std::cos(m.phi), Vy = m.vN;  // (2.5)
  return {-Vy / r2, Vx / r1, Vx / r1 * std::tan(m.phi)};           // (2.7)
}

Vec3 accel_28(const Ellipsoid& E, const Motion& m) {
  const double r1 = R1(E, m.phi), r2 = R2(E, m.phi), c = std::cos(m.phi), t = std::tan(m.phi);
  const double Vx = m.vE + r1 * E.U * c, Vy = m.vN;
  // dV_ξ/dt = v_E' + U d(R1 cos φ)/dt = v_E' − U R2 sin φ φ' (2.4), φ' = v_N/R2 (2.6).
  const double Vx_dot = m.vE_dot - E.U * std::sin(m.phi) * m.vN, Vy_dot = m.vN_dot;
  // Merkin (2.8) with V (the text drops the capitals)
  return {Vx_dot - Vx * Vy * t / r1, Vy_dot + Vx * Vx * t / r1, -(Vx * Vx / r1 + Vy * Vy / r2)};
}

Vec3 accel_29(const Ellipsoid& E, const Motion& m) {
  const double r1 = R1(E, m.phi), r2 = R2(E, m.phi), s = std::sin(m.phi), c = std::cos(m.phi), t = std::tan(m.phi);
  const double U = E.U;
  // Merkin (2.9)
  return {m.vE_dot - m.vE * m.vN * t / r1 - 2 * U * m.vN * s,
          m.vN_dot + m.vE * m.vE * t / r1 + 2 * U * m.vE * s + U * U * r1 * s * c,
          -m.vE * m.vE / r1 - m.vN * m.vN / r2 - 2 * U * m.vE * c - U * U * r1 * c * c};
}

Vec3 accel_star_210(const Ellipsoid& E, const Motion& m) {
  const double r1 = R1(E, m.phi), r2 = R2(E, m.phi), s = std::sin(m.phi), c = std::cos(m.phi), t = std::tan(m.phi);
  const double U = E.U;
  // Merkin (2.10): (2.9) without the U² terms
  return {m.vE_dot - m.vE * m.vN * t / r1 - 2 * U * m.vN * s, m.vN_dot + m.vE * m.vE * t / r1 + 2 * U * m.vE * s,
          -m.vE * m.vE / r1 - m.vN * m.vN / r2 - 2 * U * m.vE * c};
}

Vec3 accel_geometric(const Ellipsoid& E, const Motion& m, bool with_rotation_squared) {
  const double r1 = R1(E, m.phi), r2 = R2(E, m.phi), c = std::cos(m.phi);
  // (2.6) and its time derivative along the motion:
  //   φ' = v_N/R2(φ),  φ'' = v_N'/R2 − v_N R2'(φ) φ'/R2²
  //   λ' = v_E/(R1 cos φ),  λ'' = v_E'/(R1 cos φ) − v_E (R1 cos φ)'(φ) φ'/(R1 cos φ)²
  // (R1 cos φ)' and R2' are differentiated directly from (2.3), not taken from (2.4).
  const double p1 = m.vN / r2, p2 = m.vN_dot / r2 - m.vN * dR2_dphi(E, m.phi) * p1 / (r2 * r2);
  const double l1 = m.vE / (r1 * c), l2 = m.vE_dot / (r1 * c) - m.vE * dR1cos_dphi(E, m.phi) * p1 / (r1 * c * r1 * c);
  const double U = with_rotation_squared ? E.U : 0.0;
  // Inertial longitude Λ = λ + U t; only the rotation enters (Λ0 = 0 w.l.o.g.).
  const Jet phi{m.phi, p1, p2}, Lam{0.0, l1 + U, l2};
  const Jet sp = sin(phi), cp = cos(phi);
  const Jet N = E.a * pow_m(1.0 + (-E.e2) * (sp * sp), -0.5);
  const Jet X = N * cp * cos(Lam), Y = N * cp * sin(Lam), Z = (1 - E.e2) * (N * sp);
  Vec3 acc = {X.dd, Y.dd, Z.dd};
  if (!with_rotation_squared) {
    // Without the U² part: w* = w − w_e.  With U dropped from Λ above, the U-linear Coriolis
    // terms are gone too; add them back as 2 U ẑ × (dr/dt relative to the Earth).
    const double vx = X.d, vy = Y.d;
    acc[0] += -2 * E.U * vy;
    acc[1] += 2 * E.U * vx;
  }
  // ENU at the point (Λ = 0).
  const double sphi = std::sin(m.phi);
  const Vec3 east{0, 1, 0}, north{-sphi, 0, c}, up{c, 0, sphi};
  auto dot = [&](const Vec3& u) { return u[0] * acc[0] + u[1] * acc[1] + u[2] * acc[2]; };
  return {dot(east), dot(north), dot(up)};
}

double deflection_16(const Ellipsoid& E, double phi) {
  return 0.5 * R1(E, phi) * E.U * E.U / E.g * std::sin(2 * phi);  // Merkin (1.6)
}

double deflection_exact(const Ellipsoid& E, double phi) {
  const double r1 = R1(E, phi), s = std::sin(phi), c = std::cos(phi), U2 = E.U * E.U;
  // F = P + m w_e (1.3); w_e of (2.9): (0, U² R1 sin φ cos φ, −U² R1 cos² φ) in ENU; P = (0, 0, −g).
  return std::atan2(U2 * r1 * s * c, E.g + U2 * r1 * c * c);
}

double mu_of(const Ellipsoid& E, double phi) {
  const double c = std::cos(phi);
  return E.e2 * c * c;  // Merkin (2.12)
}

FirstOrder first_order(const Ellipsoid& E, const Motion& m) {
  const double r1 = R1(E, m.phi), mu = mu_of(E, m.phi), t = std::tan(m.phi);
  const double Vx = m.vE + r1 * E.U * std::cos(m.phi), Vy = m.vN, V = std::hypot(Vx, Vy);
  const double Vx_star2 = m.vE * m.vE + 2 * r1 * m.vE * E.U * std::cos(m.phi);  // (2.11)
  const double V_star2 = Vx_star2 + Vy * Vy;
  FirstOrder f;
  f.R1_over_R2 = 1 + mu;                                    // (2.14)
  f.mu_dot = -2 * mu * Vy / r1 * t;                         // (2.14)
  f.tan_theta = (1 + mu) * Vy / Vx;                         // (3.2)
  f.sin_theta = Vy / V * (1 + mu * Vx * Vx / (V * V));      // (3.2)
  f.cos_theta = Vx / V * (1 - mu * Vy * Vy / (V * V));      // (3.2)
  f.Vx = V;                                                 // (3.3)
  f.Vy = -mu * Vx * Vy / V;                                 // (3.3)
  f.omega1 = V / r1 * (1 + mu * Vy * Vy / (V * V));         // (3.7)
  f.w_zeta = -V_star2 / r1 * (1 + mu * Vy * Vy / V_star2);  // (2.13)
  // (3.4) with (3.5): the rates of V = (V_ξ, V_η) along the motion, V_ξ = v_E + R1 U cos φ.
  const double Vx_dot = m.vE_dot + E.U * dR1cos_dphi(E, m.phi) * m.vN / R2(E, m.phi), Vy_dot = m.vN_dot;
  const double V_dot = (Vx * Vx_dot + Vy * Vy_dot) / V;
  const double th0_dot = (Vx * Vy_dot - Vx_dot * Vy) / (V * V);         // (3.5)
  const double wx0 = V_dot - Vy / (r1 * V) * (Vx * Vx - Vx_star2) * t;  // (3.9)
  const double wy0 = (th0_dot + Vx / r1 * V_star2 / (V * V) * t) * V;   // (3.9)
  f.w_x = wx0 + mu * Vx * Vy / V * (wy0 / V);                           // (3.4)
  f.w_y = wy0 - mu * Vx * Vy / (V * V) * wx0;                           // (3.4)
  f.w_x9 = wx0;
  f.w_y9 = wy0;
  f.w_z9 = -V_star2 / r1;                                              // (3.9)
  const double omega0 = th0_dot + Vx / r1 * t;                         // (3.8)
  f.omega = omega0 + mu * (th0_dot - 2 * Vy * Vy / (V * V) * omega0);  // (3.7)
  return f;
}

FirstOrder exact_counterparts(const Ellipsoid& E, const Motion& m) {
  const double r1 = R1(E, m.phi), r2 = R2(E, m.phi), s = std::sin(m.phi), c = std::cos(m.phi);
  const double Vx = m.vE + r1 * E.U * c, Vy = m.vN;
  FirstOrder f;
  f.R1_over_R2 = r1 / r2;
  f.mu_dot = -2 * E.e2 * c * s * m.vN / r2;  // d(e² cos²φ)/dt with φ' = v_N/R2
  f.tan_theta = r1 * Vy / (r2 * Vx);         // (3.1)
  const double th = std::atan2(r1 * Vy, r2 * Vx);
  f.sin_theta = std::sin(th);
  f.cos_theta = std::cos(th);
  f.Vx = Vx * f.cos_theta + Vy * f.sin_theta;
  f.Vy = -Vx * f.sin_theta + Vy * f.cos_theta;
  f.omega1 = std::hypot(Vy / r2, Vx / r1);  // |horizontal part of (2.7)|
  f.w_zeta = accel_star_210(E, m)[2];
  // w* of (2.10) on the axes x°, y° turned by the exact θ of (3.1) from east towards north.
  const Vec3 w = accel_star_210(E, m);
  f.w_x = w[0] * f.cos_theta + w[1] * f.sin_theta;
  f.w_y = -w[0] * f.sin_theta + w[1] * f.cos_theta;
  f.w_x9 = f.w_x;
  f.w_y9 = f.w_y;
  f.w_z9 = f.w_zeta;
  // The frame's rate about the vertical: the rate of ξηζ, u_ζ = (V_ξ/R1) tan φ (2.7), plus the
  // turn θ' of x° within the horizon.  θ' by jets: θ(t) of (3.1) with φ' = v_N/R2 (2.6) and the
  // velocities' rates (only first derivatives enter θ', so the jets' second parts stay 0).
  {
    const Jet phi{m.phi, m.vN / r2, 0}, vE{m.vE, m.vE_dot, 0}, vN{m.vN, m.vN_dot, 0};
    const Jet q = 1.0 + (-E.e2) * (sin(phi) * sin(phi));
    const Jet jr1 = E.a * inv(sqrt(q)), jr2 = (E.a * (1 - E.e2)) * pow_m(q, -1.5);
    const Jet theta = atan2(jr1 * vN, jr2 * (vE + E.U * (jr1 * cos(phi))));
    f.omega = theta.d + Vx / r1 * std::tan(m.phi);
  }
  return f;
}

}  // namespace gyro::merkin
