// Merkin (1963) §1 and §4: gravity on the ellipsoidal Earth.
//
//   m1-deflection    (1.6) against the exact angle between gravity and attraction; the gyrocompass
//                    of Schuler's period (models/gyrocompass.hpp): its equilibrium tilt against (1.6)
//   m4-force-ratio   §4: Q_x : Q'_x ≈ 2 for v_E = 0, v_N = const
// Both run the meridian transit from the equator to 85° (v_E = 0, v_N const; tracks.hpp): the
// motion of §4, and a sweep over latitude for (1.6).
#include "geographiclib_reference.hpp"
#include "gyrobench/cases/merkin.hpp"
#include "gyrobench/cases/merkin/case_common.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/problem_case.hpp"
#include "tracks.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/ellipsoid.hpp"
#include "gyrobench/models/gyrocompass.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <random>

namespace gyro {

namespace {

using namespace merkin;
using namespace merkin_tracks;
using constants::deg;

// ---- m1: the gyrocompass of Schuler's period (models/gyrocompass.hpp), its tilt against (1.6) ---
namespace gc = gyrocompass;

gc::Params tuned(const Ellipsoid& E, double phi, bool approximate = false) {
  return {.U = E.U, .phi = phi, .lP_over_H = gc::schuler_pendulosity(E.U, phi, E.g, R1(E, phi), approximate)};
}

std::vector<ClaimRecord> gyrocompass_claims(const ParamMap& v) {
  const Ellipsoid E = case_ellipsoid(v);
  // The equilibrium tilt beta* against (1.6) at 5, 10, ..., 85 deg.  Both are R1 U^2 sin phi
  // cos phi / g in exact arithmetic, reached by different roundings (K's sum, the division):
  // a few units of 1e-16.
  double worst = 0, approx_least = 1;
  for (int d = 5; d <= 85; d += 5) {
    const double phi = d * deg, nu = deflection_16(E, phi);
    worst = std::max(worst, std::abs(gc::equilibrium(tuned(E, phi))[1] - nu) / nu);
    if (d <= 60) approx_least = std::min(approx_least, std::abs(gc::equilibrium(tuned(E, phi, true))[1] - nu) / nu);
  }
  const std::string truth =
      "the pendulous gyrocompass's equilibrium tilt beta* = U sin phi / K (Resal's theorem, linear), "
      "tuned to omega^2 = g/R1 on its own frequency, 5-85 deg";
  std::vector<ClaimRecord> out;
  out.push_back(check_claim({.claim = "schuler-gyrocompass",
                             .source = merkin_1963({cite::sec(1), cite::eq(1, 6)}),
                             .statement = "a gyrocompass with Schuler's period shows beta_r on a fixed base exactly "
                                          "equal to the right side of (1.6), R1 U^2 sin 2phi / 2g",
                             .truth = truth},
                            {.printed = "exactly (1.6)",
                             .measured = worst,
                             .bound = 1e-14,
                             .computed = fmt::format("max relative difference {:.1e}", worst)}));
  // The control: tuned on lP/H alone (omega^2 = lP U cos phi / H = g/R1, the U cos phi in K left
  // out), beta* = (1.6) / (1 + R1 U^2 cos^2 phi / g): 3.4e-3 cos^2 phi off, at least 8.6e-4 to 60
  // deg, so the check above can fail.
  out.push_back(observation_claim(
      {.claim = "schuler-gyrocompass-approximate-tuning",
       .statement = "tuned on lP/H alone (Schuler's period without the U cos phi in K), beta* differs from (1.6) "
                    "by R1 U^2 cos^2 phi / g relative",
       .truth = truth + ", the approximate tuning, 5-60 deg"},
      {.measured = approx_least,
       .bound = 1e-4,
       .computed = fmt::format("least relative difference {:.2e}", approx_least),
       .at_least = true}));
  for (ClaimRecord& c : out) c.system = kSystemGyrocompass;
  return out;
}

// ---- m1: deflection of gravity from attraction ----------------------------------------------
std::vector<ClaimRecord> deflection_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  const Ellipsoid E = merkin_ellipsoid();
  double best = 0, at = 0;
  for (double phi = 0; phi <= 90 * deg; phi += 0.01 * deg) {
    const double d = deflection_exact(E, phi);
    if (d > best) {
      best = d;
      at = phi;
    }
  }
  ClaimRecord c = number_claim(
      {.claim = "max-deflection",
       .source = merkin_1963({cite::sec(1)}),
       .statement = "the angle nu between the vertical and the pseudo-vertical reaches almost 6'",
       .truth = "the exact angle between gravity and attraction, 0-90 deg"},
      {.printed = "6",
       .computed = best / constants::arcmin,
       .reading = Reading::almost,
       .unit = "'",
       .detail = fmt::format("max {:.3f}' at {:.2f} deg (exact); (1.6) gives {:.3f}' at 45 deg",
                             best / constants::arcmin, at / deg, deflection_16(E, 45 * deg) / constants::arcmin)});
  out.push_back(c);
  // GeographicLib's normal gravity, the second reference of (1.3)'s angle: on Merkin's ellipsoid
  // (with WGS84's mass constant and rate: Merkin prints neither) and on WGS84.
  {
    namespace gl = merkin_geographiclib;
    const auto m = gl::normal_gravity_deflection(E, gl::wgs84_GM());
    const auto w = gl::normal_gravity_deflection(wgs84(), gl::wgs84_GM());
    const double worst = std::max(m.residual, w.residual);
    // The angle between two vectors of ~9.8 m/s^2 that differ by the centrifugal term (3.4e-2): the
    // cross product's components each carry a rounding of 1.1e-16 of |gamma||Gamma|, so the angle
    // is known to a few 1e-16 rad, absolute (relative to the angle it is 1e-12 at 1 deg, where the
    // angle is 1e-4 rad); 1e-14 rad allows 45 roundings.
    ClaimRecord g = check_claim(
        {.claim = "deflection-geographiclib",
         .source = merkin_1963({cite::eq(1, 3)}),
         .statement = "(1.3): the attraction is gravity plus the centrifugal term m w_e: the angle between them",
         .truth = gl::version() +
                  ": NormalGravity's U (gravity) against V0 (attraction) on the surface, 1-89 deg, Merkin's "
                  "ellipsoid and WGS84; (1.3)'s exact angle with g the normal gravity there"},
        {.printed = "(1.3)",
         .measured = worst,
         .bound = 1e-14,
         .computed =
             fmt::format("max difference {:.1e} rad; GeographicLib's largest angle {:.3f}' at {:.2f} "
                         "deg (Merkin's ellipsoid), {:.3f}' at {:.2f} deg (WGS84)",
                         worst, m.largest / constants::arcmin, m.at / deg, w.largest / constants::arcmin, w.at / deg)});
    g.detail += "; " + g.computed;
    out.push_back(g);
  }
  // (1.6) keeps the first order in ε = U² R1 / g ≈ 3.4e-3: tan ν = ε s c/(1 + ε c²), so the
  // relative error of ν is ε cos²φ + O(ε²): order 1 (ladder in U², at 45 deg).
  out.push_back(ladder_claim({.claim = "first-order",
                              .source = merkin_1963({cite::eq(1, 6)}),
                              .statement = "(1.6): nu = (R1 U^2/2g) sin 2 phi, first order",
                              .truth = "the exact angle"},
                             {.quantity = "nu",
                              .interval = "latitude 45 deg",
                              .parameter = "U^2 R1/g",
                              .expected_order = 1.0,
                              .rungs = halving(R1(E, 45 * deg) * E.U * E.U / E.g),
                              .rung =  // The angle itself: its scale is the exact angle.
                              [&](double eps) {
                                Ellipsoid F = E;
                                F.U = std::sqrt(eps * E.g / R1(E, 45 * deg));
                                return LadderRung{std::abs(deflection_16(F, 45 * deg) - deflection_exact(F, 45 * deg)),
                                                  deflection_exact(F, 45 * deg)};
                              }}));
  // §1: an accelerometer in the pseudo-horizontal plane (perpendicular to the attraction F), at
  // rest on the Earth, reads (1/2) R1 U^2 sin 2 phi.  At rest its specific force is -gravity (g
  // along the true vertical), so it reads g sin nu with nu the exact angle between gravity and
  // attraction; the printed reading is g times (1.6)'s nu: first order in U^2 R1/g, as (1.6).
  out.push_back(ladder_claim(
      {.claim = "accelerometer",
       .source = merkin_1963({cite::sec(1)}),
       .statement = "§1: at rest an accelerometer in the pseudo-horizontal plane reads (1/2) R1 U^2 sin 2 phi",
       .truth = "g sin nu, nu the exact angle between gravity and attraction"},
      {.quantity = "the reading",
       .interval = "latitude 45 deg",
       .parameter = "U^2 R1/g",
       .expected_order = 1.0,
       .rungs = halving(R1(E, 45 * deg) * E.U * E.U / E.g),
       .rung =  // The reading itself: its scale is the exact reading.
       [&](double eps) {
         Ellipsoid F = E;
         F.U = std::sqrt(eps * E.g / R1(E, 45 * deg));
         const double exact = F.g * std::sin(deflection_exact(F, 45 * deg));
         return LadderRung{std::abs(0.5 * R1(F, 45 * deg) * F.U * F.U * std::sin(90 * deg) - exact), exact};
       }}));
  // §1: "for a gyrocompass of Schuler's period beta_r on a fixed base is exactly (1.6)".
  for (ClaimRecord& claim : gyrocompass_claims(v)) out.push_back(std::move(claim));
  return out;
}

std::vector<Figure> deflection_figures(const ParamMap&) {
  const Ellipsoid E = merkin_ellipsoid();
  Figure f{"deflection",
           "Deflection of gravity from attraction against latitude (Merkin ellipsoid)",
           "latitude [deg]",
           "nu [arcmin]",
           false,
           false,
           {}};
  Series a, b;
  a.label = "(1.6), first order";
  b.label = "exact: atan2(U^2 R1 sin phi cos phi, g + U^2 R1 cos^2 phi)";
  for (double lat = 0; lat <= 90.001; lat += 0.5) {
    a.x.push_back(lat);
    a.y.push_back(deflection_16(E, lat * deg) / constants::arcmin);
    b.x.push_back(lat);
    b.y.push_back(deflection_exact(E, lat * deg) / constants::arcmin);
  }
  f.series = {a, b};
  return {f};
}

// ---- m4: Q_x : Q'_x ----------------------------------------------------------------------------
// Exact: Q_x° = −m w*·x̂°, x̂° along (cos ϑ, sin ϑ) with tan ϑ = R1 V_η/(R2 V_ξ) (3.1); Q'_x° =
// −m dV/dt with V = |(V_ξ, V_η)|, dV_ξ/dt = −U sin φ v_N (2.4), dV_η/dt = v_N' = 0.
double force_ratio(const Ellipsoid& E, double phi, double vN) {
  const Motion m{phi, 0.0, vN, 0.0, 0.0};
  const Vec3 w = accel_star_210(E, m);
  const double th = std::atan2(R1(E, phi) * vN, R2(E, phi) * R1(E, phi) * E.U * std::cos(phi));
  const double wx = w[0] * std::cos(th) + w[1] * std::sin(th);
  const double Vx = R1(E, phi) * E.U * std::cos(phi), V = std::hypot(Vx, vN);
  const double Vdot = Vx * (-E.U * std::sin(phi) * vN) / V;
  return wx / Vdot;
}

// §4: "at comparatively small speeds (e.g. v <= 50 knots) v^2/R1 < V^2/R1 << g", over every
// course at 50 knots and latitudes 0-85 deg (V of (2.5): V_xi = v_E + R1 U cos phi, V_eta = v_N).
// "<<" read as below a tenth (one order of magnitude; verification-rules.md, rule (b)).
std::array<ClaimRecord, 3> small_speeds_claims(const Ellipsoid& E) {
  const double v = 50 * constants::knot;
  double largest = 0, fails_above = 90, qz = 0;
  int points = 0, fails = 0;
  for (int lat = 0; lat <= 85; ++lat)
    for (int course = 0; course < 360; ++course, ++points) {
      const double phi = lat * deg, chi = course * deg, r1 = R1(E, phi);
      const double Vxi = v * std::sin(chi) + r1 * E.U * std::cos(phi), Veta = v * std::cos(chi);
      const double V2 = Vxi * Vxi + Veta * Veta;
      largest = std::max(largest, V2 / (r1 * E.g));
      // Q_z = -m (g + w*_z) (4.1) against Q'_z = -(F - m V^2/R1) (4.2), F the attraction
      // P + m w_e of (1.3), per unit mass and over g.
      const double s = std::sin(phi), c = std::cos(phi), u2 = E.U * E.U * r1;
      const double F = std::hypot(E.g + u2 * c * c, u2 * s * c);
      const Vec3 w = accel_star_210(E, Motion{phi, v * std::sin(chi), v * std::cos(chi), 0.0, 0.0});
      qz = std::max(qz, std::abs((E.g + w[2]) - (F - V2 / r1)) / E.g);
      if (!(v * v < V2)) {
        ++fails;
        fails_above = std::min(fails_above, static_cast<double>(lat));
      }
    }
  ClaimRecord much = check_claim({.claim = "50-knots-much-less",
                                  .source = merkin_1963({cite::sec(4)}),
                                  .statement = "V^2/R1 << g at comparatively small speeds (v <= 50 knots)",
                                  .truth = "V of (2.5) over every course at 50 knots, 0-85 deg"},
                                 {.printed = "V^2/R1 << g",
                                  .measured = largest,
                                  .bound = 0.1,
                                  .computed = fmt::format("largest V^2/(R1 g) = {:.2e}", largest)});
  much.rule = ClaimRule::printed_number;
  much.detail = much.computed + " (<< read as below a tenth)";
  // v^2 < V^2 is (v_E + c)^2 + v_N^2 > v_E^2 + v_N^2, c = R1 U cos phi: it fails on a westward
  // course with |v_E| > c/2, which at 50 knots happens where R1 U cos phi < 2 v.
  double limit = 80 * deg;  // the latitude where R1 U cos phi = 2v, by fixed-point iteration
  for (int i = 0; i < 20; ++i) limit = std::acos(2 * v / (R1(E, limit) * E.U));
  limit /= deg;
  ClaimRecord below = check_claim(
      {.claim = "50-knots-v-below-V",
       .source = merkin_1963({cite::sec(4)}),
       .statement = "v^2/R1 < V^2/R1 at comparatively small speeds (v <= 50 knots)",
       .truth = "V of (2.5) over every course at 50 knots, 0-85 deg"},
      {.printed = "v^2/R1 < V^2/R1",
       .measured = static_cast<double>(fails),
       .bound = 0,
       .computed = fails ? fmt::format("fails at {} of {} (latitude, course) points, from {:.0f} deg on westward "
                                       "courses (|v_E| > R1 U cos phi/2: above about {:.1f} deg at 50 knots)",
                                       fails, points, fails_above, limit)
                         : fmt::format("holds at all {} points", points)});
  below.detail = below.computed;
  ClaimRecord vertical = check_claim(
      {.claim = "50-knots-Qz",
       .source = merkin_1963({cite::eqs(4, 1, 2)}),
       .statement = "Q_z of (4.1) differs little from Q'_z of (4.2) at comparatively small speeds (v <= 50 knots)",
       .truth = "(4.1) with w* of (2.10), (4.2) with F of (1.3), every course at 50 knots, 0-85 deg"},
      {.printed = "Q_z ~ Q'_z",
       .measured = qz,
       .bound = 0.1,
       .computed = fmt::format("largest |Q_z - Q'_z| / mg = {:.2e}", qz)});
  vertical.rule = ClaimRule::printed_number;
  vertical.detail = vertical.computed + " (differs little read as below a tenth)";
  return {much, below, vertical};
}

std::vector<ClaimRecord> force_claims(const ParamMap& v) {
  const Ellipsoid E = merkin_ellipsoid();
  double lo = 1e9, hi = -1e9;
  for (double lat = 5; lat <= 85.001; lat += 1) {
    const double r = force_ratio(E, lat * deg, v.at("vN"));
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  ClaimRecord c = number_claim({.claim = "ratio-2",
                                .source = merkin_1963({cite::sec(4)}),
                                .statement = "Q_x : Q'_x ~ 2 for v_E = 0, v_N = const",
                                .truth = "exact w* of (2.10) on the exact x° axis (3.1) against -m dV/dt, 5-85 deg"},
                               {.printed = "2",
                                .computed = std::abs(lo - 2) > std::abs(hi - 2) ? lo : hi,  // the worse end
                                .reading = Reading::about,
                                .unit = "",
                                .detail = fmt::format("the ratio lies in [{:.5f}, {:.5f}] over 5-85 deg", lo, hi) +
                                          fmt::format(" at v_N = {:.3g} m/s", v.at("vN"))});
  const auto small = small_speeds_claims(E);
  return {c, small[0], small[1], small[2]};
}

std::vector<Figure> force_figures(const ParamMap& v) {
  const Ellipsoid E = merkin_ellipsoid();
  Figure f{"ratio",
           "Merkin §4: Q_x / Q'_x against latitude (v_E = 0, v_N const)",
           "latitude [deg]",
           "Q_x / Q'_x",
           false,
           false,
           {}};
  for (double vN : {5.0, v.at("vN"), 25.0}) {
    Series s;
    s.label = fmt::format("v_N = {:.3g} m/s", vN);
    for (double lat = 2; lat <= 88.001; lat += 1) {
      s.x.push_back(lat);
      s.y.push_back(force_ratio(E, lat * deg, vN));
    }
    f.series.push_back(s);
  }
  return {f};
}

}  // namespace

void register_merkin_gravity_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"m1-deflection", "The angle between gravity and attraction (the pseudo-vertical)", "Merkin (1963)", "§1",
               merkin_1963({cite::eq(1, 3), cite::eq(1, 6)}), CaseKind::asymptotic,
               "the run: a meridian transit by (2.6); the claims: (1.6) against the exact angle", kSystemEllipsoid},
      meridian_params(), meridian_run, deflection_claims, deflection_figures));
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"m4-force-ratio", "True against pseudo-horizontal forces: Q_x : Q'_x", "Merkin (1963)", "§4",
               merkin_1963({cite::eqs(4, 1, 2)}), CaseKind::asymptotic,
               "the run: the meridian transit of §4 (v_E = 0, v_N const); the claims: the exact ratio, and the "
               "components at 50 knots",
               kSystemEllipsoid},
      meridian_params(), meridian_run, force_claims, force_figures));
}

}  // namespace gyro
