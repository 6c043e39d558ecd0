// Roitenberg (1943) §7–§8: the accumulated ballistic deviation and Bulgakov's worst-case
// manoeuvre, in the geographic axes of (7.7).
//
//   r7-worst-case   full speed v_m on one line, reversing at the instants (7.28) before the
//                   evaluation time; reference: the Duhamel solution (7.19)/(7.21) (exact for
//                   a velocity history of jumps); claims: W rising as (1 − D^N) W_m(∞) towards
//                   (7.37)–(7.38) for several (s, kr), (7.32), (7.36), (7.39), Table 1 and Fig. 9
//                   recomputed, the minimum of B and the §7 example, §8's C1 > C0.
#include "claim_ladder.hpp"
#include "roitenberg_case_common.hpp"

#include "../reference/ballistic.hpp"
#include "../reference/geographic_model.hpp"

#include <cstdio>
#include <string_view>

namespace gyro {

using namespace rcases;

namespace {

const std::vector<std::string> kGeoNames = {"alpha1", "beta1", "gamma1", "delta1"};

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// ν from the paper's constants: ν = g / sqrt(gR).
double paper_nu(double g) { return g / constants::roitenberg_sqrt_gR; }

struct Setup {
  GeographicParams gp;
  Ballistic bp;
  WorstCase wc;
  double vm, chi;
  int reversals;
  double T;
};

Setup setup(const ParamMap& v) {
  Setup s;
  const double g = v.at("g"), R = v.at("R");
  const double nu = std::sqrt(g / R);
  const double sroot = std::sqrt(v.at("kr_nu2")) * nu;  // sqrt(kr)
  const double ratio = v.at("k_over_r");
  s.bp = {v.at("s_nu") * nu, sroot * std::sqrt(ratio), sroot / std::sqrt(ratio), g, nu};
  s.gp = {s.bp.s, s.bp.k, s.bp.r, g, R, v.at("U"), v.at("phi_deg") * deg};
  try {
    s.wc = worst_case(s.bp);
  } catch (const std::domain_error&) {
    throw CaseInputError("r7-worst-case: needs kr > s^2/4 (an oscillatory vertical; q of (3.6) real)");
  }
  s.vm = v.at("vm");
  s.chi = v.at("chi_deg") * deg;
  s.reversals = static_cast<int>(v.at("reversals"));
  const double sigmaN = reversal_sigma(s.wc, s.reversals);
  s.T = v.at("T") > 0 ? v.at("T") : sigmaN + std::numbers::pi / s.wc.q;
  if (!(s.T > sigmaN))
    throw CaseInputError("r7-worst-case: T must exceed sigma_N of (7.28) = " + fmt("%.6g s", sigmaN));
  return s;
}

// The first reversal index with σ_n > 0.  (7.28) counts from n = 1, which presumes
// π − ε − λ > 0; when ε + λ > π (possible for kr < ν²) σ_1 is negative and the sequence starts
// at n = 2.
int first_reversal(const WorstCase& w) { return reversal_sigma(w, 1) > 0 ? 1 : 2; }

// The worst-case manoeuvre for evaluation at T: v = ±v_m e^{iχ}, reversing at T − σ_n for
// N consecutive n from first_reversal, the signs alternating so that every reversal adds to
// W(T) (conditions 1–4 of §7); optionally one more reversal at T itself.
VelocityHistory worst_history(const Setup& s, int N, double T, bool end_reversal = false) {
  // Jump n (at σ_n) contributes −A e^{−sσ_n/2} cos(qσ_n + ε) Δ_n, cos(qσ_n + ε) = cos(nπ − λ)
  // = (−1)^n cos λ: with Δ_n = 2 v_m (−1)^(n+1) e^{iχ} all terms are +2A v_m cos λ e^{...} e^{iχ}.
  // The velocity after jump n is then v_m (−1)^(n+1) e^{iχ}, before it its negative.
  const cplx dir = std::polar(1.0, s.chi);
  const int n0 = first_reversal(s.wc), n1 = n0 + N - 1;
  auto after = [&](int n) { return s.vm * (n % 2 ? 1.0 : -1.0) * dir; };
  std::vector<Leg> legs;
  auto leg = [&](double t, cplx v) { legs.push_back({t, v.real(), v.imag(), 0, 0}); };
  leg(0.0, -after(n1));  // before the earliest jump
  for (int n = n1; n >= n0; --n) leg(T - reversal_sigma(s.wc, n), after(n));
  if (end_reversal) leg(T, -after(n0));
  return VelocityHistory(std::move(legs));
}

// W(t), Θ(t) by the Duhamel solution (7.19): a sum of impulse responses over the jumps.
std::array<cplx, 2> duhamel(const Setup& s, const VelocityHistory& h, double t) {
  cplx W = 0, Th = 0;
  for (const auto& [tj, d] : h.jumps())
    if (tj <= t) {
      W += kernel_W(s.bp, t - tj) * d;
      Th += kernel_Theta(s.bp, t - tj) * d;
    }
  return {W, Th};
}

State4 geographic_state(const Setup& s, const VelocityHistory& h, double t) {
  const auto wt = duhamel(s, h, t);
  State4 x = no_deviation_state(s.gp, h.velocity(t));
  x[0] += wt[0].real();
  x[1] += wt[0].imag();
  x[2] += wt[1].real();
  x[3] += wt[1].imag();
  return x;
}

// |W(T)| after the N-reversal manoeuvre, by expm on (7.7); the larger of without and with a
// final reversal at T (the paper's condition 4 decides between them: "the sign before the
// first term").
double simulated_worst(const Setup& s, int N) {
  const double T = reversal_sigma(s.wc, first_reversal(s.wc) + N - 1) + std::numbers::pi / s.wc.q;
  double best = 0;
  for (bool end : {false, true}) {
    const VelocityHistory h = worst_history(s, N, T, end);
    const Problem<4> pr = make_geographic_problem(s.gp, h, no_deviation_state(s.gp, h.velocity(0)), {0.0, T});
    const auto r = solve<4>("expm", pr, SolverOptions{});
    if (r.status != SolveStatus::ok) throw std::runtime_error("r7-worst-case: expm failed: " + r.message);
    best = std::max(best, std::abs(ballistic_deviation(s.gp, r.states.back(), h.velocity(T))[0]));
  }
  return best;
}

// ---- Table 1 (s = 1.73ν), as printed --------------------------------------------------------
// Columns: kr/ν² (misprinted kr/ν), q/ν (3.6), λ (7.23), tg λ, sin ε (7.39), ε, D (7.34),
// 1/(1 − D), f2 (7.38), f1 (7.38), B (7.38), C1 (8.14), C0 (8.7).
const std::vector<std::vector<std::string_view>> kTable1 = {
    {"1.00", "0.520", "1.02", "1.63", "0.86", "2.09", "0.006", "1", "0.95", "1.73", "1.64", "1.64", "1.70"},
    {"1.15", "0.646", "0.92", "1.31", "0.83", "2.16", "0.016", "1.02", "0.94", "1.62", "1.52", "1.52", "1.48"},
    {"1.25", "0.721", "0.87", "1.18", "0.83", "2.16", "0.025", "1.03", "0.88", "1.56", "1.38", "1.37", "1.36"},
    {"1.35", "0.786", "0.82", "1.08", "0.83", "2.16", "0.033", "1.04", "0.84", "1.52", "1.33", "1.23", "1.26"},
    {"1.45", "0.846", "0.79", "1.01", "0.83", "2.16", "0.040", "1.04", "0.82", "1.49", "1.27", "1.22", "1.17"},
    {"1.55", "0.905", "0.75", "0.94", "0.84", "2.14", "0.058", "1.06", "0.78", "1.46", "1.20", "1.14", "1.10"},
    {"1.65", "0.960", "0.72", "0.88", "0.84", "2.14", "0.062", "1.06", "0.77", "1.44", "1.17", "1.11", "1.03"},
    {"1.75", "1.01", "0.71", "0.85", "0.85", "2.12", "0.069", "1.08", "0.76", "1.43", "1.17", "1.09", "0.97"},
    {"1.85", "1.06", "0.68", "0.80", "0.86", "2.09", "0.082", "1.09", "0.74", "1.42", "1.14", "1.05", "0.92"},
    {"2.0", "1.13", "0.65", "0.76", "0.88", "2.06", "0.090", "1.1", "0.72", "1.41", "1.12", "1.02", "0.85"},
    {"2.2", "1.21", "0.61", "0.70", "0.89", "2.04", "0.110", "1.12", "0.71", "1.42", "1.13", "1.02", "0.77"},
    {"2.4", "1.29", "0.59", "0.66", "0.91", "1.99", "0.120", "1.14", "0.69", "1.44", "1.13", "0.99", "0.71"},
    {"2.6", "1.37", "0.55", "0.62", "0.92", "1.97", "0.142", "1.17", "0.68", "1.46", "1.16", "0.99", "0.65"},
    {"2.8", "1.44", "0.53", "0.59", "0.93", "1.94", "0.157", "1.19", "0.67", "1.50", "1.20", "1.00", "0.61"},
    {"3.0", "1.51", "0.51", "0.56", "0.94", "1.91", "0.175", "1.21", "0.66", "1.53", "1.22", "1.00", "0.57"},
};
const std::vector<std::string> kTable1Columns = {"kr/nu^2", "q/nu", "lambda", "tg lambda", "sin eps", "eps", "D",
                                                 "1/(1-D)", "f2", "f1", "B", "C1", "C0"};

// The computed row at kr/ν² = x, s/ν = sn (units of ν: set ν = 1, g = 1).
std::vector<double> table1_row(double x, double sn) {
  const double root = std::sqrt(x);
  const Ballistic b{sn, root, root, 1.0, 1.0};
  const WorstCase w = worst_case(b);
  return {x, w.q, w.lambda, std::tan(w.lambda), w.sin_eps_739, w.eps, w.D, 1 / (1 - w.D), w.f2, w.f1, w.B, w.C1, w.C0};
}

// Half a unit of the last printed digit: the printed rounding.
double rounding_of(std::string_view s) {
  const auto dot = s.find('.');
  const int decimals = dot == std::string_view::npos ? 0 : static_cast<int>(s.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals);
}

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
      // Rounding plus a relative 1e-9 so that exact ties are not flagged by the last bit.
      const bool bad = std::abs(comp[c] - pv) > rounding_of(printed[c]) * (1 + 1e-9);
      ++a.cells;
      if (bad) {
        ++a.flagged;
        a.flagged_cells.push_back(kTable1Columns[c] + "@" + std::string(printed[0]));
      }
      row.push_back(std::string(printed[c]) + " / " + fmt("%.4f", comp[c]) + (bad ? " *" : ""));
    }
    a.rows.push_back(std::move(row));
  }
  return a;
}

// Golden-section search for the minimum of a unimodal f on [lo, hi].
double argmin(const std::function<double(double)>& f, double lo, double hi) {
  const double gr = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi, c = b - gr * (b - a), d = a + gr * (b - a);
  while (b - a > 1e-10) {
    if (f(c) < f(d)) b = d;
    else a = c;
    c = b - gr * (b - a);
    d = a + gr * (b - a);
  }
  return 0.5 * (a + b);
}

// Bisection for a sign change of f on [lo, hi].
double root(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0) == (flo < 0)) { lo = mid; flo = fm; }
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

const char* R43 = "Roitenberg (1943) ";
std::string src(const char* eq) { return std::string(R43) + eq; }

std::vector<ClaimResult> worst_case_claims(const ParamMap& v) {
  std::vector<ClaimResult> out;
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
        ClaimResult c;
        c.name = "sigma1-negative";
        c.source = src("(7.28), (7.38)");
        c.statement = "(7.38) is the worst case for any s, kr (the analysis takes sigma_1 = (pi - eps - lambda)/q > 0)";
        c.truth = "(7.7) by expm for the best manoeuvre of the (7.28) family (reversals at sigma_n > 0, with or without a final one)";
        c.printed = "W_m(inf) of (7.38)";
        c.computed = fmt("sigma_1 = %.4g s < 0; best simulated / (7.38) = %.4f", reversal_sigma(s.wc, 1), Wlim / Wm);
        c.expected = 1.0;
        c.observed = Wlim / Wm;
        c.rel_diff = Wlim / Wm - 1;
        c.holds = std::abs(Wlim / Wm - 1) <= 1e-9;
        c.status = c.holds ? "confirmed" : "deviates";
        c.detail = fmt("at s = %.3g nu, kr = %.3g nu^2: ", sn, x) + c.computed +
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
      per += fmt("(s/nu %.3g, kr/nu2 %.3g): ", sn, x) + fmt("D = %.3g, limit rel err %.1e; ", s.wc.D, e);
    }
    ClaimResult c;
    c.name = "worst-case-limit";
    c.source = src("(7.29)-(7.38)");
    c.statement = "the worst-case deviation W_m(t) rises monotonically to W_m(inf) = 2B v_m/sqrt(gR)";
    c.truth = "(7.7) by expm (exact between the jumps), the jumps applied exactly, 7 (s, kr) pairs";
    c.printed = "W_m(inf) of (7.37)-(7.38)";
    c.computed = fmt("after N reversals |W| = (1 - D^N) W_m(inf) to %.1e; limit to %.1e", worst_partial, worst_limit);
    c.expected = 0;
    c.observed = worst_limit;
    // The exact partial sums are a geometric series: expm must reproduce them to rounding
    // (1e-12); the limit is reached to 1e-9 as the issue asks.
    c.holds = monotone && worst_partial <= 1e-12 && worst_limit <= 1e-9;
    c.status = c.holds ? "confirmed" : "deviates";
    c.detail = std::string(monotone ? "monotone; " : "NOT monotone; ") + per + c.computed;
    out.push_back(c);
  }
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
    out.push_back(check_claim("sin-eps-739", src("(7.39)"), "(7.39): sin eps in terms of kr/nu^2 and s",
                              "(7.20) with a, b of (7.17), 26 (s, kr) pairs", "(7.39)", d739, 1e-14, "equal to rounding"));
    out.push_back(check_claim("A-cos-lambda-736", src("(7.36)"), "(7.36): A cos lambda in terms of kr, s, nu",
                              "(7.20) and (7.23)", "(7.36)", d736, 1e-14, "equal to rounding"));
    out.push_back(check_claim("cos-eps-negative", src("(7.32)"), "(7.32): cos eps < 0",
                              "(7.20), 26 (s, kr) pairs", "cos eps < 0", cmax < 0 ? 0.0 : 1.0, 0.5,
                              fmt("largest cos eps %.3f", cmax)));
  }
  // ---- Table 1 ------------------------------------------------------------------------------
  {
    const TableAudit a = audit_table1(1.73);
    ClaimResult c;
    c.name = "table1";
    c.source = src("Table 1");
    c.statement = "Table 1 (s = 1.73 nu): q/nu, lambda, tg lambda, sin eps, eps, D, 1/(1-D), f2, f1, B, C1, C0 against kr/nu^2";
    c.truth = "the formulas (3.6), (7.23), (7.39), (7.34), (7.38), (8.14), (8.7) at s = 1.73 nu";
    c.printed = "180 cells";
    c.computed = std::to_string(a.flagged) + " of " + std::to_string(a.cells) + " cells beyond the printed rounding";
    c.expected = 0;
    c.observed = a.flagged;
    c.holds = a.flagged == 0;
    c.status = c.holds ? "confirmed" : "deviates";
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
    c.detail = c.computed + fmt("; the printed q/nu column fits s = %.3f nu (s^2/4 = %.3f, not 1.73^2/4 = 0.748)", s_fit,
                                s_fit * s_fit / 4) +
               fmt("; recomputed with that s, %.0f of %.0f cells are still flagged", refit.flagged, refit.cells) +
               "; first flagged at 1.73: " + cells;
    out.push_back(c);
  }
  // ---- the minimum of B and the §7 example ------------------------------------------------
  {
    const double sn = 1.73;
    auto B_of = [&](double x) { return table1_row(x, sn)[10]; };
    const double xmin = argmin(B_of, 1.0, 4.0);
    const double nu = paper_nu(constants::roitenberg_g);
    out.push_back(number_claim("B-minimum", src("§7 example"), "at s = 1.73 nu, B is least at kr = 2 nu^2",
                               "golden-section search of (7.38) over kr/nu^2 in [1, 4]", 2.0, xmin, 0.05, " nu^2",
                               fmt("B is least at kr = %.4f nu^2 (B = %.4f); printed 2 nu^2 (B = 1.12 in Table 1)", xmin, B_of(xmin))));
    out.push_back(number_claim("sqrt-kr-star", src("§7 example"), "(sqrt(kr))* = 1.41 nu", "sqrt of the minimising kr/nu^2",
                               1.41, std::sqrt(xmin), 0.005, " nu"));
    const double Tstar = 2 * std::numbers::pi / (std::sqrt(xmin) * nu) / 60;
    out.push_back(number_claim("T-star", src("§7 example"), "T* = 2 pi/(sqrt(kr))* = 60 min", "with nu = g/sqrt(gR)", 60, Tstar,
                               0.5, " min"));
    const double Wm = 2 * B_of(xmin) * 15.0 / constants::roitenberg_sqrt_gR;  // (7.37), v_m = 15 m/s
    out.push_back(number_claim("Wm-example-rad", src("§7 example"), "W_m(inf) = 4.25e-3 rad at v_m = 15 m/s",
                               "(7.37) at the minimising kr, sqrt(gR) = 7904.46 m/s", 4.25e-3, Wm, 0.005e-3, " rad"));
    out.push_back(number_claim("Wm-example-arcmin", src("§7 example"), "W_m(inf) = 14.5' at v_m = 15 m/s",
                               "(7.37) at the minimising kr", 14.5, Wm / constants::arcmin, 0.05, "'",
                               fmt("%.3f' (%.4e rad); the printed 4.25e-3 rad is itself 14.61'", Wm / constants::arcmin, Wm)));
    out.push_back(number_claim("vs-one-gyro", src("§7 example"), "against Bulgakov's one-gyro pendulum (25') almost 2 times smaller",
                               "25' / W_m(inf)", 2.0, 25.0 / (Wm / constants::arcmin), 0.5, "x",
                               fmt("ratio %.3f: 'almost 2' holds loosely", 25.0 / (Wm / constants::arcmin))));
    const double taus = 2 * std::numbers::pi / (1.73 * nu);
    out.push_back(number_claim("damping-time", src("§7 example"), "tau_s = 2 pi/s = 48 min 44 s gives s = 1.73 nu",
                               "2 pi/(48 min 44 s)/nu", 1.73, 2 * std::numbers::pi / 2924.0 / nu, 0.005, " nu",
                               fmt("s = %.4f nu; conversely 2 pi/(1.73 nu) = %.1f s (48 min 44 s = 2924 s)",
                                   2 * std::numbers::pi / 2924.0 / nu, taus)));
    out.push_back(number_claim("inv-sqrt-gR", src("(7.38)"), "1/sqrt(gR) = 1.27e-4 s/m", "1/7904.46", 1.27e-4,
                               1 / constants::roitenberg_sqrt_gR, 0.005e-4, " s/m"));
    // §8: C1 > C0 for kr > 1.25 nu^2 (Fig. 10).  §8 works for kr > ν² (λ + ε in the second
    // quadrant); at kr = ν² exactly π − ε − λ = 0, f2 = 1 and C1 = C0.  Scan (ν², 3ν²] for the
    // last kr where C1 <= C0: the threshold above which C1 > C0.
    double threshold = 1.0;
    for (double x = 1.0005; x <= 3.0; x += 0.0005) {
      const auto r = table1_row(x, sn);
      if (r[11] <= r[12]) threshold = x;
    }
    const auto at = table1_row(1.15, sn);
    out.push_back(number_claim("C1-exceeds-C0", src("§8, Fig. 10"), "C1 > C0 for kr > 1.25 nu^2 (tau_s = 48 min 44 s)",
                               "(8.14) against (8.7) at s = 1.73 nu, scanned over (nu^2, 3 nu^2]", 1.25, threshold, 0.05, " nu^2",
                               fmt("C1 > C0 on all of (nu^2, 3 nu^2]; at kr = nu^2, C1 = C0 (f2 = 1); e.g. kr = 1.15 nu^2: "
                                   "C1 = %.4f > C0 = %.4f (Table 1 prints 1.52 > 1.48 there too)", at[11], at[12])));
  }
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

}  // namespace

void register_roitenberg_ballistic_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r7-worst-case", "Bulgakov's worst-case manoeuvre: accumulated ballistic deviation",
               "Roitenberg (1943)", "§7-§8", "(7.7)-(7.39), (8.7), (8.11)-(8.15), Table 1", CaseKind::exact,
               "the Duhamel solution (7.19) for the jump history (exact), mapped to w1, theta1 by (7.9), (7.12)"},
      std::vector<ParamSpec>{
          {"s_nu", 1.73, "", "s / nu (nu^2 = g/R); the paper's example 1.73", Domain::nonnegative},
          {"kr_nu2", 2.0, "", "kr / nu^2; the paper's minimum of B at 2", Domain::positive},
          {"k_over_r", 1.0, "", "k / r (W depends on kr only)", Domain::positive},
          {"g", constants::roitenberg_g, "m/s^2", "gravity", Domain::positive},
          {"R", constants::roitenberg_R, "m", "Earth radius (sqrt(gR) = 7904.46 m/s)", Domain::positive},
          {"U", constants::roitenberg_U, "rad/s", "Earth rate", Domain::nonnegative},
          {"phi_deg", 45.0, "deg", "latitude", Domain::any},
          {"vm", 15.0, "m/s", "full speed v_m (30 knots as the paper rounds it)", Domain::positive},
          {"chi_deg", 30.0, "deg", "direction of the line of motion, from east", Domain::any},
          {"reversals", 6.0, "", "number of reversals N", Domain::count},
          {"T", 0.0, "s", "evaluation time (0: sigma_N + half a free period)", Domain::nonnegative},
          {"n_out", 400.0, "", "number of output intervals on [0, T]", Domain::count},
      },
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const Setup s = setup(v);
        const VelocityHistory h = worst_history(s, s.reversals, s.T);
        const State4 x0 = no_deviation_state(s.gp, h.velocity(0));
        Problem<4> pr = make_geographic_problem(s.gp, h, x0, uniform_times(0, s.T, static_cast<int>(v.at("n_out"))));
        return std::make_unique<ProblemCaseRun<4>>(
            kGeoNames, std::move(pr), std::nullopt, [s, h](double t) { return geographic_state(s, h, t); },
            std::sqrt(s.bp.k * s.bp.r) + s.bp.s);
      },
      worst_case_claims, worst_case_figures, worst_case_tables));
}

}  // namespace gyro
