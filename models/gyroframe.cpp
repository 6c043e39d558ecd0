#include "gyrobench/models/gyroframe.hpp"
#include "gyrobench/ode/error.hpp"

#include "jet.hpp"

#include <cmath>
#include <stdexcept>

namespace gyro::merkin {

FrameInputs frame_inputs(const Ellipsoid& E, double phi0, const ShipVelocity& v) {
  // Jets in t along the motion: φ' = v_N/R2 (2.6), φ'' from it; v_E, v_N with two derivatives.
  const double r2v = R2(E, phi0);
  const double p1 = v.vN / r2v;
  const double p2 = v.vN1 / r2v - v.vN * dR2_dphi(E, phi0) * p1 / (r2v * r2v);
  const Jet phi{phi0, p1, p2}, vE{v.vE, v.vE1, v.vE2}, vN{v.vN, v.vN1, v.vN2};
  const Jet s = sin(phi), c = cos(phi), t = s / c;
  const Jet w = 1.0 + (-E.e2) * (s * s);
  const Jet r1 = E.a * pow_m(w, -0.5), r2 = (E.a * (1 - E.e2)) * pow_m(w, -1.5);  // (2.3)
  const Jet Vx = vE + E.U * (r1 * c), Vy = vN;                                    // (2.5)
  const Jet th = atan2(r1 * Vy, r2 * Vx);                                         // (3.1)
  // w* (2.10) as first-order information: values and first derivatives (jets).  Its ξ, η
  // parts need v' as a jet: (v', v'') — the third derivative is not needed for d/dt.
  const Jet vE1{v.vE1, v.vE2, 0}, vN1{v.vN1, v.vN2, 0};
  const Jet wxi = vE1 - vE * vN * t / r1 - (2 * E.U) * (vN * s);
  const Jet weta = vN1 + vE * vE * t / r1 + (2 * E.U) * (vE * s);
  const Jet wzeta = -(vE * vE / r1) - vN * vN / r2 - (2 * E.U) * (vE * c);
  const Jet ct = cos(th), st = sin(th);
  const Jet wx = wxi * ct + weta * st, wy = -(wxi * st) + weta * ct;
  // Frame rate (2.7) and the x°y°z° rates (3.6): ω1 = |horizontal part|, ω = u_ζ + ϑ'.
  const Jet uz = Vx * t / r1;
  FrameInputs in;
  in.wx = wx.v;
  in.wy = wy.v;
  in.wz = wzeta.v;
  in.wy_dot = wy.d;
  in.omega1 = std::hypot(Vy.v / r2.v, Vx.v / r1.v);
  in.omega = uz.v + th.d;
  in.omega_dot = uz.d + th.dd;
  return in;
}

double merkin_cos_eps(const Gyroframe& G, const FrameInputs& in) {
  return G.ml * in.wy / (2 * G.B * in.omega);  // (5.3) with M'_x = 0
}

Problem<6> make_gyroframe_problem(const Ellipsoid& E, const Gyroframe& G, ShipMotion motion, const State<6>& x0,
                                  std::vector<double> times) {
  if (!(G.B > 0) || !(G.ml > 0)) throw InputError("gyroframe: B and ml must be > 0");
  Problem<6> pr;
  pr.rhs = [E, G, motion](const State<6>& x, State<6>& dx, double t) {
    const double al = x[0], be = x[1], ga = x[2], ep = x[3], phi = x[4];
    const ShipVelocity v = motion(t);
    const FrameInputs in = frame_inputs(E, phi, v);
    const double sa = std::sin(al), ca = std::cos(al), sb = std::sin(be), cb = std::cos(be);
    const double sg = std::sin(ga), cg = std::cos(ga), se = std::sin(ep), ce = std::cos(ep);
    double Mx = 0, My = 0, Mz = 0, N = 0;
    if (G.moments == Moments::merkin) {
      // (5.3): M'_x = 0, M'_z = 0, M'_y = d/dt[ml w*_y/ω] − ml w*_x, N = −2B ω1 sin ε.
      My = G.ml * (in.wy_dot * in.omega - in.wy * in.omega_dot) / (in.omega * in.omega) - G.ml * in.wx;
      N = -2 * G.B * in.omega1 * se;
    } else {
      // (5.4): M'_y = 0, N = −4B² sin ε cos ε / (R ml).
      N = -4 * G.B * G.B * se * ce / (G.R_sphere * G.ml);
    }
    const double g = E.g;
    // Merkin (5.1), right-hand sides
    const double Ra_rhs = G.ml * (-in.wx * sa * cb + in.wy * ca * cb + (g + in.wz) * sb) - Mx;
    const double Rb_rhs =
        G.ml * (in.wx * (ca * cg - sa * sb * sg) + in.wy * (sa * cg + ca * sb * sg) - (g + in.wz) * cb * sg) + My;
    // The first and third equations are linear in P = α' + ω and Q = β'.
    const double twoBc = 2 * G.B * ce, twoBs = 2 * G.B * se;
    const double Ra = Ra_rhs / twoBc - in.omega1 * (sa * sg - ca * sb * cg);
    const double Rc = Mz / twoBc - in.omega1 * (sa * cg + ca * sb * sg);
    const double P = (Ra * cg - Rc * sg) / cb;
    dx[0] = P - in.omega;
    dx[1] = Ra * sg + Rc * cg;
    dx[2] = -N / twoBs - P * sb - in.omega1 * ca * cb;  // fourth equation
    dx[3] = -Rb_rhs / twoBs;                            // second: d(2B cos ε)/dt = −2B sin ε ε'
    dx[4] = v.vN / R2(E, phi);                          // (2.6)
    dx[5] = v.vE / (R1(E, phi) * std::cos(phi));
  };
  pr.lti_absent_reason = "(5.1) is nonlinear";
  pr.x0 = x0;
  pr.times = std::move(times);
  return pr;
}

}  // namespace gyro::merkin
