// Roitenberg (1943) §7's worked example and §8's C1 > C0, at s = 1.73 ν: where B (7.38) is
// least (B-minimum, read to the precision its sentence prints), the example's chain at the
// kr = 2ν² it names (rule (d)) with the values at the harness's minimiser beside them, the
// constants it prints, and the threshold above which C1 (8.14) exceeds C0 (8.7) (Fig. 10).
#include "ballistic_case.hpp"
#include "ballistic_claims.hpp"
#include "cases/roitenberg/case_common.hpp"
#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/roitenberg_table1.hpp"
#include "gyrobench/verify/claim_ladder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

namespace gyro::ballistic_case {

using namespace rcases;

namespace {
// ν from the paper's constants: ν = g / sqrt(gR).
double paper_nu(double g) { return g / constants::roitenberg_sqrt_gR; }
}  // namespace

std::vector<ClaimRecord> section7_example_claims() {
  std::vector<ClaimRecord> out;
  {
    const double sn = 1.73;
    auto B_of = [&](double x) { return table1_row(x, sn)[10]; };
    const double xmin = brent_min(B_of, 1.0, 4.0);
    const double nu = paper_nu(constants::roitenberg_g);
    // Rule (b), one sentence one precision: "B is least at kr = 2 nu^2, (sqrt(kr))* = 1.41 nu"
    // names the minimiser to the 1.41's digit: kr* = 1.41^2 nu^2 within 2 * 1.41 * 0.005.
    const double kr_precision = 2 * 1.41 * printed_precision("1.41", Reading::as_printed);
    out.push_back(number_claim(
        {.claim = "B-minimum",
         .source = roitenberg_1943({cite::sec(7, "example")}),
         .statement = "at s = 1.73 nu, B is least at kr = 2 nu^2, (sqrt(kr))* = 1.41 nu",
         .truth = "Brent's minimum of (7.38) over kr/nu^2 in [1, 4]"},
        {.printed = "2",
         .computed = xmin,
         .unit = " nu^2",
         .detail = fmt::format("B is least at kr = {:.4f} nu^2 (B = {:.4f}), sqrt(kr) = {:.4f} nu; printed 2 nu^2 (B "
                               "= {:.4f} there, 1.12 in Table 1) and 1.41 nu, which fixes kr* to +-{:.3f} nu^2",
                               xmin, B_of(xmin), std::sqrt(xmin), B_of(2.0), kr_precision),
         .sentence_precision = kr_precision}));
    // Rule (d): the example's chain is evaluated at the point the paper names, kr = 2 nu^2, and
    // beside it at the minimiser the harness finds.
    const std::string named = "kr = 2 nu^2", found = fmt::format("minimiser kr = {:.4f} nu^2", xmin);
    auto Tstar_at = [&](double x) { return 2 * std::numbers::pi / (std::sqrt(x) * nu) / 60; };
    auto Wm_at = [&](double x) { return 2 * B_of(x) * 15.0 / constants::roitenberg_sqrt_gR; };  // (7.37), v_m = 15 m/s
    out.push_back(example_claim({.claim = "sqrt-kr-star",
                                 .source = roitenberg_1943({cite::sec(7, "example")}),
                                 .statement = "(sqrt(kr))* = 1.41 nu",
                                 .truth = "sqrt of kr/nu^2"},
                                {.number = {.printed = "1.41", .computed = std::sqrt(2.0), .unit = " nu"},
                                 .named_point = named,
                                 .found_point = found,
                                 .at_found = std::sqrt(xmin)}));
    out.push_back(example_claim({.claim = "T-star",
                                 .source = roitenberg_1943({cite::sec(7, "example")}),
                                 .statement = "T* = 2 pi/(sqrt(kr))* = 60 min",
                                 .truth = "with nu = g/sqrt(gR)"},
                                {.number = {.printed = "60", .computed = Tstar_at(2.0), .unit = " min"},
                                 .named_point = named,
                                 .found_point = found,
                                 .at_found = Tstar_at(xmin)}));
    const double Wm = Wm_at(2.0), Wm_table = 2 * 1.12 * 15.0 / constants::roitenberg_sqrt_gR;
    out.push_back(example_claim(
        {.claim = "Wm-example-rad",
         .source = roitenberg_1943({cite::sec(7, "example")}),
         .statement = "W_m(inf) = 4.25e-3 rad at v_m = 15 m/s",
         .truth = "(7.37) with B of (7.38), sqrt(gR) = 7904.46 m/s"},
        {.number = {.printed = "4.25e-3",
                    .computed = Wm,
                    .unit = " rad",
                    .detail = fmt::format("computed {:.5e} rad; with Table 1's B = 1.12, (7.37) gives {:.5e} rad", Wm,
                                          Wm_table)},
         .named_point = named,
         .found_point = found,
         .at_found = Wm_at(xmin)}));
    out.push_back(
        example_claim({.claim = "Wm-example-arcmin",
                       .source = roitenberg_1943({cite::sec(7, "example")}),
                       .statement = "W_m(inf) = 14.5' at v_m = 15 m/s",
                       .truth = "(7.37) with B of (7.38)"},
                      {.number = {.printed = "14.5",
                                  .computed = Wm / constants::arcmin,
                                  .unit = "'",
                                  .detail = fmt::format("computed {:.3f}'; the printed 4.25e-3 rad is itself {:.2f}'",
                                                        Wm / constants::arcmin, 4.25e-3 / constants::arcmin)},
                       .named_point = named,
                       .found_point = found,
                       .at_found = Wm_at(xmin) / constants::arcmin}));
    out.push_back(example_claim({.claim = "vs-one-gyro",
                                 .source = roitenberg_1943({cite::sec(7, "example")}),
                                 .statement = "against Bulgakov's one-gyro pendulum (25') almost 2 times smaller",
                                 .truth = "25' / W_m(inf)"},
                                {.number = {.printed = "2",
                                            .computed = 25.0 / (Wm / constants::arcmin),
                                            .reading = Reading::almost,
                                            .unit = "x"},
                                 .named_point = named,
                                 .found_point = found,
                                 .at_found = 25.0 / (Wm_at(xmin) / constants::arcmin)}));
    const double taus = 2 * std::numbers::pi / (1.73 * nu);
    out.push_back(number_claim(
        {.claim = "damping-time",
         .source = roitenberg_1943({cite::sec(7, "example")}),
         .statement = "tau_s = 2 pi/s = 48 min 44 s gives s = 1.73 nu",
         .truth = "2 pi/(48 min 44 s)/nu"},
        {.printed = "1.73",
         .computed = 2 * std::numbers::pi / 2924.0 / nu,
         .unit = " nu",
         .detail = fmt::format("s = {:.4f} nu; conversely 2 pi/(1.73 nu) = {:.1f} s (48 min 44 s = 2924 s)",
                               2 * std::numbers::pi / 2924.0 / nu, taus)}));
    out.push_back(number_claim({.claim = "inv-sqrt-gR",
                                .source = roitenberg_1943({cite::eq(7, 38)}),
                                .statement = "1/sqrt(gR) = 1.27e-4 s/m",
                                .truth = "1/7904.46"},
                               {.printed = "1.27e-4", .computed = 1 / constants::roitenberg_sqrt_gR, .unit = " s/m"}));
    // §8: C1 > C0 for kr > 1.25 nu^2 (Fig. 10).  §8 works for kr > ν² (λ + ε in the second
    // quadrant); at kr = ν² exactly π − ε − λ = 0, f2 = 1 and C1 = C0.  Scan (ν², 3ν²] for the
    // last kr where C1 <= C0: the threshold above which C1 > C0.
    double threshold = 1.0;
    for (double x = 1.0005; x <= 3.0; x += 0.0005) {
      const auto r = table1_row(x, sn);
      if (r[11] <= r[12]) threshold = x;
    }
    const auto at = table1_row(1.15, sn);
    out.push_back(number_claim(
        {.claim = "C1-exceeds-C0",
         .source = roitenberg_1943({cite::sec(8), cite::figs({10})}),
         .statement = "C1 > C0 for kr > 1.25 nu^2 (tau_s = 48 min 44 s)",
         .truth = "(8.14) against (8.7) at s = 1.73 nu, scanned over (nu^2, 3 nu^2]"},
        {.printed = "1.25",
         .computed = threshold,
         .unit = " nu^2",
         .detail = fmt::format("C1 > C0 on all of (nu^2, 3 nu^2]; at kr = nu^2, C1 = C0 (f2 = 1); e.g. kr = 1.15 nu^2: "
                               "C1 = {:.4f} > C0 = {:.4f} (Table 1 prints 1.52 > 1.48 there too)",
                               at[11], at[12])}));
  }
  return out;
}

}  // namespace gyro::ballistic_case
