// Case files for Ishlinsky's gyroframe (Merkin (1963) §5), the case (gyroframe_spec.cpp
// reads the file): checking that the chosen moments can be realised along the whole motion, and
// the case itself, whose reference is two high-order solvers of different families with their
// disagreement as the reference's uncertainty (case_file.hpp).
//
// ODE: (5.1) solved for the rates of α, β, γ, ε, with φ, λ by (2.6); state (α, β, γ, ε, φ, λ).
// Start: the equilibrium of the moments at the start ((5.3): α = β = γ = 0, 2B cos ε = ml w*_y/ω;
// (5.4): β the stationary tilt, 2B cos ε = ml V) plus the file's offsets.  Interval: [0, t_end].
// Invariant (Merkin's moments): α = β = γ = 0 for any motion.
#include "gyrobench/cases/merkin/gyroframe_case.hpp"
#include "reader.hpp"

#include "gyrobench/verify/problem_case.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include <map>
#include <mutex>
#include <numbers>

namespace gyro::case_file_detail {

namespace {

using namespace merkin;

// The solvers of the reference (gyrobench/verify/reference_solvers.hpp): an explicit
// Runge–Kutta pair of order 8 and Bulirsch–Stoer extrapolation (two families), each at rtol
// 1e-13 — two decades below verify's tightest rung.
inline constexpr ReferenceKind kRefA = ReferenceKind::tight;
inline constexpr ReferenceKind kRefB = ReferenceKind::extrapolation;
inline constexpr double kRefRtol = 1e-13;

// The reference of a gyroframe case file, in one line (the case's `reference`).
inline std::string gyroframe_reference_text() {
  return fmt::format(
      "{} and {} at rtol {:.0e} (two families), their largest disagreement reported as the reference's "
      "uncertainty and added to every bound",
      reference_solver(kRefA).id, reference_solver(kRefB).id, kRefRtol);
}

ShipMotion motion_of(const GyroframeFileSpec& g) {
  return gyroframe_case::swinging_motion(g.speed, g.speed_swing, 2 * std::numbers::pi / g.speed_swing_period, g.course,
                                         g.course_swing, 2 * std::numbers::pi / g.course_swing_period);
}

// cos ε the chosen moments ask for at latitude φ and velocity v (NaN where undefined).
double cos_eps(const GyroframeFileSpec& g, double phi, const ShipVelocity& v) {
  if (g.frame.moments == Moments::merkin) return merkin_cos_eps(g.frame, frame_inputs(g.earth, phi, v));  // (5.3)
  // (5.4): 2B cos ε = ml V, V the horizontal absolute velocity (2.5).
  const double Vx = v.vE + R1(g.earth, phi) * g.earth.U * std::cos(phi), Vy = v.vN;
  return g.frame.ml * std::hypot(Vx, Vy) / (2 * g.frame.B);
}

// The motion's latitude along [0, t_end] by (2.6) (classic RK4 at 10 s: a range check, not a
// result), and at each of 2000 instants and every output time: |φ| ≤ 80° and the moments
// realisable, 1e-6 < |cos ε| < 0.999 — where cos ε reaches 0 or 1, (5.1) divides by 0 and a
// solver only creeps on until its step budget.  Refused before any work.
void check_motion(const GyroframeFileSpec& g, double t_end, const std::vector<double>& outputs,
                  const std::string& name) {
  const ShipMotion m = motion_of(g);
  std::vector<double> ts = uniform_times(0, t_end, 2000);
  ts.insert(ts.end(), outputs.begin(), outputs.end());
  std::sort(ts.begin(), ts.end());
  double t = 0, phi = g.lat0;
  auto dphi = [&](double tt, double p) { return m(tt).vN / R2(g.earth, p); };
  // Steps of 10 s, or of t_end / 10^5 on a long motion: at most 10^5 steps and one per instant.
  const double step = std::max(10.0, t_end * 1e-5);
  for (double target : ts) {
    while (t < target) {
      const double h = std::min(step, target - t);
      const double k1 = dphi(t, phi), k2 = dphi(t + h / 2, phi + h / 2 * k1), k3 = dphi(t + h / 2, phi + h / 2 * k2),
                   k4 = dphi(t + h, phi + h * k3);
      phi += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += h;
    }
    if (!(std::abs(phi) <= 80 * constants::deg))
      throw CaseFileError(
          fmt::format("{}: the motion reaches latitude {:.1f} deg at t = {:.6g} s; the gyroframe "
                      "runs within 80 deg of the equator: shorten [output] t_end_s",
                      name, phi / constants::deg, t));
    const double c = cos_eps(g, phi, m(t));
    if (!std::isfinite(c) || std::abs(c) >= 0.999 || std::abs(c) < 1e-6)
      throw CaseFileError(fmt::format(
          "{}: the moments {} need 0 < |cos eps| < 1 along the motion; at t = {:.6g} s (latitude {:.2f} deg) cos eps "
          "= {:.4g}{}",
          name, g.frame.moments == Moments::merkin ? "(5.3)" : "(5.4)", t, phi / constants::deg, c,
          std::abs(c) >= 0.999 ? ": raise B/ml"
                               : ": the frame degenerates here (a ship at rest, or no transverse force)"));
  }
}

}  // namespace

namespace {

// Rates for the fixed-step ladder: the frame's own oscillation sqrt(ml g ω1 / (2B |cos ε|))
// with ω1 ~ U + v/a, the motion's swings, and at least the Schuler frequency sqrt(g/a).
double fastest_rate(const GyroframeFileSpec& g, double eps0) {
  const double w1 = g.earth.U + (g.speed + g.speed_swing) / g.earth.a;
  return std::max({std::sqrt(g.earth.g / g.earth.a),
                   std::sqrt(g.frame.ml * g.earth.g * w1 / (2 * g.frame.B * std::abs(std::cos(eps0)))),
                   g.speed_swing > 0 ? 2 * std::numbers::pi / g.speed_swing_period : 0.0,
                   g.course_swing != 0 ? 2 * std::numbers::pi / g.course_swing_period : 0.0});
}

// The times the reference is computed at by both solvers: every time verify asks for (the
// output grid, its 10- and 99-interval grids).
std::vector<double> reference_grid(const std::vector<double>& times) {
  std::vector<double> grid = times;
  for (int n : {10, 99}) {
    const std::vector<double> extra = uniform_times(times.front(), times.back(), n);
    grid.insert(grid.end(), extra.begin(), extra.end());
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  return grid;
}

// The run: (5.1) along the motion, its reference by both solvers on the reference grid (by the
// first alone elsewhere, from the start), their disagreement the reference's uncertainty.
std::unique_ptr<CaseRun> gyroframe_run(const GyroframeFileSpec& g, const ShipMotion& m, const State<6>& x0,
                                       const std::vector<double>& times, double rate) {
  Problem<6> pr = make_gyroframe_problem(g.earth, g.frame, m, x0, times);
  const std::vector<double> grid = reference_grid(times);
  SolverOptions o;
  o.rtol = kRefRtol;
  o.atol = kRefRtol * std::max(1.0, std::abs(x0[3]));
  // Computed when first asked, not when the case is built: a solver that does not apply (expm
  // on this nonlinear case) is said at once, before the two reference solves' work.
  struct Table {
    std::once_flag once;
    std::map<double, State<6>> at;
    double uncertainty = 0;
  };
  auto table = std::make_shared<Table>();
  auto ensure = [table, pr, grid, o] {
    std::call_once(table->once, [&] {
      Problem<6> at = pr;
      at.times = grid;
      const SolveResult<6> a = solve_reference<6>(kRefA, at, o), b = solve_reference<6>(kRefB, at, o);
      for (const auto* r : {&a, &b})
        if (r->status != SolveStatus::ok)
          throw CaseInputError(std::string("the gyroframe's reference (") +
                               reference_solver(r == &a ? kRefA : kRefB).id + ") failed: " + r->message);
      double scale = 0, diff = 0;
      for (std::size_t i = 0; i < grid.size(); ++i) {
        table->at[grid[i]] = a.states[i];
        for (std::size_t k = 0; k < 6; ++k) {
          scale = std::max(scale, std::abs(a.states[i][k]));
          diff = std::max(diff, std::abs(a.states[i][k] - b.states[i][k]));
        }
      }
      table->uncertainty = scale > 0 ? diff / scale : diff;
    });
  };
  auto reference = [table, ensure, pr, o](double t) {
    ensure();
    if (auto it = table->at.find(t); it != table->at.end()) return it->second;
    Problem<6> one = pr;
    one.times = {t};
    const SolveResult<6> r = solve_reference<6>(kRefA, one, o);
    if (r.status != SolveStatus::ok) throw CaseInputError("the gyroframe's reference failed: " + r.message);
    return r.states.back();
  };
  auto run = std::make_unique<ProblemCaseRun<6>>(gyroframe_case::kNames, std::move(pr), std::nullopt, reference, rate);
  run->set_reference_uncertainty(std::function<double()>([table, ensure] {
    ensure();
    return table->uncertainty;
  }));
  return run;
}

}  // namespace

LoadedCase make_gyroframe_file_case(const CaseFileSpec& spec) {
  const GyroframeFileSpec g = *spec.gyroframe;
  const std::vector<double> times = uniform_times(0, spec.t_end, spec.intervals);
  check_motion(g, spec.t_end, times, spec.info.section);
  const ShipMotion m = motion_of(g);
  double eps0 = 0, beta0 = 0;
  if (g.frame.moments == Moments::ishlinsky) beta0 = gyroframe_case::ishlinsky_tilt(g.earth, g.lat0, g.frame.R_sphere);
  eps0 = g.eps0 ? *g.eps0 : std::acos(cos_eps(g, g.lat0, m(0)));
  const State<6> x0{g.d_alpha, beta0 + g.d_beta, g.d_gamma, eps0, g.lat0, g.lon0};
  const double rate = fastest_rate(g, eps0);
  auto build = [g, m, x0, times, rate](const ParamMap&) { return gyroframe_run(g, m, x0, times, rate); };
  LoadedCase out;
  CaseInfo info = spec.info;
  info.reference = gyroframe_reference_text();
  out.c = std::make_unique<FunctionCase>(info, std::vector<ParamSpec>{}, build);
  out.solvers = spec.solvers;
  out.inputs = spec.inputs;
  return out;
}

}  // namespace gyro::case_file_detail
