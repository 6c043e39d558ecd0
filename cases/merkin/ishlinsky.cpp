// Merkin (1963) §5: Ishlinsky's gyroframe (5.1) with Ishlinsky's moments (5.4), made for a
// sphere, on the ellipsoidal Earth.
//
//   m5-gyroframe-ishlinsky   the pseudo-horizon: tilt against ν of (1.6)
#include "gyrobench/cases/merkin.hpp"
#include "gyrobench/cases/merkin/gyroframe_case.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/problem_case.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/gyroframe.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace gyro {

namespace {

using namespace merkin;
using namespace gyroframe_case;
using constants::deg;

std::vector<ClaimRecord> ishlinsky_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  const Ellipsoid E = case_ellipsoid(v);
  double worst = 0;
  std::string rows;
  for (double lat = 10; lat <= 80.001; lat += 10) {
    const double phi = lat * deg, tilt = ishlinsky_tilt(E, phi, R1(E, phi)), nu = deflection_exact(E, phi);
    worst = std::max(worst, std::abs(tilt - nu) / nu);
    rows += fmt::format("{:.0f} deg: {:.4f}' vs {:.4f}'; ", lat, tilt / constants::arcmin, nu / constants::arcmin);
  }
  // Both are the same first-order quantity (R1 U^2/2g) sin 2 phi; they differ by O(U^2 R1/g) =
  // 3e-3 relative: a bound of 1e-2.
  ClaimRecord c = check_claim(
      {.claim = "pseudo-horizon",
       .source = merkin_1963({cite::sec(5), cite::eq(5, 4)}),
       .statement = "with Ishlinsky's moments (5.4), made for a sphere, the frame shows the pseudo-horizon, tilted by "
                    "about nu of (1.6)",
       .truth = "the stationary equilibrium of (5.1) with (5.4) in the true-gravity model (R = R1 at the latitude) "
                "against the exact deflection, 10-80 deg"},
      {.printed = "tilt ~ nu",
       .measured = worst,
       .bound = 1e-2,
       .computed = fmt::format("max |tilt - nu| / nu = {:.2e}", worst)});
  c.detail = c.computed + "; tilt vs exact nu: " + rows;
  out.push_back(c);
  {
    // The equilibrium found directly must be an equilibrium of the ODE: integrate from it.
    const double phi = v.at("lat0_deg") * deg, R = R1(E, phi), b = ishlinsky_tilt(E, phi, R);
    const double cc = R * (E.U * std::sin(phi) * std::sin(b) + E.U * std::cos(phi) * std::cos(b));
    const Gyroframe G = frame_of(v, Moments::ishlinsky, R);
    const double ce = cc * G.ml / (2 * G.B);
    if (std::abs(ce) < 1) {
      const State<6> x0{0, b, 0, std::acos(ce), phi, 0};
      const ShipMotion rest = [](double) { return ShipVelocity{0, 0, 0, 0, 0, 0}; };
      const Problem<6> pr = make_gyroframe_problem(E, G, rest, x0, uniform_times(0, v.at("T"), 100));
      SolverOptions o;
      o.rtol = 1e-12;
      o.atol = 1e-15;
      const auto r = solve_reference<6>(ReferenceKind::smooth, pr, o);
      double d = 0;
      if (r.status == SolveStatus::ok)
        for (const auto& x : r.states) d = std::max({d, std::abs(x[0]), std::abs(x[1] - b), std::abs(x[2])});
      else
        d = INFINITY;
      out.push_back(check_claim(
          {.claim = "equilibrium-holds",
           .source = {},
           .statement = "the tilted equilibrium is a rest point of (5.1) with (5.4)",
           .truth = "dopri5 at rtol 1e-12 from it, over T"},
          {.printed = "", .measured = d / b, .bound = 1e-6, .computed = fmt::format("drift / tilt = {:.1e}", d / b)}));
    }
  }
  {
    // On a moving ship (east, the case's speed): the mean tilt over the run against ν.
    const double phi = v.at("lat0_deg") * deg, R = R1(E, phi), b = ishlinsky_tilt(E, phi, R);
    const Gyroframe G = frame_of(v, Moments::ishlinsky, R);
    const MotionSpec m{Kind::east, v.at("v"), 0, 0, 1};
    const ShipMotion sm = ship_motion(m);
    const double V = v.at("v") + R1(E, phi) * E.U * std::cos(phi);
    const double ce = G.ml * V / (2 * G.B);  // (5.4): 2B cos ε' = ml V
    if (std::abs(ce) < 1) {
      const std::vector<double> times = uniform_times(0, v.at("T"), 400);
      const State<6> x0{0, b, 0, std::acos(ce), phi, 0};
      SolverOptions o;
      o.rtol = 1e-11;
      o.atol = 1e-14;
      const auto r = solve_reference<6>(ReferenceKind::smooth, make_gyroframe_problem(E, G, sm, x0, times), o);
      double mean = 0;
      if (r.status == SolveStatus::ok)
        for (const auto& x : r.states) mean += std::hypot(x[0], x[1]) / static_cast<double>(r.states.size());
      const double nu = deflection_exact(E, phi);
      // A mean over a finite run: within 20%.
      ClaimRecord mv = observation_claim(
          {.claim = "pseudo-horizon-moving",
           .statement = "on a ship moving east the frame with (5.4) still shows about the pseudo-horizon",
           .truth = "(5.1) with (5.4) by dopri5 over T from the stationary tilt, mean tilt against nu"},
          {.measured = std::abs(mean - nu) / nu,
           .bound = 0.2,
           .computed =
               fmt::format("mean tilt {:.4f}' against nu {:.4f}'", mean / constants::arcmin, nu / constants::arcmin)});
      mv.detail = fmt::format("mean tilt {:.4f}' against nu {:.4f}' at v_E = {:.3g} m/s", mean / constants::arcmin,
                              nu / constants::arcmin, v.at("v"));
      out.push_back(mv);
    }
  }
  return out;
}

std::vector<Figure> ishlinsky_figures(const ParamMap& v) {
  const Ellipsoid E = case_ellipsoid(v);
  Figure f{"tilt",
           "Ishlinsky's frame on the ellipsoid: equilibrium tilt against the deflection nu",
           "latitude [deg]",
           "angle [arcmin]",
           false,
           false,
           {}};
  Series a, b, c;
  a.label = "frame tilt, (5.1) with (5.4), stationary";
  b.label = "nu, exact";
  c.label = "nu, (1.6)";
  for (double lat = 0; lat <= 80.001; lat += 2) {
    a.x.push_back(lat);
    a.y.push_back(ishlinsky_tilt(E, lat * deg, R1(E, lat * deg)) / constants::arcmin);
    b.x.push_back(lat);
    b.y.push_back(deflection_exact(E, lat * deg) / constants::arcmin);
    c.x.push_back(lat);
    c.y.push_back(deflection_16(E, lat * deg) / constants::arcmin);
  }
  f.series = {a, b, c};
  return {f};
}

}  // namespace

void register_merkin_ishlinsky_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"m5-gyroframe-ishlinsky", "Ishlinsky's moments (5.4) on the ellipsoid: the pseudo-horizon",
               "Merkin (1963)", "§5", merkin_1963({cite::eq(5, 1), cite::eq(5, 4), cite::eq(1, 6)}),
               CaseKind::asymptotic,
               "the run: the stationary tilted equilibrium (reference: itself); claims: the tilt against nu",
               kSystemIshlinsky},
      frame_params(3000.0, 1.0),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const Ellipsoid E = case_ellipsoid(v);
        const double phi = v.at("lat0_deg") * deg;
        if (std::abs(v.at("lat0_deg")) > 80) throw CaseInputError("m5-gyroframe-ishlinsky: |lat0_deg| must be <= 80");
        const double R = R1(E, phi), b = ishlinsky_tilt(E, phi, R);
        const Gyroframe G = frame_of(v, Moments::ishlinsky, R);
        const double ce = R * E.U * (std::sin(phi) * std::sin(b) + std::cos(phi) * std::cos(b)) * G.ml / (2 * G.B);
        if (!(std::abs(ce) < 1))
          throw CaseInputError("m5-gyroframe-ishlinsky: 2B cos eps' = ml V needs B/ml > V/2: raise B");
        const State<6> x0{0, b, 0, std::acos(ce), phi, 0};
        const ShipMotion rest = [](double) { return ShipVelocity{0, 0, 0, 0, 0, 0}; };
        Problem<6> pr =
            make_gyroframe_problem(E, G, rest, x0, uniform_times(0, v.at("T"), static_cast<int>(v.at("n_out"))));
        return std::make_unique<ProblemCaseRun<6>>(
            kNames, std::move(pr), std::nullopt, [x0](double) { return x0; }, 5e-3);
      },
      ishlinsky_claims, ishlinsky_figures));
}

}  // namespace gyro
