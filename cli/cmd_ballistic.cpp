// gyrobench ballistic: an instrument designer's calculator for Roitenberg's §7–§9 — the
// worst-case accumulated ballistic deviation and the coefficients of Table 1 for given damping
// and free period.
#include "args.hpp"
#include "output.hpp"

#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/models/constants.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

namespace gyro::cli {

namespace {

struct Result {
  double s_nu, kr_nu2;
  bool aperiodic = false;
  roitenberg::WorstCase w{};
  double Wm_rad = 0, t1_s = 0, inv_1mD = 1;
  bool sigma1_positive = true;
};

Result compute(double s_nu, double kr_nu2, double vm, double sqrt_gR, double g) {
  const double nu = g / sqrt_gR;
  Result r{s_nu, kr_nu2};
  const double disc = kr_nu2 - 0.25 * s_nu * s_nu;
  if (disc < -1e-12 * kr_nu2)
    throw UsageError("ballistic: kr < s^2/4 is beyond the aperiodic limit: the formulas of §7 need kr >= s^2/4");
  const double root = std::sqrt(kr_nu2);
  // Within 1e-12 of kr = s²/4 (the rounding of the given s and kr) the instrument is taken at
  // the limit itself, sqrt(kr) = s/2, where the formulas (7.20)-(7.38) have their q → 0 limits;
  // the result is continuous from above (the error of the formulas is O(q²) there).
  r.aperiodic = std::abs(disc) <= 1e-12 * kr_nu2;
  r.w = roitenberg::worst_case({r.aperiodic ? 2 * root : s_nu, root, root, 1.0, 1.0});  // units of ν: ν = g = 1
  r.Wm_rad = 2 * r.w.B * vm / sqrt_gR;                                                  // (7.37)
  r.t1_s = r.w.t1 / nu;
  r.sigma1_positive = r.w.t1 > 0;  // σ_1 of (7.28) is t1 of (8.11)
  const double values[] = {r.w.q,  r.w.lambda, r.w.sin_eps, r.w.eps, r.w.D,    r.w.f1,
                           r.w.f2, r.w.B,      r.w.C1,      r.w.C0,  r.Wm_rad, r.Wm_rad / constants::arcmin,
                           r.t1_s, nu};
  for (double x : values)
    if (!std::isfinite(x))
      throw UsageError(
          fmt::format("ballistic: s = {:.6g} nu, kr = {:.6g} nu^2, v_m = {:.6g} m/s are outside the range where the "
                      "formulas (7.20)-(7.38) are finite in double precision",
                      s_nu, kr_nu2, vm));
  // 1/(1 − D) with 1 − D = −expm1(−π tg λ) (7.34): accurate for a small s, 1 at the limit.
  r.inv_1mD = r.aperiodic ? 1.0 : 1 / -std::expm1(-std::numbers::pi * 0.5 * s_nu / r.w.q);
  if (!std::isfinite(r.inv_1mD))
    throw UsageError(
        fmt::format("ballistic: s = {:.6g} nu is too small: 1/(1 - D) is not finite in double precision", s_nu));
  return r;
}

double minimize_b(double s_nu) {
  auto B = [&](double x) {
    const double rt = std::sqrt(x);
    return roitenberg::worst_case({s_nu, rt, rt, 1.0, 1.0}).B;
  };
  const double a = std::max(1.0, 0.25 * s_nu * s_nu) * (1 + 1e-9), b = std::max(50.0, 4 * a);
  return roitenberg::brent_min(B, a, b);  // as the §7 claim
}

struct BallisticSettings {
  double s_nu = NAN, kr_nu2 = NAN, tau = NAN, period = NAN, vm = 15, sqrt_gR = constants::roitenberg_sqrt_gR,
         g = constants::roitenberg_g;
  bool json = false, minimize = false;
};

// The instrument's s/nu and kr/nu^2 from the options (--tau-s-min and --period-min converted,
// --minimize-b's kr found), each checked: UsageError for what the formulas cannot take.
void resolve_instrument(BallisticSettings& set) {
  double &s_nu = set.s_nu, &kr_nu2 = set.kr_nu2;
  const double tau = set.tau, period = set.period, vm = set.vm, sqrt_gR = set.sqrt_gR, g = set.g;
  const bool minimize = set.minimize;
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
    // The search runs over kr from the aperiodic limit s^2/4 up: that limit must be a number.
    if (!(s_nu <= 1e6))
      throw UsageError(
          fmt::format("ballistic: --minimize-b: s = {:g} nu is out of range (the search for kr starts "
                      "at s^2/4; s must be at most 1e6 nu)",
                      s_nu));
    kr_nu2 = minimize_b(s_nu);
  }
  if (std::isnan(kr_nu2)) throw UsageError("ballistic: --kr-nu2 or --period-min is required");
  if (!std::isfinite(kr_nu2) || !std::isfinite(s_nu))
    throw UsageError(fmt::format("ballistic: the inputs give s = {:g} nu, kr = {:g} nu^2: out of range", s_nu, kr_nu2));
  if (!(kr_nu2 > 0)) throw UsageError("ballistic: kr must be > 0");
  if (s_nu == 0) throw UsageError("ballistic: s = 0 gives D = 1 and an unbounded accumulation (1/(1-D)); give s > 0");
}

std::string json_text(const Result& r, double vm, double sqrt_gR) {
  const auto& w = r.w;
  const double Wm_arcmin = r.Wm_rad / constants::arcmin;
  // Every number is finite (tg λ, infinite at the aperiodic limit, is null there): a non-finite
  // one is a bug, refused before anything is printed.
  nlohmann::ordered_json j = {{"s_nu", r.s_nu}, {"kr_nu2", r.kr_nu2}, {"aperiodic_limit", r.aperiodic},
                              {"q_nu", w.q},    {"lambda", w.lambda}, {"D", w.D},
                              {"B", w.B}};
  j["tg_lambda"] = r.aperiodic ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(std::tan(w.lambda));
  for (const auto& [k, v] : std::initializer_list<std::pair<const char*, double>>{{"sin_eps", w.sin_eps},
                                                                                  {"eps", w.eps},
                                                                                  {"one_over_1_minus_D", r.inv_1mD},
                                                                                  {"f1", w.f1},
                                                                                  {"f2", w.f2},
                                                                                  {"C1", w.C1},
                                                                                  {"C0", w.C0},
                                                                                  {"t1_s", r.t1_s}})
    j[k] = v;
  j["sigma1_positive"] = r.sigma1_positive;
  for (const auto& [k, v] : std::initializer_list<std::pair<const char*, double>>{
           {"Wm_rad", r.Wm_rad}, {"Wm_arcmin", Wm_arcmin}, {"vm", vm}, {"sqrt_gR", sqrt_gR}})
    j[k] = v;
  for (const auto& [k, v] : j.items())
    if (v.is_number_float() && !std::isfinite(v.get<double>())) throw std::logic_error("ballistic: non-finite " + k);
  std::ostringstream o;
  o << j.dump(1) << '\n';
  return o.str();
}

std::string table_text(const Result& r, double vm, double sqrt_gR, double nu, bool minimize) {
  const auto& w = r.w;
  const double Wm_arcmin = r.Wm_rad / constants::arcmin;
  std::ostringstream o;
  o << fmt::format("instrument: s = {:.6g} nu (tau_s = {:.6g} min), kr = {:.6g} nu^2 (free period {:.6g} min){}\n",
                   r.s_nu, 2 * std::numbers::pi / (r.s_nu * nu) / 60, r.kr_nu2,
                   2 * std::numbers::pi / (std::sqrt(r.kr_nu2) * nu) / 60, minimize ? "  [kr minimising B]" : "");
  if (r.aperiodic)
    o << "aperiodic limit sqrt(kr) = s/2: q = 0, and every quantity is the q -> 0 limit of its formula\n";
  o << fmt::format("  q/nu       {:10.6f}   (3.6)\n  lambda     {:10.6f}   (7.23)\n", w.q, w.lambda);
  if (r.aperiodic)
    o << "  tg lambda    infinite (q = 0)\n";
  else
    o << fmt::format("  tg lambda  {:10.6g}\n", std::tan(w.lambda));
  o << fmt::format("  sin eps    {:10.6f}   (7.39)\n  eps        {:10.6f}   (7.20)\n  D          {:10.6f}   (7.34)\n",
                   w.sin_eps, w.eps, w.D);
  o << fmt::format("  1/(1-D)    {:10.6g}\n  f2         {:10.6f}   (7.38)\n  f1         {:10.6f}   (7.38)\n", r.inv_1mD,
                   w.f2, w.f1);
  o << fmt::format("  B          {:10.6g}   (7.38)\n  C1         {:10.6f}   (8.14)\n  C0         {:10.6f}   (8.7)\n",
                   w.B, w.C1, w.C0);
  o << fmt::format("  t1         {:10.6g} s (8.11)\n", r.t1_s);
  o << fmt::format(
      "W_m(inf) = 2 B v_m/sqrt(gR) = {:.6e} rad = {:.6g} arcmin  (v_m = {:.4g} m/s, sqrt(gR) = {:.6g} m/s)  (7.37)\n",
      r.Wm_rad, Wm_arcmin, vm, sqrt_gR);
  if (!r.sigma1_positive)
    o << "note: sigma_1 = (pi - eps - lambda)/q < 0 here (kr <= nu^2): (7.38) counts a reversal that cannot "
         "happen, and the manoeuvre (7.28) does not reach it\n";
  return o.str();
}

int ballistic(BallisticSettings set) {
  resolve_instrument(set);
  const Result r = compute(set.s_nu, set.kr_nu2, set.vm, set.sqrt_gR, set.g);
  write_stdout(set.json ? json_text(r, set.vm, set.sqrt_gR)
                        : table_text(r, set.vm, set.sqrt_gR, set.g / set.sqrt_gR, set.minimize));
  return kExitOk;
}

}  // namespace

Action add_ballistic(CLI::App& app) {
  auto* cmd = app.add_subcommand("ballistic");
  cmd->description(
      "the worst-case ballistic deviation of one instrument (Roitenberg §7-§9)\n\n"
      "Roitenberg (1943) §7-§8 for one instrument: q/nu (3.6), lambda and tg lambda (7.23),\n"
      "sin eps (7.39) and eps (7.20), D (7.34), 1/(1-D), f1 and f2 (7.38), B (7.38), C1 (8.14),\n"
      "C0 (8.7), the worst-case deviation W_m(inf) = 2 B v_m/sqrt(gR) (7.37) in rad and arcmin, and\n"
      "t1 (8.11), the time of the largest deviation after a short manoeuvre.");
  auto set = std::make_shared<BallisticSettings>();
  auto* s =
      cmd->add_option("--s-nu", set->s_nu, "radial correction s in units of nu (nu^2 = g/R)")->check(finite_number());
  auto* tau = cmd->add_option("--tau-s-min", set->tau, "or the conventional damping time tau_s = 2 pi/s, minutes")
                  ->check(finite_number());
  auto* kr = cmd->add_option("--kr-nu2", set->kr_nu2, "kr in units of nu^2")->check(finite_number());
  auto* period = cmd->add_option("--period-min", set->period, "or the undamped free period 2 pi/sqrt(kr), minutes")
                     ->check(finite_number());
  s->excludes(tau);
  kr->excludes(period);
  cmd->add_option("--vm", set->vm, "full speed, m/s (the paper's 30 knots)")
      ->check(finite_number())
      ->capture_default_str();
  cmd->add_option("--sqrt-gR", set->sqrt_gR, "sqrt(gR), m/s (the paper's)")
      ->check(finite_number())
      ->capture_default_str();
  cmd->add_option("--g", set->g, "gravity, m/s^2; nu = g / sqrt(gR)")->check(finite_number())->capture_default_str();
  cmd->add_flag("--minimize-b", set->minimize,
                "find the kr/nu^2 that minimises B at the given s (Brent's method on kr > max(nu^2, s^2/4)) and "
                "report that instrument");
  cmd->add_flag("--json", set->json, "the same as one JSON object with these names");
  cmd->footer(
      "Domain: the formulas need an oscillatory vertical, kr >= s^2/4.  At the aperiodic limit\n"
      "sqrt(kr) = s/2 (within 1e-12) every quantity is the q -> 0 limit of its formula (lambda = eps =\n"
      "pi/2, D = 0, tg lambda infinite; B = ((1 + x)/sqrt(x)) exp(-(x - 1)/(x + 1)) with x = kr/nu^2,\n"
      "which tends to the paper's (9.5) sqrt(kr)/(e nu) only for kr >> nu^2); beyond it the command\n"
      "refuses.  Inputs for which a result is not finite in double precision are refused (exit 2).\n"
      "(7.28) presumes sigma_1 = (pi - eps - lambda)/q > 0, true for kr > nu^2; otherwise a note says\n"
      "that (7.38) is not attained by the manoeuvre (7.28).\n\n"
      "exit codes: 0 ok, 2 bad usage or input outside the domain.");
  return [set] { return ballistic(*set); };
}

}  // namespace gyro::cli
