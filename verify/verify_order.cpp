// The order rule of a fixed-step solver, and the fixed-step contract it relies on.
//
// The contract (docs/verification-rules.md): a fixed-step solver given dt takes no step longer
// than dt and ends a step exactly on every output time and every restart of the time line (a
// breakpoint or jump); how it places its steps between those stops is its own choice — equal
// steps, steps of dt with a shortened last one (odeint's integrate_times), or outputs reached on
// a copy of the state off its own grid (the built-in rk4).
//
// The rule measures where that choice makes no difference.  The order runs do not use the case's
// output grid (often finer than the coarsest rung: five-second outputs against 6.7 s steps, and
// an honest integrate_times then takes the output spacing, not dt, as its step) but a grid of
// their own: each piece [a, b] of the time line cut at a + i D, D the coarsest rung, which every
// rung divides (dt = D / 2^k; the grid's spacing is D less one part in 1e9, see order_grid).
// Between two stops every honest placement then takes the same D / dt steps of dt, except in each piece's last interval
// (shorter than D); the share of the span those remainders cover is reported with the verdict.  The observed order is
// the least-squares log-log slope over the rungs, within kOrderTol of the declared order; the slope of every halving is
// stored beside it.
#include "gyrobench/ode/interrupt.hpp"
#include "verify_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gyro {

std::vector<double> dt_ladder(const CaseRun& run) {
  const double rate = run.fastest_rate();
  return {0.2 / rate, 0.1 / rate, 0.05 / rate, 0.025 / rate};
}

namespace detail {

namespace {

// The pieces' lengths: [t0, first restart], ..., [last restart, last output time].
std::vector<std::pair<double, double>> pieces(const CaseRun& run) {
  const auto& ts = run.times();
  std::vector<std::pair<double, double>> p;
  double a = ts.front();
  for (double r : run.restarts()) {
    p.emplace_back(a, r);
    a = r;
  }
  p.emplace_back(a, ts.back());
  return p;
}

struct OrderGrid {
  std::vector<double> times;
  double spacing = 0;
  double remainder_share = 0;  // of the span, in the pieces' last (shorter) intervals
};

OrderGrid order_grid(const CaseRun& run, const std::vector<std::pair<double, double>>& ps, double D) {
  const double span = run.times().back() - run.times().front();
  OrderGrid g;
  // A whole number of the coarsest rung, less one part in 1e9: an interval then holds its
  // 2^k steps of dt with a margin over the rounding of t += dt and of (t1 - t0) / dt, so that
  // neither a loop of steps of dt nor ceil((t1 - t0) / dt) adds a step of nothing (or a second
  // step of half the length) where the division came out a hair above the whole number.
  // No more outputs than the case's own grid has: where that grid is coarser than D, the spacing
  // is the multiple of D nearest above its spacing (every rung still divides it).  More outputs
  // would only add the rounding of a reference propagated from output to output (an expm
  // reference over 3781 outputs instead of 451 holds 3e-14 where rk4's finest rung is 2e-14).
  const double most = std::max<double>(10, static_cast<double>(run.times().size()));
  g.spacing = D * std::max(1.0, std::ceil(span / D / most)) * (1 - 1e-9);
  g.times.push_back(run.times().front());
  double rem = 0;
  for (const auto& [a, b] : ps) {
    // a + i spacing, short of b by more than rounding (a point within 1e-9 spacing is b itself).
    const double whole = std::floor((b - a) / g.spacing * (1 + 1e-12));
    for (double i = 1; i <= whole && a + i * g.spacing < b - 1e-9 * g.spacing; ++i)
      g.times.push_back(a + i * g.spacing);
    g.times.push_back(b);
    rem += std::max(0.0, (b - a) - whole * g.spacing);
  }
  g.times.erase(std::unique(g.times.begin(), g.times.end()), g.times.end());
  g.remainder_share = span > 0 ? rem / span : 0;
  return g;
}

// The fewest steps the contract allows at dt: each piece needs ceil(L / dt) at least.
long contract_steps(const std::vector<std::pair<double, double>>& ps, double dt) {
  double n = 0;
  for (const auto& [a, b] : ps) n += std::max(1.0, std::ceil((b - a) / dt - 1e-9));
  return static_cast<long>(std::min(n, 9e18));
}

std::string slopes_text(const std::vector<LadderPoint>& ladder) {
  std::string s;
  for (const auto& p : ladder)
    if (p.pair_slope) s += (s.empty() ? "" : ", ") + fmt::format("{:.2f}", *p.pair_slope);
  return s;
}

}  // namespace

VerifyRow verify_order(const std::string& case_id, const CaseRun& run, const SolverInfo& s) {
  VerifyRow r = base_row(case_id, s, "order");
  r.expected = s.order;
  const double u = run.reference_uncertainty();
  const double floor = std::max(kRoundoffFloor, 10 * u);
  const std::vector<double> dts = dt_ladder(run);
  const auto ps = pieces(run);
  const OrderGrid grid = order_grid(run, ps, dts.front());
  r.rule = fmt::format(
      "observed order = {} +- {:.2f}: the least-squares log-log slope of the error over dt = D/2^k, k = 0..{}, "
      "on outputs at a + i x {:.4g} s in every piece [a, b] of the time line (whole steps of every rung: any honest "
      "placement of steps takes the same ones)",
      s.order, kOrderTol, dts.size() - 1, grid.spacing);
  r.ladder_parameter = "dt";
  ErrorMetrics m;
  Counters c;
  // A rung whose steps exceed the budget is not run (a long recorded track): the ladder keeps the
  // rungs that fit, and says which it skipped and why.
  const long budget = step_budget(SolverOptions{}.max_steps, static_cast<long>(run.restarts().size()));
  std::string skipped;
  for (double dt : dts) {
    interruption_point_now();
    const long need = contract_steps(ps, dt);
    if (need > budget) {
      skipped +=
          fmt::format("{}dt = {:.4g} s ({:.3g} steps)", skipped.empty() ? "" : ", ", dt, static_cast<double>(need));
      continue;
    }
    SolverOptions o;
    o.dt = dt;
    if (!measure(run, s, o, r, m, c, &grid.times, true, need)) break;  // history: the finest rung's
    r.ladder.emplace_back(dt, m.linf_rel, c.rhs_evals, c.steps_accepted);
    r.errors = m;
    r.counters = c;
  }
  if (!skipped.empty())
    skipped = fmt::format("; not run, over the step budget of {:.3g} steps: {}", static_cast<double>(budget), skipped);
  if (r.verdict == Verdict::fail || r.verdict == Verdict::not_applicable) {
    r.detail += skipped;
    return r;
  }
  if (r.ladder.empty()) {
    r.verdict = Verdict::not_applicable;
    r.detail = "order not measurable on this case: no rung of the ladder fits the step budget" + skipped;
    return r;
  }
  // Rungs within 10 x a numerical reference's uncertainty show no order.  Against a closed form
  // (u = 0) every rung counts unless all are at the round-off floor: rk4 keeps its power law down
  // to 6e-14 (zigzag-20-20), below the 1e-12 that the floor allows for rounding.
  std::vector<double> xs, ys;
  bool all_floor = true;
  for (const auto& p : r.ladder) all_floor = all_floor && p.rel_error <= floor;
  for (auto& p : r.ladder)
    if (u > 0 ? p.rel_error > floor : !all_floor) {
      p.used = true;
      xs.push_back(p.parameter);
      ys.push_back(p.rel_error);
    }
  set_pair_slopes(r.ladder);
  const double worst = std::max_element(r.ladder.begin(), r.ladder.end(), [](const auto& x, const auto& y) {
                         return x.rel_error < y.rel_error;
                       })->rel_error;
  if (xs.size() < 2 || std::any_of(ys.begin(), ys.end(), [](double y) { return !(y > 0); })) {
    for (auto& p : r.ladder) p.used = false;
    r.verdict = Verdict::not_applicable;
    r.detail = fmt::format(
        "order not measurable on this case: {} of {} rungs above the floor {:.1e} ({}; largest rel linf {:.2e})",
        xs.size(), r.ladder.size(), floor, u > 0 ? "10 x the reference's uncertainty" : "rounding", worst);
    r.detail += skipped;
    return r;
  }
  judged(r, "order", loglog_slope(xs, ys), BoundKind::within, kOrderTol);
  r.verdict = std::abs(*r.measured - s.order) <= kOrderTol ? Verdict::pass : Verdict::fail;
  r.detail = fmt::format("observed order {:.3f} over {} rungs (per halving {}), finest rel linf {:.2e}", *r.measured,
                         xs.size(), slopes_text(r.ladder), ys.back());
  if (grid.remainder_share > 1e-9)
    r.detail += fmt::format("; the pieces' last intervals, where placements differ, cover {:.1f}% of the span",
                            100 * grid.remainder_share);
  r.detail += skipped;
  return r;
}

}  // namespace detail

}  // namespace gyro
