// Merkin (1963) §1: the gyrocompass of Schuler's period, the instrument the paper sets beside the
// gyro-horizon-compass (its model and derivation: include/gyrobench/models/gyrocompass.hpp).
//
//   m1-gyrocompass   the pendulous gyrocompass on a fixed base at latitude phi, tuned to Schuler's
//                    period on its own free frequency (omega^2 = g/R1):
//                      alpha' = U sin phi − K beta,  beta' = U cos phi alpha,  K = lP/H + U cos phi,
//                    from (alpha0, beta0) over [0, T]; reference: its closed form (the equilibrium
//                    plus the free swing), exact.  Invariant: U cos phi alpha² + K (beta − beta*)².
// The claim: "for a gyrocompass of Schuler's period beta_r on a fixed base is exactly the right
// side of (1.6)" — the equilibrium tilt against (1.6) over latitude.
#include "gyrobench/cases/merkin.hpp"
#include "gyrobench/cases/merkin/case_common.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/problem_case.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/ellipsoid.hpp"
#include "gyrobench/models/gyrocompass.hpp"

#include <fmt/format.h>

namespace gyro {

namespace {

using namespace merkin;
using constants::deg;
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
                             .source = merkin_source("§1, (1.6)"),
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
  return out;
}

}  // namespace

void register_merkin_gyrocompass_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"m1-gyrocompass", "The gyrocompass of Schuler's period on a fixed base: its tilt against (1.6)",
               "Merkin (1963)", "§1", "(1.6)", CaseKind::exact,
               "the closed form of the gyrocompass's free swing about its equilibrium", kSystemGyrocompass},
      std::vector<ParamSpec>{ellipsoid_param(),
                             {"phi_deg", 45.0, "deg", "geodetic latitude", Domain::any},
                             {"alpha0", 1e-3, "rad", "initial azimuth east of north", Domain::any},
                             {"beta0", 0.0, "rad", "initial elevation above the true horizon", Domain::any},
                             {"T", 10200.0, "s", "end time (two Schuler periods)", Domain::positive},
                             {"n_out", 400.0, "", "number of output intervals on [0, T]", Domain::count}},
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const Ellipsoid E = case_ellipsoid(v);
        const double phi = v.at("phi_deg") * deg;
        if (!(std::abs(phi) < 89 * deg)) throw CaseInputError("m1-gyrocompass: phi_deg must lie within +-89");
        const gc::Params p = tuned(E, phi);
        const State<2> x0{v.at("alpha0"), v.at("beta0")};
        Problem<2> pr = gc::problem(p, x0, uniform_times(0, v.at("T"), static_cast<int>(v.at("n_out"))));
        return std::make_unique<ProblemCaseRun<2>>(
            std::vector<std::string>{"alpha", "beta"}, std::move(pr), std::nullopt,
            [p, x0](double t) { return gc::solution(p, x0, t); }, gc::frequency(p));
      },
      gyrocompass_claims));
}

}  // namespace gyro
