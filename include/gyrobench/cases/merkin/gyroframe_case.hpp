// What the two §5 gyroframe cases share: the state names, the ship's smooth motions, their
// exact rhumb lines, and the frame's parameters.
#pragma once

#include "gyrobench/cases/merkin/case_common.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/gyroframe.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gyro::gyroframe_case {

using namespace merkin;
using constants::deg;

inline const std::vector<std::string> kNames = {"alpha", "beta", "gamma", "eps", "phi", "lambda"};

enum class Kind { east = 0, north = 1, curved = 2, accelerating = 3 };
inline const char* const kKindNames[4] = {"east", "north", "curved", "accelerating"};

// Smooth ship motions.  heading χ clockwise from north; speed v0 + A sin(Ωt) for
// "accelerating"; heading χ0 + Ωt for "curved".
struct MotionSpec {
  Kind kind;
  double v0, chi0, A, Omega;
};

// A smooth motion: speed v0 + A sin(Ωv t), heading χ0 + C sin(Ωc t) (clockwise from north);
// A = 0 or C = 0 drops that swing.  The motions of the cases and of case files.
inline ShipMotion swinging_motion(double v0, double A, double Omega_v, double chi0, double C, double Omega_c) {
  return [=](double t) {
    double chi = chi0, chid = 0, v = v0, vd = 0, vdd = 0;
    double chidd = 0;
    if (C != 0) {  // the heading swings ±C (rad) about χ0 with frequency Ωc
      chi = chi0 + C * std::sin(Omega_c * t);
      chid = C * Omega_c * std::cos(Omega_c * t);
      chidd = -C * Omega_c * Omega_c * std::sin(Omega_c * t);
    }
    if (A != 0) {
      v = v0 + A * std::sin(Omega_v * t);
      vd = A * Omega_v * std::cos(Omega_v * t);
      vdd = -A * Omega_v * Omega_v * std::sin(Omega_v * t);
    }
    const double s = std::sin(chi), c = std::cos(chi);
    // v_E = v sin χ, v_N = v cos χ and two derivatives.
    return ShipVelocity{v * s,
                        v * c,
                        vd * s + v * c * chid,
                        vd * c - v * s * chid,
                        vdd * s + 2 * vd * c * chid - v * s * chid * chid + v * c * chidd,
                        vdd * c - 2 * vd * s * chid - v * c * chid * chid - v * s * chidd};
  };
}

inline ShipMotion ship_motion(const MotionSpec& m) {
  const double chi = m.kind == Kind::east ? 90 * deg : m.kind == Kind::north ? 0.0 : m.chi0;
  return swinging_motion(m.v0, m.kind == Kind::accelerating ? m.A : 0.0, m.Omega, chi,
                         m.kind == Kind::curved ? m.A : 0.0, m.Omega);
}

// The exact latitude and longitude for the rhumb-line motions (east, north, accelerating).
inline std::array<double, 2> rhumb(const Ellipsoid& E, const MotionSpec& m, double phi0, double t) {
  double chi = m.chi0;
  if (m.kind == Kind::east) chi = 90 * deg;
  if (m.kind == Kind::north) chi = 0;
  if (m.kind == Kind::curved) throw std::logic_error("rhumb: the curved motion is not a rhumb line");
  const double s = m.v0 * t + (m.kind == Kind::accelerating ? m.A * (1 - std::cos(m.Omega * t)) / m.Omega : 0.0);
  return rhumb_line(E, phi0, 0.0, chi, s);
}

// ---- Ishlinsky's moments on the true-gravity model -------------------------------------------
// The stationary equilibrium: γ = 0 and α = 0 by the second and third equations; β and c =
// 2B cos ε/ml from the first and fourth: c (ω cos β − ω1 sin β) = g sin β,
// c = R (ω sin β + ω1 cos β), with ω1 = U cos φ, ω = U sin φ at rest.  Solved by bisection.
inline double ishlinsky_tilt(const Ellipsoid& E, double phi, double R) {
  const double w1 = E.U * std::cos(phi), w = E.U * std::sin(phi);
  auto f = [&](double b) {
    const double c = R * (w * std::sin(b) + w1 * std::cos(b));
    return c * (w * std::cos(b) - w1 * std::sin(b)) - E.g * std::sin(b);
  };
  // f(0) = R ω1 ω ≥ 0 and f(0.02) < 0: one root in between; at the equator and the pole
  // (ω ω1 = 0) the root is β = 0 itself.
  if (!(f(0.0) > 0)) return 0.0;
  double lo = 0, hi = 0.02;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((f(mid) > 0) == (f(lo) > 0))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

inline Gyroframe frame_of(const ParamMap& v, Moments mo, double R_sphere = 0) {
  return {v.at("B"), v.at("ml"), mo, R_sphere};
}

inline MotionSpec motion_of(const ParamMap& v) {
  const int k = static_cast<int>(v.at("motion"));
  if (k < 0 || k > 3) throw CaseInputError("motion must be 0 (east), 1 (north), 2 (curved) or 3 (accelerating)");
  if (static_cast<Kind>(k) == Kind::curved)
    return {Kind::curved, v.at("v"), v.at("chi_deg") * deg, 10 * deg, 2 * std::numbers::pi / 20000};
  return {static_cast<Kind>(k), v.at("v"), v.at("chi_deg") * deg, 0.3 * v.at("v"), 2 * std::numbers::pi / 1800};
}

inline std::vector<ParamSpec> frame_params(double B, double ml) {
  return {{"B", B, "N m s", "momentum of each gyro", Domain::positive},
          {"ml", ml, "kg m", "pendulosity", Domain::positive},
          {"lat0_deg", 45.0, "deg", "start latitude", Domain::any},
          {"v", 10.0, "m/s", "ship speed", Domain::nonnegative},
          {"chi_deg", 90.0, "deg", "course for the accelerating motion (90: east)", Domain::any},
          {"motion", 3.0, "", "0 east, 1 north, 2 swinging heading (claims only: no exact latitude), 3 accelerating",
           Domain::whole, 3},
          {"T", 10000.0, "s", "end time (about two Schuler periods)", Domain::positive},
          {"n_out", 200.0, "", "number of output intervals", Domain::count},
          ellipsoid_param()};
}

}  // namespace gyro::gyroframe_case
