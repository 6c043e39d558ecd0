// Roitenberg (1943) §7–§8: the accumulated ballistic deviation and Bulgakov's worst-case
// manoeuvre, in the geographic axes of (7.7): the case, its claims, figures and tables (the
// mathematics is models/worst_case_manoeuvre and models/roitenberg_table1; what r9 shares
// with it, ballistic_case.hpp).
//
//   r7-worst-case   full speed v_m on one line, reversing at the instants (7.28) before the
//                   evaluation time; reference: the Duhamel solution (7.19)/(7.21) (exact for
//                   a velocity history of jumps); claims: W rising as (1 − D^N) W_m(∞) towards
//                   (7.37)–(7.38) for several (s, kr), (7.32), (7.36), (7.39), Table 1 and Fig. 9
//                   recomputed, the minimum of B and the §7 example, §8's C1 > C0 (the claims
//                   that check the model itself: ballistic_claims.cpp).
#include "ballistic_case.hpp"
#include "ballistic_claims.hpp"
#include "cases/roitenberg/case_common.hpp"
#include "gyrobench/cases/roitenberg.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/models/geographic_model.hpp"
#include "gyrobench/models/roitenberg_table1.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string_view>

namespace gyro {

using namespace rcases;
using namespace ballistic_case;

namespace {

struct TableAudit {
  int cells = 0, flagged = 0;
  std::vector<std::string> flagged_cells;
  std::vector<std::vector<std::string>> rows;  // printed / computed side by side
};

TableAudit audit_table1(double sn) {
  TableAudit a;
  for (const auto& printed : kTable1) {
    const double x = std::stod(std::string(printed[0]));
    const auto comp = table1_row(x, sn);
    std::vector<std::string> row{std::string(printed[0])};
    for (std::size_t c = 1; c < printed.size(); ++c) {
      const double pv = std::stod(std::string(printed[c]));
      // Rule (b) for each cell, plus a relative 1e-9 so that exact ties are not flagged by the last bit.
      const bool bad = std::abs(comp[c] - pv) > printed_precision(printed[c], Reading::as_printed) * (1 + 1e-9);
      ++a.cells;
      if (bad) {
        ++a.flagged;
        a.flagged_cells.push_back(kTable1Columns[c] + "@" + std::string(printed[0]));
      }
      row.push_back(std::string(printed[c]) + " / " + fmt::format("{:.4f}", comp[c]) + (bad ? " *" : ""));
    }
    a.rows.push_back(std::move(row));
  }
  return a;
}

std::vector<ClaimRecord> worst_case_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  const Setup s0 = setup(v);
  // ---- convergence of the worst case to (7.37), several (s, kr) -----------------------
  {
    const std::vector<std::pair<double, double>> pairs = {
        {v.at("s_nu"), v.at("kr_nu2")}, {1.73, 1.15}, {1.73, 3.0}, {0.866, 1.25}, {0.5, 4.0}, {2.5, 9.0}, {1.0, 0.5}};
    double worst_partial = 0, worst_limit = 0;
    bool monotone = true;
    std::string per;
    for (const auto& [sn, x] : pairs) {
      ParamMap w = v;
      w["s_nu"] = sn;
      w["kr_nu2"] = x;
      if (!(x > 0.25 * sn * sn)) continue;
      const Setup s = setup(w);
      if (first_reversal(s.wc) != 1) {
        // Outside the analysis' tacit domain: report, do not fold into the check.
        const double Wm = worst_case_deviation(s.bp, s.vm), Wlim = simulated_worst(s, 60);
        ClaimRecord c = check_claim(
            {.claim = "sigma1-negative",
             .source = roitenberg_1943({cite::eq(7, 28), cite::eq(7, 38)}),
             .statement =
                 "(7.38) is the worst case for any s, kr (the analysis takes sigma_1 = (pi - eps - lambda)/q > 0)",
             .truth = "(7.7) by expm for the best manoeuvre of the (7.28) family (reversals at sigma_n > 0, with or "
                      "without a final one)"},
            {.printed = "W_m(inf) of (7.38)",
             .measured = std::abs(Wlim / Wm - 1),
             .bound = 1e-9,  // the limit to 1e-9, as worst-case-limit
             .computed = fmt::format("sigma_1 = {:.4g} s < 0; best simulated / (7.38) = {:.4f}",
                                     reversal_sigma(s.wc, 1), Wlim / Wm)});
        c.detail = fmt::format("at s = {:.3g} nu, kr = {:.3g} nu^2: ", sn, x) + c.computed +
                   ": (7.38) counts a reversal at a negative sigma_1 (in the future), so it is not attained by (7.28)";
        out.push_back(c);
        continue;
      }
      const double Wm = worst_case_deviation(s.bp, s.vm);
      double prev = 0;
      int Nlim = 1;
      while (std::pow(s.wc.D, Nlim) > 1e-12 && Nlim < 60) ++Nlim;
      for (int N = 1; N <= std::min(Nlim, 12); ++N) {
        const double W = simulated_worst(s, N);
        if (W <= prev) monotone = false;
        prev = W;
        worst_partial = std::max(worst_partial, std::abs(W - Wm * (1 - std::pow(s.wc.D, N))) / Wm);
      }
      const double Wlim = simulated_worst(s, Nlim);
      const double e = std::abs(Wlim - Wm) / Wm;
      worst_limit = std::max(worst_limit, e);
      per += fmt::format("(s/nu {:.3g}, kr/nu2 {:.3g}): ", sn, x) +
             fmt::format("D = {:.3g}, limit rel err {:.1e}; ", s.wc.D, e);
    }
    // The exact partial sums are a geometric series: expm must reproduce them to rounding
    // (1e-12), or the limit counts as not reached; it is reached to 1e-9 as the issue asks.  Not
    // monotone counts as a failure too.
    ClaimRecord c =
        check_claim({.claim = "worst-case-limit",
                     .source = roitenberg_1943({cite::eqs(7, 29, 38)}),
                     .statement = "the worst-case deviation W_m(t) rises monotonically to W_m(inf) = 2B v_m/sqrt(gR)",
                     .truth = "(7.7) by expm (exact between the jumps), the jumps applied exactly, 7 (s, kr) pairs"},
                    {.printed = "W_m(inf) of (7.37)-(7.38)",
                     .measured = monotone && worst_partial <= 1e-12 ? worst_limit : INFINITY,
                     .bound = 1e-9,
                     .computed = fmt::format("after N reversals |W| = (1 - D^N) W_m(inf) to {:.1e}; limit to {:.1e}",
                                             worst_partial, worst_limit)});
    c.detail = std::string(monotone ? "monotone; " : "NOT monotone; ") + per + c.computed;
    out.push_back(c);
  }
  for (auto& c : single_change_claims(s0)) out.push_back(std::move(c));
  for (auto& c : section8_claims(s0)) out.push_back(std::move(c));
  out.push_back(bound_claim(s0, static_cast<unsigned>(v.at("seed"))));
  out.push_back(duhamel_smooth_claim(s0, static_cast<unsigned>(v.at("seed"))));
  out.push_back(track_geographic_claim(s0, static_cast<unsigned>(v.at("seed"))));
  out.push_back(equilibrium_715_claim(s0, static_cast<unsigned>(v.at("seed"))));
  // ---- the closed forms behind B --------------------------------------------------------
  {
    double d739 = 0, d736 = 0, cmax = -1;
    for (double sn : {0.5, 1.0, 1.73, 2.5})
      for (double x : {0.5, 1.0, 1.5, 2.0, 3.0, 6.0, 20.0}) {
        if (!(x > 0.25 * sn * sn)) continue;
        const double root_ = std::sqrt(x);
        const Ballistic b{sn, root_, root_, 1.0, 1.0};
        const WorstCase w = worst_case(b);
        d739 = std::max(d739, std::abs(w.sin_eps_739 - w.sin_eps));
        d736 = std::max(d736, std::abs(w.A_cos_lambda_736 - w.A * std::cos(w.lambda)) / (w.A * std::cos(w.lambda)));
        cmax = std::max(cmax, w.cos_eps);
      }
    out.push_back(
        check_claim({.claim = "sin-eps-739",
                     .source = roitenberg_1943({cite::eq(7, 39)}),
                     .statement = "(7.39): sin eps in terms of kr/nu^2 and s",
                     .truth = "(7.20) with a, b of (7.17), 26 (s, kr) pairs"},
                    {.printed = "(7.39)", .measured = d739, .bound = 1e-14, .computed = "equal to rounding"}));
    out.push_back(
        check_claim({.claim = "A-cos-lambda-736",
                     .source = roitenberg_1943({cite::eq(7, 36)}),
                     .statement = "(7.36): A cos lambda in terms of kr, s, nu",
                     .truth = "(7.20) and (7.23)"},
                    {.printed = "(7.36)", .measured = d736, .bound = 1e-14, .computed = "equal to rounding"}));
    out.push_back(check_claim({.claim = "cos-eps-negative",
                               .source = roitenberg_1943({cite::eq(7, 32)}),
                               .statement = "(7.32): cos eps < 0",
                               .truth = "(7.20), 26 (s, kr) pairs"},
                              {.printed = "cos eps < 0",
                               .measured = cmax < 0 ? 0.0 : 1.0,
                               .bound = 0.5,
                               .computed = fmt::format("largest cos eps {:.3f}", cmax)}));
  }
  // ---- Table 1 ------------------------------------------------------------------------------
  {
    const TableAudit a = audit_table1(1.73);
    // Rule (b) on each of the 180 cells; the claim holds when none is beyond its printed precision.
    ClaimRecord c = check_claim(
        {.claim = "table1",
         .source = roitenberg_1943({cite::table(1)}),
         .statement = "Table 1 (s = 1.73 nu): q/nu, lambda, tg lambda, sin eps, eps, D, 1/(1-D), f2, f1, B, C1, C0 "
                      "against kr/nu^2",
         .truth = "the formulas (3.6), (7.23), (7.39), (7.34), (7.38), (8.14), (8.7) at s = 1.73 nu"},
        {.printed = "180 cells",
         .measured = static_cast<double>(a.flagged),
         .bound = 0,
         .computed =
             std::to_string(a.flagged) + " of " + std::to_string(a.cells) + " cells beyond the printed rounding"});
    c.rule = ClaimRule::printed_number;
    // Which s the printed q/ν column used: least squares of q² = kr − s²/4 over the rows.
    double num = 0;
    for (const auto& row : kTable1) {
      const double x = std::stod(std::string(row[0])), q = std::stod(std::string(row[1]));
      num += 4 * (x - q * q);
    }
    const double s_fit = std::sqrt(num / static_cast<double>(kTable1.size()));
    std::string cells;
    for (std::size_t i = 0; i < a.flagged_cells.size() && i < 12; ++i) cells += a.flagged_cells[i] + " ";
    const TableAudit refit = audit_table1(s_fit);
    c.detail = c.computed +
               fmt::format("; the printed q/nu column fits s = {:.3f} nu (s^2/4 = {:.3f}, not 1.73^2/4 = 0.748)", s_fit,
                           s_fit * s_fit / 4) +
               fmt::format("; recomputed with that s, {} of {} cells are still flagged", refit.flagged, refit.cells) +
               "; first flagged at 1.73: " + cells;
    out.push_back(c);
  }
  for (ClaimRecord& c : section7_example_claims()) out.push_back(std::move(c));
  return out;
}

std::vector<Table> worst_case_tables(const ParamMap&) {
  const TableAudit a = audit_table1(1.73);
  Table t;
  t.name = "table1";
  t.title = "Table 1 recomputed at s = 1.73 nu: printed / computed, * = beyond the printed rounding";
  t.header = kTable1Columns;
  t.rows = a.rows;
  return {t};
}

std::vector<Figure> worst_case_figures(const ParamMap& v) {
  // Fig. 9 and Fig. 10 recomputed: B, C1, C0 against kr/ν² at s = 1.73ν, Table 1 overlaid.
  Figure f;
  f.name = "fig9-fig10";
  f.title = "Fig. 9 and Fig. 10 recomputed (s = 1.73 nu): B, C1, C0; points: Table 1 as printed";
  f.xlabel = "kr / nu^2";
  f.ylabel = "coefficient";
  const char* names[3] = {"B", "C1", "C0"};
  const int cols[3] = {10, 11, 12};
  for (int k = 0; k < 3; ++k) {
    Series line, pts;
    line.label = std::string(names[k]) + " (formulas)";
    pts.label = std::string(names[k]) + " (Table 1)";
    pts.points = true;
    for (double x = 1.0; x <= 3.2001; x += 0.02) {  // §8 holds for kr >= ν²
      line.x.push_back(x);
      line.y.push_back(table1_row(x, 1.73)[cols[k]]);
    }
    for (const auto& row : kTable1) {
      pts.x.push_back(std::stod(std::string(row[0])));
      pts.y.push_back(std::stod(std::string(row[cols[k]])));
    }
    f.series.push_back(line);
    f.series.push_back(pts);
  }
  // The worst-case deviation rising with the number of reversals.
  Figure g;
  g.name = "rise";
  g.title = "Worst-case manoeuvre: |W| after N reversals over W_m(inf)";
  g.xlabel = "reversals N";
  g.ylabel = "|W| / W_m(inf)";
  const Setup s = setup(v);
  const double Wm = worst_case_deviation(s.bp, s.vm);
  Series sim, formula;
  sim.label = "expm on (7.7)";
  sim.points = true;
  formula.label = "1 - D^N";
  for (int N = 1; N <= 8; ++N) {
    sim.x.push_back(N);
    sim.y.push_back(simulated_worst(s, N) / Wm);
    formula.x.push_back(N);
    formula.y.push_back(1 - std::pow(s.wc.D, N));
  }
  g.series = {formula, sim};
  return {f, g};
}

// What the paper states of r7-worst-case and gyrobench does not measure, each with the
// reason: the audit lists them beside the measured claims (status "not measured").
std::vector<UnmeasuredStatement> r7_worst_case_unmeasured() {
  return {
      {"figs-9-10", roitenberg_1943({cite::figs({9, 10})}),
       "the curves of B, C1, C0 against kr at s = 1.73 nu as printed",
       "the key points the text gives are measured: B's minimum at kr = 2 nu^2 (B-minimum), C1 > C0 for kr > 1.25 nu^2 "
       "(C1-exceeds-C0), and Table 1, the curves' values, cell by cell (table1); the scanned curves carry no other "
       "readable numbers, so they are not digitised; a digitisation of the scanned curves would measure the rest"},
  };
}

}  // namespace

void register_roitenberg_ballistic_cases(CaseList& out) {
  out.push_back(with_unmeasured(
      std::make_unique<FunctionCase>(
          CaseInfo{"r7-worst-case", "Bulgakov's worst-case manoeuvre: accumulated ballistic deviation",
                   "Roitenberg (1943)", "§7-§8",
                   roitenberg_1943({cite::eqs(7, 7, 39), cite::eq(8, 7), cite::eqs(8, 11, 15), cite::table(1)}),
                   CaseKind::exact,
                   "the Duhamel solution (7.19) for the jump history (exact), mapped to w1, theta1 by (7.9), (7.12)",
                   kSystemPrecession},
          worst_case_params(),
          [](const ParamMap& v) { return worst_case_run(setup(v), static_cast<int>(v.at("n_out"))); },
          worst_case_claims, worst_case_figures, worst_case_tables),
      r7_worst_case_unmeasured()));
}

}  // namespace gyro
