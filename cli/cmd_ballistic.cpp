// gyrobench ballistic: an instrument designer's calculator for Roitenberg's §7–§9 — the
// worst-case accumulated ballistic deviation and the coefficients of Table 1 for given damping
// and free period.
#include "args.hpp"

#include "../reference/ballistic.hpp"
#include "../reference/constants.hpp"
#include "../verification/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

namespace gyro::cli {

namespace {

const char* kHelp = R"(usage: gyrobench ballistic (--s-nu X | --tau-s-min T) (--kr-nu2 Y | --period-min P)
                           [--vm V] [--sqrt-gR S] [--g G] [--minimize-b] [--json]

Roitenberg (1943) §7-§8 for one instrument: q/nu (3.6), lambda and tg lambda (7.23),
sin eps (7.39) and eps (7.20), D (7.34), 1/(1-D), f1 and f2 (7.38), B (7.38), C1 (8.14),
C0 (8.7), the worst-case deviation W_m(inf) = 2 B v_m/sqrt(gR) (7.37) in rad and arcmin, and
t1 (8.11), the time of the largest deviation after a short manoeuvre.

  --s-nu X        radial correction s in units of nu (nu^2 = g/R)
  --tau-s-min T   or the conventional damping time tau_s = 2 pi/s, minutes
  --kr-nu2 Y      kr in units of nu^2
  --period-min P  or the undamped free period 2 pi/sqrt(kr), minutes
  --vm V          full speed, m/s (default 15, the paper's 30 knots)
  --sqrt-gR S     sqrt(gR), m/s (default 7904.46, the paper's)
  --g G           gravity, m/s^2 (default 9.81); nu = g / sqrt(gR)
  --minimize-b    find the kr/nu^2 that minimises B at the given s (golden section on
                  kr > max(nu^2, s^2/4)) and report that instrument
  --json          the same as one JSON object with these names

Domain: the formulas need an oscillatory vertical, kr > s^2/4.  At the aperiodic limit
sqrt(kr) = s/2 the paper's limit (9.5)-(9.6) is given instead (B = sqrt(kr)/(e nu));
beyond it the command refuses.  (7.28) presumes sigma_1 = (pi - eps - lambda)/q > 0, true for
kr > nu^2; otherwise a note says that (7.38) is not attained by the manoeuvre (7.28).

exit codes: 0 ok, 2 bad usage or input outside the domain.
)";

struct Result {
  double s_nu, kr_nu2;
  bool aperiodic = false;
  roitenberg::WorstCase w{};
  double Wm_rad = 0, t1_s = 0;
  bool sigma1_positive = true;
};

Result compute(double s_nu, double kr_nu2, double vm, double sqrt_gR, double g) {
  const double nu = g / sqrt_gR;
  Result r{s_nu, kr_nu2};
  const double disc = kr_nu2 - 0.25 * s_nu * s_nu;
  if (disc < -1e-12 * kr_nu2)
    throw UsageError("ballistic: kr < s^2/4 is beyond the aperiodic limit: the formulas of §7 need kr > s^2/4");
  if (std::abs(disc) <= 1e-12 * kr_nu2) {
    // (9.5)-(9.6): q = 0, λ = π/2, D = 0, B = sqrt(kr)/(e ν).
    r.aperiodic = true;
    r.w.q = 0;
    r.w.lambda = std::numbers::pi / 2;
    r.w.D = 0;
    r.w.B = std::sqrt(kr_nu2) / std::numbers::e;
    r.Wm_rad = 2 * r.w.B * vm / sqrt_gR;
    return r;
  }
  const double root = std::sqrt(kr_nu2);
  r.w = roitenberg::worst_case({s_nu, root, root, 1.0, 1.0});  // units of ν: ν = g = 1
  r.Wm_rad = 2 * r.w.B * vm / sqrt_gR;                         // (7.37)
  r.t1_s = r.w.t1 / nu;
  r.sigma1_positive = roitenberg::reversal_sigma(r.w, 1) > 0;
  return r;
}

double minimize_b(double s_nu) {
  auto B = [&](double x) { const double rt = std::sqrt(x); return roitenberg::worst_case({s_nu, rt, rt, 1.0, 1.0}).B; };
  double a = std::max(1.0, 0.25 * s_nu * s_nu) * (1 + 1e-9), b = std::max(50.0, 4 * a);
  const double gr = (std::sqrt(5.0) - 1) / 2;
  double c = b - gr * (b - a), d = a + gr * (b - a);
  while (b - a > 1e-10 * b) {
    if (B(c) < B(d)) b = d;
    else a = c;
    c = b - gr * (b - a);
    d = a + gr * (b - a);
  }
  return 0.5 * (a + b);
}

}  // namespace

int cmd_ballistic(Args& args) {
  double s_nu = NAN, kr_nu2 = NAN, tau = NAN, period = NAN, vm = 15, sqrt_gR = constants::roitenberg_sqrt_gR,
         g = constants::roitenberg_g;
  bool json = false, minimize = false;
  while (!args.done()) {
    const auto a = args.next();
    if (is_help(a)) {
      std::cout << kHelp;
      return kExitOk;
    }
    if (a == "--s-nu") s_nu = parse_number(args.option(a), "--s-nu");
    else if (a == "--kr-nu2") kr_nu2 = parse_number(args.option(a), "--kr-nu2");
    else if (a == "--tau-s-min") tau = parse_number(args.option(a), "--tau-s-min");
    else if (a == "--period-min") period = parse_number(args.option(a), "--period-min");
    else if (a == "--vm") vm = parse_number(args.option(a), "--vm");
    else if (a == "--sqrt-gR") sqrt_gR = parse_number(args.option(a), "--sqrt-gR");
    else if (a == "--g") g = parse_number(args.option(a), "--g");
    else if (a == "--json") json = true;
    else if (a == "--minimize-b") minimize = true;
    else throw UsageError("ballistic: unknown option '" + std::string(a) + "'");
  }
  if (!(vm > 0) || !(sqrt_gR > 0) || !(g > 0)) throw UsageError("ballistic: --vm, --sqrt-gR and --g must be > 0");
  const double nu = g / sqrt_gR;
  if (!std::isnan(tau)) {
    if (!std::isnan(s_nu)) throw UsageError("ballistic: give --s-nu or --tau-s-min, not both");
    if (!(tau > 0)) throw UsageError("ballistic: --tau-s-min must be > 0");
    s_nu = 2 * std::numbers::pi / (tau * 60) / nu;  // τ_s = 2π/s (§7 example)
  }
  if (!std::isnan(period)) {
    if (!std::isnan(kr_nu2)) throw UsageError("ballistic: give --kr-nu2 or --period-min, not both");
    if (!(period > 0)) throw UsageError("ballistic: --period-min must be > 0");
    const double root = 2 * std::numbers::pi / (period * 60) / nu;
    kr_nu2 = root * root;
  }
  if (std::isnan(s_nu)) throw UsageError("ballistic: --s-nu or --tau-s-min is required");
  if (!(s_nu >= 0)) throw UsageError("ballistic: s must be >= 0");
  if (minimize) {
    if (!std::isnan(kr_nu2)) throw UsageError("ballistic: --minimize-b chooses kr itself; drop --kr-nu2/--period-min");
    if (!(s_nu > 0)) throw UsageError("ballistic: --minimize-b needs s > 0 (with s = 0, B has no minimum: D = 1)");
    kr_nu2 = minimize_b(s_nu);
  }
  if (std::isnan(kr_nu2)) throw UsageError("ballistic: --kr-nu2 or --period-min is required");
  if (!(kr_nu2 > 0)) throw UsageError("ballistic: kr must be > 0");
  if (s_nu == 0) throw UsageError("ballistic: s = 0 gives D = 1 and an unbounded accumulation (1/(1-D)); give s > 0");
  const Result r = compute(s_nu, kr_nu2, vm, sqrt_gR, g);
  const auto& w = r.w;
  const double Wm_arcmin = r.Wm_rad / constants::arcmin;
  if (json) {
    JsonWriter j(std::cout);
    j.begin_object().field("s_nu", r.s_nu).field("kr_nu2", r.kr_nu2).field("aperiodic_limit", r.aperiodic);
    j.field("q_nu", w.q).field("lambda", w.lambda).field("D", w.D).field("B", w.B);
    if (!r.aperiodic) {
      j.field("tg_lambda", std::tan(w.lambda)).field("sin_eps", w.sin_eps).field("eps", w.eps)
          .field("one_over_1_minus_D", 1 / (1 - w.D)).field("f1", w.f1).field("f2", w.f2).field("C1", w.C1)
          .field("C0", w.C0).field("t1_s", r.t1_s).field("sigma1_positive", r.sigma1_positive);
    }
    j.field("Wm_rad", r.Wm_rad).field("Wm_arcmin", Wm_arcmin).field("vm", vm).field("sqrt_gR", sqrt_gR);
    j.end_object();
    std::cout << '\n';
    return kExitOk;
  }
  std::printf("instrument: s = %.6g nu (tau_s = %.2f min), kr = %.6g nu^2 (free period %.2f min)%s\n", r.s_nu,
              2 * std::numbers::pi / (r.s_nu * nu) / 60, r.kr_nu2, 2 * std::numbers::pi / (std::sqrt(r.kr_nu2) * nu) / 60,
              minimize ? "  [kr minimising B]" : "");
  if (r.aperiodic) {
    std::printf("aperiodic limit sqrt(kr) = s/2 (9.5)-(9.6): q = 0, lambda = pi/2, D = 0, B = sqrt(kr)/(e nu) = %.6f\n", w.B);
  } else {
    std::printf("  q/nu       %10.6f   (3.6)\n  lambda     %10.6f   (7.23)\n  tg lambda  %10.6f\n", w.q, w.lambda, std::tan(w.lambda));
    std::printf("  sin eps    %10.6f   (7.39)\n  eps        %10.6f   (7.20)\n  D          %10.6f   (7.34)\n", w.sin_eps, w.eps, w.D);
    std::printf("  1/(1-D)    %10.6f\n  f2         %10.6f   (7.38)\n  f1         %10.6f   (7.38)\n", 1 / (1 - w.D), w.f2, w.f1);
    std::printf("  B          %10.6f   (7.38)\n  C1         %10.6f   (8.14)\n  C0         %10.6f   (8.7)\n", w.B, w.C1, w.C0);
    std::printf("  t1         %10.2f s (8.11)\n", r.t1_s);
  }
  std::printf("W_m(inf) = 2 B v_m/sqrt(gR) = %.6e rad = %.4f arcmin  (v_m = %.4g m/s, sqrt(gR) = %.6g m/s)  (7.37)\n",
              r.Wm_rad, Wm_arcmin, vm, sqrt_gR);
  if (!r.aperiodic && !r.sigma1_positive)
    std::printf("note: sigma_1 = (pi - eps - lambda)/q < 0 here (kr <= nu^2): (7.38) counts a reversal that cannot "
                "happen, and the manoeuvre (7.28) does not reach it\n");
  return kExitOk;
}

}  // namespace gyro::cli
