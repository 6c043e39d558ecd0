// The one-gyro gyropendulum Roitenberg (1943) compares his vertical with (Bulgakov's; the model and
// its derivation: include/gyrobench/models/one_gyro_pendulum.hpp).
//
//   r4-one-gyro   the gyropendulum at sea on a fixed base, rolling:
//                   w' + (s + ik) w = (s + ik)(ϑ/g) sin mt − U cos φ e^{iψ},  w = α + iβ,
//                 from (alpha0, beta0) at t = 0 over [0, T]; reference: its closed form (steady
//                 tilt, two counter-rotating forced parts, free decay e^{−st}), exact.
// Claims: §4's 13.4' for "an ordinary gyropendulum" on §4's rolling, and Bulgakov's results the
// paper quotes in §7 and §9 (k* = 1.118 nu at s = 0.866 nu, 25'; the aperiodic gyro best above
// s = 2.058 nu; (9.7)), each measured on the model.
#include "case_common.hpp"

#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/models/one_gyro_pendulum.hpp"

namespace gyro {

using namespace rcases;

namespace {

namespace og = one_gyro;

og::Rolling rolling(const ParamMap& v) {
  return {.s = v.at("s"),
          .k = v.at("k"),
          .m = v.at("m"),
          .amp = v.at("theta_over_g"),
          .U = v.at("U"),
          .phi = v.at("phi_deg") * deg,
          .psi = v.at("psi_deg") * deg};
}

std::vector<ClaimRecord> rolling_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  // "An ordinary gyropendulum with a vertical gyro" at "the same values of the parameters": k =
  // 0.02 1/s, m = 0.63 1/s, ϑ/g = 0.123 (§4's example), no correction (s = 0).
  og::Rolling p = rolling(v);
  p.s = 0;
  const double amp = og::rolling_amplitude(p) / constants::arcmin;
  p.m = 2 * std::numbers::pi / 10;
  const double amp_exact_m = og::rolling_amplitude(p) / constants::arcmin;
  out.push_back(number_claim(
      {.claim = "one-gyro-13.4",
       .source = roitenberg_1943({cite::sec(4)}),
       .statement =
           "an ordinary one-gyro pendulum with a vertical gyro swings by delta_max = 13.4' on the same rolling",
       .truth = "the one-gyro model's forced response to the rolling, its largest tilt |A+| + |A-| (exact), k = 0.02, "
                "m = 0.63, theta/g = 0.123, s = 0"},
      {.printed = "13.4",
       .computed = amp,
       // The example's rounded inputs, as r4-rolling-fast's example-gyro carries them: m = 0.63
       // (+-0.005), theta/g = 0.123 (+-0.0005); the amplitude ~ (theta/g)/m.
       .propagated = amp * (0.005 / v.at("m") + 0.0005 / v.at("theta_over_g")),
       .unit = "'",
       .detail = fmt::format("largest tilt {:.4f}' (k/m theta/g = {:.4f}', the four-gyro's delta of (4.4)); "
                             "with m = 2 pi/10 rather than the printed 0.63: {:.4f}'",
                             amp, v.at("k") / v.at("m") * v.at("theta_over_g") / constants::arcmin, amp_exact_m)}));
  // §7: Bulgakov's example, "s = 0.866 nu, k = 1.118 nu, tau_s = pi/s; k chosen as k*, the k that
  // gives the least accumulated ballistic deviation at that s; that least is 25'" at v_m = 15 m/s.
  const double s7 = 0.866, k7 = 1.118, kstar = og::best_k(s7);
  const double nu = std::sqrt(v.at("g") / v.at("R")), unit = 15 * nu / v.at("g") / constants::arcmin;  // v_m/sqrt(gR)
  const double at_printed = og::worst_case_factor(s7, k7) * unit, at_best = og::worst_case_factor(s7, kstar) * unit;
  const std::string truth7 =
      "the one-gyro model's worst case W_m(inf) = F v_m/sqrt(gR) (Roitenberg's §7 conditions: one line at full "
      "speed, turning back whenever that adds to |W|), F minimised over k by Brent's method";
  out.push_back(
      number_claim({.claim = "bulgakov-k-star",
                    .source = roitenberg_1943({cite::sec(7)}),
                    .statement = "Bulgakov's one-gyro pendulum: k = 1.118 nu is k*, the k that gives the "
                                 "least accumulated ballistic deviation at s = 0.866 nu",
                    .truth = truth7},
                   {.printed = "1.118",
                    .computed = kstar,
                    .unit = " nu",
                    .detail = fmt::format("k* = {:.4f} nu (F = {:.4f}); at the printed k = 1.118 nu F = {:.4f}", kstar,
                                          og::worst_case_factor(s7, kstar), og::worst_case_factor(s7, k7))}));
  // v_m: "30 knots or 15 m/s" (30 kn = 15.43 m/s): the deviation is proportional to v_m.
  const double knots = 30 * 1852.0 / 3600;
  out.push_back(example_claim({.claim = "bulgakov-25",
                               .source = roitenberg_1943({cite::sec(7)}),
                               .statement = "the least accumulated ballistic deviation of that pendulum is 25' at "
                                            "v_m = 15 m/s",
                               .truth = truth7},
                              {.number = {.printed = "25",
                                          .computed = at_printed,
                                          .propagated = at_printed * (knots - 15) / 15,
                                          .unit = "'",
                                          .detail = fmt::format("W_m(inf) = {:.3f}' at k = 1.118 nu, v_m = 15 m/s "
                                                                "({:.3f}' at 30 kn)",
                                                                at_printed, at_printed * knots / 15)},
                               .named_point = "k = 1.118 nu, s = 0.866 nu",
                               .found_point = fmt::format("k* = {:.4f} nu", kstar),
                               .at_found = at_best}));
  // The four-gyro vertical of the same damping time (s = 1.73 nu, kr = 2 nu^2: W_m = 14.5'), against
  // the one-gyro pendulum at its own best k: "almost 2 times smaller".
  {
    const double s4 = 1.73 * nu, kk = std::sqrt(2.0) * nu;
    const double four = roitenberg::worst_case_deviation({s4, kk, kk, v.at("g"), nu}, 15) / constants::arcmin;
    out.push_back(number_claim({.claim = "vs-one-gyro-model",
                                .source = roitenberg_1943({cite::sec(7)}),
                                .statement = "the four-gyro vertical's greatest ballistic deviation is almost 2 times "
                                             "smaller than the one-gyro pendulum's of the same damping time",
                                .truth = truth7 + "; the four-gyro's by (7.37) at s = 1.73 nu, kr = 2 nu^2"},
                               {.printed = "2",
                                .computed = at_best / four,
                                .reading = Reading::almost,
                                .unit = "x",
                                .detail = fmt::format("one-gyro {:.3f}' at its k* / four-gyro {:.3f}'; with the "
                                                      "quoted 25': {:.2f}",
                                                      at_best, four, 25 / four)}));
  }
  // §9: "for all s above 2.058 nu the aperiodic gyro (k = 0) gives the least greatest deviation".
  const double sc = og::aperiodic_threshold();
  out.push_back(number_claim(
      {.claim = "bulgakov-2.058",
       .source = roitenberg_1943({cite::sec(9)}),
       .statement = "for a one-gyro pendulum with s > 2.058 nu the aperiodic gyro (k = 0) is the best",
       .truth = "the one-gyro model: the s where the curvature of F in k at k = 0 changes sign (bisection to 1e-7)"},
      {.printed = "2.058",
       .computed = sc,
       .unit = " nu",
       .detail = fmt::format("threshold {:.5f} nu; the best k at {:.3f} nu is {:.4f} nu, at {:.3f} nu {:.4f} nu", sc,
                             sc - 0.02, og::best_k(sc - 0.02), sc + 0.02, og::best_k(sc + 0.02))}));
  // (9.7): the aperiodic gyro's greatest deviation, 2 (nu^2 + s1^2)/(nu s1) v_m/sqrt(gR).
  double worst = 0;
  for (double s1 : {0.5, 1.0, 2.058, 3.0}) {
    const double printed = 2 * (1 + s1 * s1) / s1;
    worst = std::max(worst, std::abs(og::worst_case_factor(s1, 0) - printed) / printed);
  }
  // Both are 2 (s + 1/s) in exact arithmetic; the model's maximisation over the direction is a
  // grid and Brent's method, exact here (the maximum is at the grid's first point): rounding.
  out.push_back(check_claim({.claim = "aperiodic-9.7",
                             .source = roitenberg_1943({cite::eq(9, 7)}),
                             .statement = "(9.7): the aperiodic one-gyro pendulum's greatest ballistic deviation "
                                          "2 (nu^2 + s1^2)/(nu s1) v_m/sqrt(gR)",
                             .truth = "the one-gyro model's worst case at k = 0, s1 = 0.5, 1, 2.058, 3 nu"},
                            {.printed = "(9.7)",
                             .measured = worst,
                             .bound = 1e-14,
                             .computed = fmt::format("max relative difference {:.1e}", worst)}));
  return out;
}

}  // namespace

void register_roitenberg_one_gyro_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r4-one-gyro", "Bulgakov's one-gyro gyropendulum on rolling, and its ballistic deviations",
               "Roitenberg (1943)", "§4, §7, §9", roitenberg_1943({cite::eq(9, 7)}), CaseKind::exact,
               "the closed form of the gyropendulum on rolling (steady tilt, two counter-rotating forced parts, free "
               "decay)",
               kSystemOneGyro},
      join(std::vector<ParamSpec>{{"s", 0.01, "1/s", "radial correction S/H", Domain::nonnegative},
                                  {"k", constants::roitenberg_k, "1/s", "pendulosity lP/H", Domain::positive},
                                  {"g", constants::roitenberg_g, "m/s^2", "gravity", Domain::positive},
                                  {"m", 0.63, "1/s", "rolling frequency (§4: 2 pi/10 printed 0.63)", Domain::positive},
                                  {"theta_over_g", constants::roitenberg_roll_amplitude, "rad",
                                   "rolling acceleration over g (§4: 0.123)", Domain::any},
                                  {"alpha0", 1e-3, "rad", "initial alpha", Domain::any},
                                  {"beta0", -5e-4, "rad", "initial beta", Domain::any}},
           earth_params(), time_params(300, 600)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const og::Rolling p = rolling(v);
        const State<2> x0{v.at("alpha0"), v.at("beta0")};
        Problem<2> pr = og::rolling_problem(p, x0, grid(v));
        return std::make_unique<ProblemCaseRun<2>>(
            std::vector<std::string>{"alpha", "beta"}, std::move(pr), std::nullopt,
            [p, x0](double t) { return og::rolling_solution(p, x0, t); }, std::max(p.m, std::hypot(p.s, p.k)));
      },
      rolling_claims));
}

}  // namespace gyro
