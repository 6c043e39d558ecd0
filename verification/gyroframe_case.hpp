// What the two §5 gyroframe cases share: the state names, the ship's smooth motions, their
// exact rhumb lines, and the frame's parameters.
#pragma once

#include "merkin_case_common.hpp"

#include "gyrobench/reference/constants.hpp"
#include "gyrobench/reference/gyroframe.hpp"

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

inline ShipMotion ship_motion(const MotionSpec& m) {
  return [m](double t) {
    double chi = m.chi0, chid = 0, v = m.v0, vd = 0, vdd = 0;
    if (m.kind == Kind::east) chi = 90 * deg;
    if (m.kind == Kind::north) chi = 0;
    double chidd = 0;
    if (m.kind == Kind::curved) {  // the heading swings ±A (rad) about χ0 with frequency Ω
      chi = m.chi0 + m.A * std::sin(m.Omega * t);
      chid = m.A * m.Omega * std::cos(m.Omega * t);
      chidd = -m.A * m.Omega * m.Omega * std::sin(m.Omega * t);
    }
    if (m.kind == Kind::accelerating) {
      v = m.v0 + m.A * std::sin(m.Omega * t);
      vd = m.A * m.Omega * std::cos(m.Omega * t);
      vdd = -m.A * m.Omega * m.Omega * std::sin(m.Omega * t);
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

// The exact latitude and longitude for the rhumb-line motions (east, north, accelerating).
inline std::array<double, 2> rhumb(const Ellipsoid& E, const MotionSpec& m, double phi0, double t) {
  double chi = m.chi0;
  if (m.kind == Kind::east) chi = 90 * deg;
  if (m.kind == Kind::north) chi = 0;
  if (m.kind == Kind::curved) throw std::logic_error("rhumb: the curved motion is not a rhumb line");
  const double s = m.v0 * t + (m.kind == Kind::accelerating ? m.A * (1 - std::cos(m.Omega * t)) / m.Omega : 0.0);
  return rhumb_line(E, phi0, 0.0, chi, s);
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
