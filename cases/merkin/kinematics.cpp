// Merkin (1963) §2–§3: the ellipsoidal Earth's kinematics.
//
//   m2-kinematics    (2.6) along seeded piecewise rhumb-line manoeuvres (one to 85°); reference:
//                    the exact rhumb line (meridian arc and isometric latitude); claims: (2.8),
//                    (2.9), (2.10) against the second derivative of the inertial position
//                    (independent of them), (2.4), (2.7), the WGS84 radii, and (3.10) on a sphere
//   m3-first-order   the μ-expansions (2.13), (2.14), (3.2), (3.3), (3.7): error O(μ²)
// The run of m3 is a meridian transit from the equator to 85° (tracks.hpp); §1 and §4 are
// gravity.cpp.
#include "geographiclib_reference.hpp"
#include "gyrobench/cases/merkin.hpp"
#include "gyrobench/cases/merkin/case_common.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/problem_case.hpp"
#include "tracks.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/ellipsoid.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <random>

namespace gyro {

namespace {

using namespace merkin;
using namespace merkin_tracks;
using constants::deg;

double rel3(const Vec3& a, const Vec3& b) {
  const double d = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), m = std::hypot(b[0], b[1], b[2]);
  return d / m;
}

// (3.10): on a sphere the absolute acceleration along x° (the absolute velocity V), y° and z° is
// V', omega0 V (3.8) and −V²/R exactly.  Against the second derivative of the inertial position
// on the sphere (e² = 0), along seeded manoeuvres, each projected on x° = V/|V|.
ClaimRecord sphere_claim(const ParamMap& v) {
  const Ellipsoid E0 = case_ellipsoid(v);
  const Ellipsoid S{E0.a, 0.0, 0.0, E0.U, E0.g};
  const double R = S.a;
  double worst = 0;
  for (int k = 0; k < 4; ++k) {
    const Track tr = random_track(static_cast<unsigned>(v.at("seed")) + 17u * static_cast<unsigned>(k), 5,
                                  (k * 20.0 - 30) * deg, false, S);
    for (int i = 0; i <= 200; ++i) {
      const Motion m = tr.motion(15000.0 * i / 200);
      const double Vx = m.vE + R * S.U * std::cos(m.phi), Vy = m.vN, V = std::hypot(Vx, Vy);
      const double phi_dot = m.vN / R, Vx_dot = m.vE_dot - R * S.U * std::sin(m.phi) * phi_dot, Vy_dot = m.vN_dot;
      const double theta0_dot = (Vx * Vy_dot - Vx_dot * Vy) / (V * V);        // (3.5)
      const double omega0 = theta0_dot + Vx / R * std::tan(m.phi);            // (3.8)
      const Vec3 w{(Vx * Vx_dot + Vy * Vy_dot) / V, omega0 * V, -V * V / R};  // (3.10)
      const Vec3 g = accel_geometric(S, m, true);
      const Vec3 proj{(g[0] * Vx + g[1] * Vy) / V, (-g[0] * Vy + g[1] * Vx) / V, g[2]};
      worst = std::max(worst, rel3(w, proj));
    }
  }
  // Accelerations ~V²/R ~ 3e-2 m/s² from positions ~6e6 m by second-order jets: ~1e-12 relative.
  return check_claim({.claim = "sphere-3.10",
                      .source = merkin_1963({cite::eq(3, 10)}),
                      .statement = "(3.10): on a spherical Earth the full acceleration is V' along x°, omega0 V "
                                   "along y°, -V^2/R along z°, exactly",
                      .truth = "the inertial position on the rotating sphere (e^2 = 0) differentiated twice, "
                               "projected on x° along the absolute velocity; 4 seeded manoeuvres"},
                     {.printed = "(3.10)",
                      .measured = worst,
                      .bound = 1e-9,
                      .computed = fmt::format("max relative difference {:.1e}", worst)});
}

std::vector<ClaimRecord> kinematics_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  double d29 = 0, d28 = 0, d210 = 0, dmax_lat = 0;
  for (int k = 0; k < 6; ++k) {
    const bool high = k == 5;
    const Track tr = random_track(static_cast<unsigned>(v.at("seed")) + 31u * static_cast<unsigned>(k), 5,
                                  high ? 60 * deg : (k * 12.0 - 20) * deg, high, case_ellipsoid(v));
    const double T = 5 * 3000;
    for (int i = 0; i <= 200; ++i) {
      const Motion m = tr.motion(T * i / 200);
      dmax_lat = std::max(dmax_lat, std::abs(m.phi));
      const Vec3 geo = accel_geometric(tr.E, m, true), geo_star = accel_geometric(tr.E, m, false);
      d29 = std::max(d29, rel3(accel_29(tr.E, m), geo));
      d28 = std::max(d28, rel3(accel_28(tr.E, m), geo));
      d210 = std::max(d210, rel3(accel_star_210(tr.E, m), geo_star));
    }
  }
  const std::string truth =
      "the inertial position on the rotating ellipsoid differentiated twice (second-order jets), "
      "projected on east-north-up; 6 seeded manoeuvres, one to " +
      fmt::format("{:.1f} deg", dmax_lat / deg);
  // Rounding: accelerations ~1e-2 m/s² built from terms ~U²R ~ 3e-2 with R ~ 6e6 m: 1e-12 relative;
  // the bound is 1e-9.
  out.push_back(check_claim({.claim = "accel-2.9",
                             .source = merkin_1963({cite::eq(2, 9)}),
                             .statement = "(2.9): the inertial acceleration of a point moving on the ellipsoid",
                             .truth = truth},
                            {.printed = "(2.9)",
                             .measured = d29,
                             .bound = 1e-9,
                             .computed = fmt::format("max relative difference {:.1e}", d29)}));
  out.push_back(check_claim({.claim = "accel-2.8",
                             .source = merkin_1963({cite::eq(2, 8)}),
                             .statement = "(2.8): the same in terms of V (the text drops the capitals)",
                             .truth = truth},
                            {.printed = "(2.8)",
                             .measured = d28,
                             .bound = 1e-9,
                             .computed = fmt::format("max relative difference {:.1e}", d28)}));
  out.push_back(check_claim({.claim = "accel-2.10",
                             .source = merkin_1963({cite::eq(2, 10)}),
                             .statement = "(2.10): w* = relative + Coriolis acceleration",
                             .truth = truth + ", U^2 part removed"},
                            {.printed = "(2.10)",
                             .measured = d210,
                             .bound = 1e-9,
                             .computed = fmt::format("max relative difference {:.1e}", d210)}));
  {
    const Ellipsoid E = merkin_ellipsoid();
    double d = 0;
    for (double phi = 0; phi < 89.5 * deg; phi += deg)
      d = std::max(d, std::abs(dR1cos_dphi(E, phi) + R2(E, phi) * std::sin(phi)) / E.a);
    out.push_back(check_claim({.claim = "identity-2.4",
                               .source = merkin_1963({cite::eq(2, 4)}),
                               .statement = "(2.4): d(R1 cos phi)/d phi = -R2 sin phi",
                               .truth = "the derivative of (2.3) taken directly, 0-89 deg"},
                              {.printed = "(2.4)",
                               .measured = d,
                               .bound = 1e-14,
                               .computed = fmt::format("max difference / a = {:.1e}", d)}));
  }
  {
    const Ellipsoid W = wgs84();
    out.push_back(number_claim({.claim = "wgs84-meridian-50",
                                .source = outside_source("WGS84 test value (open INS library)"),
                                .statement = "meridian radius R2 at 50 deg = 6372955.9257 m",
                                .truth = "(2.3) with WGS84"},
                               {.printed = "6372955.9257", .computed = R2(W, 50 * deg), .unit = " m"}));
    out.push_back(number_claim({.claim = "wgs84-prime-vertical-50",
                                .source = outside_source("WGS84 test value (open INS library)"),
                                .statement = "prime-vertical radius R1 at 50 deg = 6390702.0442 m",
                                .truth = "(2.3) with WGS84"},
                               {.printed = "6390702.0442", .computed = R1(W, 50 * deg), .unit = " m"}));
  }
  // GeographicLib, the second reference of the ellipsoid: (2.3)'s radii on Merkin's ellipsoid and
  // on WGS84, and the closed form of (2.6) along the case's voyage against its rhumb lines.
  {
    namespace gl = merkin_geographiclib;
    const double radii = std::max(gl::radii_residual(merkin_ellipsoid()), gl::radii_residual(wgs84()));
    // Both evaluate a/sqrt(1 - e^2 sin^2 phi) and its 3/2 power, GeographicLib from f rather than
    // e^2: a few roundings of 1.1e-16 each, and the 3/2 power triples one: 1e-14 allows 45.
    out.push_back(
        check_claim({.claim = "radii-geographiclib",
                     .source = merkin_1963({cite::eq(2, 3)}),
                     .statement = "(2.3): R1 (prime vertical) and R2 (meridian) of the ellipsoid",
                     .truth = gl::version() + ": Ellipsoid's TransverseCurvatureRadius and MeridionalCurvatureRadius, "
                                              "Merkin's ellipsoid and WGS84, 0-89.5 deg"},
                    {.printed = "(2.3)",
                     .measured = radii,
                     .bound = 1e-14,
                     .computed = fmt::format("max relative difference {:.1e}", radii)}));
    const Track tr = random_track(static_cast<unsigned>(v.at("seed")), static_cast<int>(v.at("legs")),
                                  v.at("lat0_deg") * deg, false, case_ellipsoid(v));
    const double T = v.at("T"), worst = gl::rhumb_residual_m(tr, T, 400);
    // Both to rounding: positions of ~6.4e6 m carry 1e-9 m per rounding; the meridian arc (32-node
    // Gauss-Legendre) and its Newton inverse add some tens: 1e-6 m is a thousand roundings.
    out.push_back(check_claim(
        {.claim = "rates-geographiclib",
         .source = merkin_1963({cite::eq(2, 6)}),
         .statement = "(2.6): phi' = v_N/R2, lambda' = v_E/(R1 cos phi) along a voyage",
         .truth = gl::version() + ": Rhumb (exact) leg by leg along the case's voyage, against the closed form"},
        {.printed = "(2.6)",
         .measured = worst,
         .bound = 1e-6,
         .computed = fmt::format("max distance {:.1e} m over {:.0f} s", worst, T)}));
  }
  out.push_back(sphere_claim(v));
  return out;
}

// ---- m3: first-order expansions --------------------------------------------------------------
std::vector<ClaimRecord> first_order_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  const Ellipsoid E0 = merkin_ellipsoid();
  Motion m{0, v.at("vE"), v.at("vN"), v.at("vE_dot"), v.at("vN_dot")};
  // Each quantity is judged on its own scale, its exact value at the motion and latitude (the
  // quantity the expansion describes; a larger neighbour's, |V| for V_y or |w*| for w_x, would
  // hide its error).  Expected order relative to that scale: an expansion that keeps the first
  // order in mu leaves O(mu^2) of an O(1) quantity — order 2 — but mu-dot is itself O(mu)
  // ((2.14): -2 mu (V_y/R1) tg phi) and so is V_y ((3.3): -mu V_x V_y/V, the velocity across y°,
  // which (3.2) turns along the horizontal frame rate: its first-order form is its leading term),
  // so their O(mu^2) remainders are O(mu) of them: order 1; (3.9) keeps no mu term: order 1.
  struct Q {
    const char* name;
    EquationNumber eq;
    std::function<double(const FirstOrder&)> get;
    double expected;
  };
  const std::vector<Q> qs = {
      {"R1/R2", {2, 14}, [](const FirstOrder& f) { return f.R1_over_R2; }, 2.0},
      {"mu-dot", {2, 14}, [](const FirstOrder& f) { return f.mu_dot; }, 1.0},
      {"tan-theta", {3, 2}, [](const FirstOrder& f) { return f.tan_theta; }, 2.0},
      {"sin-theta", {3, 2}, [](const FirstOrder& f) { return f.sin_theta; }, 2.0},
      {"cos-theta", {3, 2}, [](const FirstOrder& f) { return f.cos_theta; }, 2.0},
      {"V-x", {3, 3}, [](const FirstOrder& f) { return f.Vx; }, 2.0},
      {"V-y", {3, 3}, [](const FirstOrder& f) { return f.Vy; }, 1.0},
      {"omega1", {3, 7}, [](const FirstOrder& f) { return f.omega1; }, 2.0},
      {"omega", {3, 7}, [](const FirstOrder& f) { return f.omega; }, 2.0},
      {"w-zeta", {2, 13}, [](const FirstOrder& f) { return f.w_zeta; }, 2.0},
      {"w-x", {3, 4}, [](const FirstOrder& f) { return f.w_x; }, 2.0},
      {"w-y", {3, 4}, [](const FirstOrder& f) { return f.w_y; }, 2.0},
      {"w-x-3.9", {3, 9}, [](const FirstOrder& f) { return f.w_x9; }, 1.0},
      {"w-y-3.9", {3, 9}, [](const FirstOrder& f) { return f.w_y9; }, 1.0},
      {"w-z-3.9", {3, 9}, [](const FirstOrder& f) { return f.w_z9; }, 1.0},
  };
  // The ladder scales e² (and so μ) by 1/2 per rung at fixed latitude and motion.
  for (const Q& q : qs) {
    const double expected = q.expected;
    double worst_phi = 0, worst_obs = expected;
    ClaimRecord keep;
    bool first = true;
    for (double lat : {10.0, 40.0, 70.0}) {
      m.phi = lat * deg;
      ClaimRecord c = ladder_claim(
          {.claim = std::string(q.name),
           .source = merkin_1963({cite::eq(q.eq.section, q.eq.number)}),
           .statement = equation_text(q.eq) +
                        (q.eq != EquationNumber{3, 9} ? ": first-order form of " : ": zeroth-order form of ") + q.name +
                        " in mu = e^2 cos^2 phi",
           .truth = "the exact expression on the ellipsoid"},
          {.quantity = q.name,
           .interval = fmt::format("latitude {:.0f} deg", lat),
           .parameter = "mu",
           .expected_order = expected,
           .rungs = halving(mu_of(E0, m.phi)),
           .rung = [&](double mu) {
             Ellipsoid E = E0;
             E.e2 = mu / (std::cos(m.phi) * std::cos(m.phi));
             const double exact = q.get(exact_counterparts(E, m));
             if (exact == 0)
               throw CaseInputError(
                   fmt::format("m3-first-order: {} is 0 at this motion and latitude {:.0f} deg: its "
                               "expansion has no scale to be judged on (give another vE, vN)",
                               q.name, m.phi / deg));
             return LadderRung{std::abs(q.get(first_order(E, m)) - exact), std::abs(exact)};
           }});
      if (first || (c.observed_order && std::abs(*c.observed_order - expected) > std::abs(worst_obs - expected)) ||
          (!claim_holds(c) && claim_holds(keep))) {
        keep = c;
        worst_obs = c.observed_order.value_or(0);
        worst_phi = lat;
        first = false;
      }
    }
    keep.detail +=
        fmt::format(" (the latitude furthest from order {:.0f} of 10, 40, 70 deg: {:.0f} deg)", expected, worst_phi);
    out.push_back(keep);
  }
  // (2.13)'s w*_xi = V_xi' - V_xi V_eta tg phi/R1 and w*_eta = V_eta' + V*_xi^2 tg phi/R1 ("to first
  // order in mu"): with V_xi = v_E + R1 U cos phi, V_xi' = v_E' - U v_N sin phi by (2.4), and
  // V*_xi^2 of (2.11), both are (2.10) exactly — no mu term is dropped.  Measured against (2.10) at
  // three latitudes on the ellipsoid itself, relative to |w*| (the horizontal specific force).
  {
    double worst = 0;
    for (double lat : {10.0, 40.0, 70.0}) {
      Motion mm = m;
      mm.phi = lat * deg;
      const double r1 = R1(E0, mm.phi), r2 = R2(E0, mm.phi), t = std::tan(mm.phi);
      const double Vxi = mm.vE + r1 * E0.U * std::cos(mm.phi), Veta = mm.vN;
      const double Vxi_dot = mm.vE_dot + E0.U * dR1cos_dphi(E0, mm.phi) * mm.vN / r2;
      const double Vstar2 = mm.vE * mm.vE + 2 * r1 * mm.vE * E0.U * std::cos(mm.phi);
      const Vec3 w = accel_star_210(E0, mm);
      const double size = std::hypot(w[0], w[1]);
      worst = std::max({worst, std::abs(Vxi_dot - Vxi * Veta * t / r1 - w[0]) / size,
                        std::abs(mm.vN_dot + Vstar2 * t / r1 - w[1]) / size});
    }
    ClaimRecord c =
        check_claim({.claim = "w-xi-eta-2.13",
                     .source = merkin_1963({cite::eq(2, 13)}),
                     .statement = "(2.13): w*_xi and w*_eta to first order in mu (in terms of V)",
                     .truth = "(2.10) on the ellipsoid at 10, 40, 70 deg"},
                    {.printed = "first order in mu",
                     .measured = worst,
                     .bound = 1e-12,
                     .computed = fmt::format("equal to (2.10) to {:.1e}: exact, not only to first order", worst)});
    c.detail = c.computed;
    out.push_back(c);
  }
  {
    // Merkin works to first order in the flattening alpha = 1/296.3 (his premise: (2.11)-(2.14)
    // keep first-order terms), where e^2 = 2 alpha - alpha^2 is 2 alpha = 0.0067499: the printed
    // bound is that first-order value (to its digits); the exact e^2 is 0.0067385.
    const double mu_max = E0.e2;  // μ at the equator
    const double alpha = 1 / 296.3, first = 2 * alpha;
    ClaimRecord c =
        number_claim({.claim = "mu-range",
                      .source = merkin_1963({cite::sec(3)}),
                      .statement = "0 <= mu <= 0.00675 (mu = 0 at the pole)",
                      .truth = "e^2 = 2 alpha to first order in the flattening alpha = 1/296.3 (the paper's premise)"},
                     {.printed = "0.00675",
                      .computed = first,
                      .unit = "",
                      .detail = fmt::format(
                          "to first order in the flattening (the paper's premise) e^2 = 2 alpha = {:.7f}, the printed "
                          "0.00675; the exact e^2 = 2 alpha - alpha^2 of (2.2) is {:.7f}, {:.2f}% lower",
                          first, mu_max, 100 * (first - mu_max) / first)});
    out.push_back(c);
  }
  {
    // (3.6): the frame's rate has no x° component: the rate of xi eta zeta (2.7) on x°, turned by
    // the exact theta of (3.1) from east towards north, over latitudes and the case's motion.
    // Terms of |u| ~ 1e-6 rad/s: a few roundings of 1e-22; 1e-14 of |u| allows hundreds.
    double worst = 0;
    for (int lat = -80; lat <= 80; lat += 5) {
      Motion q = m;
      q.phi = lat * deg;
      const Vec3 u = frame_rate(E0, q);
      const double Vx = q.vE + R1(E0, q.phi) * E0.U * std::cos(q.phi);
      const double th = std::atan2(R1(E0, q.phi) * q.vN, R2(E0, q.phi) * Vx);
      worst = std::max(worst, std::abs(u[0] * std::cos(th) + u[1] * std::sin(th)) / std::hypot(u[0], u[1]));
    }
    out.push_back(check_claim({.claim = "omega-x-3.6",
                               .source = merkin_1963({cite::eq(3, 6)}),
                               .statement = "(3.6): the frame x°y°z° turns about y° and z° only: omega_e on x° is 0",
                               .truth = "(2.7)'s rate projected on x° of (3.1), -80..80 deg at the case's motion"},
                              {.printed = "omega_ex° = 0",
                               .measured = worst,
                               .bound = 1e-14,
                               .computed = fmt::format("largest |omega_e . x°| / |horizontal rate| = {:.1e}", worst)}));
  }
  return out;
}

// What the paper states of m3-first-order and gyrobench does not measure, each with the
// reason: the audit lists them beside the measured claims (status "not measured").
std::vector<UnmeasuredStatement> m3_first_order_unmeasured() { return {}; }

}  // namespace

void register_merkin_kinematics_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"m2-kinematics",
               "A ship on the ellipsoid: latitude and longitude from (2.6), accelerations (2.8)-(2.10)",
               "Merkin (1963)", "§2", merkin_1963({cite::eqs(2, 3, 10)}), CaseKind::exact,
               "the exact rhumb line per leg (meridian arc inverted by Newton, isometric latitude)", kSystemEllipsoid},
      std::vector<ParamSpec>{{"seed", 3.0, "", "seed of the random manoeuvre", Domain::count, 1e9},
                             {"legs", 5.0, "", "number of rhumb-line legs", Domain::count, 1000},
                             {"lat0_deg", 30.0, "deg", "start latitude", Domain::any},
                             {"T", 20000.0, "s", "end time", Domain::positive},
                             {"n_out", 200.0, "", "number of output intervals", Domain::count},
                             ellipsoid_param()},
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        if (std::abs(v.at("lat0_deg")) > 80) throw CaseInputError("m2-kinematics: |lat0_deg| must be <= 80");
        auto tr = std::make_shared<const Track>(random_track(static_cast<unsigned>(v.at("seed")),
                                                             static_cast<int>(v.at("legs")), v.at("lat0_deg") * deg,
                                                             false, case_ellipsoid(v)));
        // By index: T/50 may be 0 (T = 5e-324), and t += 0 never ends.
        for (int i = 0; i <= 50; ++i)
          if (std::abs(tr->exact(v.at("T") * (i / 50.0))[0]) > 88 * deg)
            throw CaseInputError(
                "m2-kinematics: this manoeuvre comes within 2 deg of a pole, where (2.6) is singular: choose another "
                "seed or T");
        return track_run(tr, v.at("T"), static_cast<int>(v.at("n_out")));
      },
      kinematics_claims));
  out.push_back(with_unmeasured(
      std::make_unique<FunctionCase>(
          CaseInfo{"m3-first-order", "First-order expansions in mu = e^2 cos^2 phi", "Merkin (1963)", "§2-§3",
                   merkin_1963({cite::eqs(2, 11, 14), cite::eqs(3, 1, 9)}), CaseKind::asymptotic,
                   "the run: a meridian transit by (2.6); the claims: each mu-expansion against its exact form",
                   kSystemEllipsoid},
          std::vector<ParamSpec>{
              {"vE", 5.0, "m/s", "east speed of the motion at which the expansions are measured", Domain::any},
              {"vN", 8.0, "m/s", "north speed", Domain::positive},
              {"vE_dot", 0.05, "m/s^2", "east acceleration (enters V' and theta0' of (3.4), (3.5))", Domain::any},
              {"vN_dot", -0.03, "m/s^2", "north acceleration", Domain::any},
              {"T", 0.0, "s", "end time (0: the transit to 85 deg)", Domain::nonnegative},
              {"n_out", 200.0, "", "number of output intervals", Domain::count}},
          meridian_run, first_order_claims),
      m3_first_order_unmeasured()));
}

}  // namespace gyro
