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
#include <limits>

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

// Marks the used rungs and sets their per-halving slopes.  n u bounds the rounding; it is often far
// below it (rk4 keeps its power law down to 6e-14 on zigzag-20-20), so a rung under that bound is
// still used where it continues the power law of the used rung before it — the slope into it
// within half of kOrderTol of the slope out of it, or of the slope into the rung before — and
// stands above ten times the reference's uncertainty and kContinuedFloor: rounding would bend
// the law (Cash-Karp at a fixed step on r4-rolling: 5.00, 4.99, then 1.13 at 6e-13).

void mark_used(std::vector<LadderPoint>& ladder, double u) {
  for (auto& p : ladder) p.pair_slope.reset();
  const auto slope = [&](std::size_t a, std::size_t b) {
    return std::log(ladder[a].rel_error / ladder[b].rel_error) / std::log(ladder[a].parameter / ladder[b].parameter);
  };
  for (auto& p : ladder) p.used = p.rel_error > rung_floor(u, p.steps);
  for (std::size_t k = 1; k < ladder.size(); ++k) {
    LadderPoint& p = ladder[k];
    if (p.used || !ladder[k - 1].used || !(p.rel_error > std::max(10 * u, kContinuedFloor))) continue;
    const double into = slope(k - 1, k);
    const bool after =
        k + 1 < ladder.size() && ladder[k + 1].rel_error > 0 && std::abs(slope(k, k + 1) - into) <= kOrderTol / 2;
    const bool before = k >= 2 && ladder[k - 2].used && std::abs(slope(k - 2, k - 1) - into) <= kOrderTol / 2;
    p.used = after || before;
  }
  set_pair_slopes(ladder);
}

// The rungs of the fit: the finest run of consecutive used rungs whose per-halving slopes agree
// with the finest one within half of kOrderTol (coarser rungs outside the asymptotic range drop out: Heun
// on m5-gyroframe-merkin gives 2.58, 2.40, 2.08, then 2.00, 2.00).  Returns [first, last], or an
// empty range.
std::pair<std::size_t, std::size_t> fit_range(const std::vector<LadderPoint>& ladder) {
  std::size_t last = ladder.size();
  while (last > 0 && !ladder[last - 1].used) --last;
  if (last < 2 || !ladder[last - 1].pair_slope) return {0, 0};
  const double finest = *ladder[last - 1].pair_slope;
  std::size_t first = last - 1;
  while (first > 0 && ladder[first].pair_slope && std::abs(*ladder[first].pair_slope - finest) <= kOrderTol / 2)
    --first;
  return {first, last - 1};
}

// The ladder's slopes have settled when its two finest per-halving slopes differ by at most half
// the order tolerance: a slope converging like p + c 2^-k is then within about that of its limit.
bool settled(const std::vector<LadderPoint>& ladder) {
  const auto [first, last] = fit_range(ladder);
  if (last < first + 2) return false;
  return std::abs(*ladder[last].pair_slope - *ladder[last - 1].pair_slope) <= kOrderTol / 2;
}

// The verdict on a measured ladder: the slope fitted over fit_range, within kOrderTol of the
// declared order; fewer than three rungs in that range is "not measurable", with the reason.
void judge_order(VerifyRow& r, const SolverInfo& s, double u, double remainder_share, const std::string& skipped) {
  mark_used(r.ladder, u);
  const auto [first, last] = fit_range(r.ladder);
  const double worst = std::max_element(r.ladder.begin(), r.ladder.end(), [](const auto& x, const auto& y) {
                         return x.rel_error < y.rel_error;
                       })->rel_error;
  const long n_used = std::count_if(r.ladder.begin(), r.ladder.end(), [](const auto& p) { return p.used; });
  // The two finest per-halving slopes of the used rungs, where there are two.
  std::vector<double> finest;
  for (const auto& p : r.ladder)
    if (p.used && p.pair_slope) finest.push_back(*p.pair_slope);
  const std::string slopes = slopes_text(r.ladder);
  // Not yet in the asymptotic range: the finest slopes still move towards the declared order and
  // the ladder can go no finer (the rounding floor, the budget or its last rung).
  const bool approaching = finest.size() >= 2 && !settled(r.ladder) && std::abs(finest.back() - s.order) > kOrderTol &&
                           std::abs(finest.back() - s.order) < std::abs(finest[finest.size() - 2] - s.order);
  if (approaching || n_used < 3) {
    for (auto& p : r.ladder) p.used = false;
    for (auto& p : r.ladder) p.pair_slope.reset();
    r.verdict = Verdict::not_applicable;
    if (approaching)
      r.detail = fmt::format(
          "order not measurable on this case: the per-halving slopes ({}) still move towards {} where the ladder "
          "ends (the rounding floor, the step budget or its {} rungs)",
          slopes, s.order, kMaxRungs);
    else
      r.detail = fmt::format(
          "order not measurable on this case: {} of {} rungs above 10 x the rounding of their steps{} (largest rel "
          "linf {:.2e})",
          n_used, r.ladder.size(), u > 0 ? fmt::format(" and 10 x the reference's uncertainty {:.1e}", u) : "", worst);
    r.detail += skipped;
    return;
  }
  if (last < first + 2) {
    // Slopes that have not settled and are not on their way to the declared order (or already
    // within kOrderTol of it): the finest one is the method's order as far as the ladder can tell.
    judged(r, "order", finest.back(), BoundKind::within, kOrderTol);
    r.verdict = std::abs(finest.back() - s.order) <= kOrderTol ? Verdict::pass : Verdict::fail;
    r.detail = fmt::format(
        "observed order {:.3f} at the finest halving (the per-halving slopes ({}) differ by more than {:.3f}: only the "
        "finest is taken)",
        finest.back(), slopes, kOrderTol / 2);
    r.detail += skipped;
    return;
  }
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < r.ladder.size(); ++i) {
    LadderPoint& p = r.ladder[i];
    p.used = i >= first && i <= last;
    if (!p.used) continue;
    xs.push_back(p.parameter);
    ys.push_back(p.rel_error);
  }
  for (std::size_t i = 0; i <= first; ++i) r.ladder[i].pair_slope.reset();
  for (std::size_t i = last + 1; i < r.ladder.size(); ++i) r.ladder[i].pair_slope.reset();
  judged(r, "order", loglog_slope(xs, ys), BoundKind::within, kOrderTol);
  r.verdict = std::abs(*r.measured - s.order) <= kOrderTol ? Verdict::pass : Verdict::fail;
  r.detail = fmt::format("observed order {:.3f} over {} rungs (per halving {}), finest rel linf {:.2e}", *r.measured,
                         xs.size(), slopes_text(r.ladder), ys.back());
  if (first > 0 || last + 1 < r.ladder.size())
    r.detail += fmt::format("; {} coarser and {} finer rung(s) not fitted (outside the settled slopes, or at rounding)",
                            first, r.ladder.size() - 1 - last);
  if (remainder_share > 1e-9)
    r.detail += fmt::format("; the pieces' last intervals, where placements differ, cover {:.1f}% of the span",
                            100 * remainder_share);
  r.detail += skipped;
}

}  // namespace

double coarsest_order_rung(double rate, int order) {
  // Up to order 4, 0.2 / rate (rk4 leaves ~(0.025)^4 at the fourth rung); above, the step at which
  // an order-p method's fourth rung leaves what rk4's does, 8 x 0.025^(4/p) / rate (0.42 at order
  // 5, 0.68 at 6, 1.26 at 8: inside the stability of explicit methods of those orders on a mode of
  // that rate, |h w| <= 3.4 for Dormand-Prince, ~4 for Fehlberg 7(8)), at most 2 / rate.
  const double c = order > 4 ? std::min(2.0, 8 * std::pow(0.025, 4.0 / order)) : 0.2;
  return c / rate;
}

VerifyRow verify_order(const std::string& case_id, const CaseRun& run, const SolverInfo& s) {
  VerifyRow r = base_row(case_id, s, "order");
  r.expected = s.order;
  const double u = run.reference_uncertainty();
  const double D = coarsest_order_rung(run.fastest_rate(), s.order);
  const auto ps = pieces(run);
  const OrderGrid grid = order_grid(run, ps, D);
  r.rule = fmt::format(
      "observed order = {} +- {:.2f}: the least-squares log-log slope of the error over dt = D/2^k (D = {:.4g} s by "
      "the declared order; {} rungs, up to {} while the per-halving slopes still move), fitted on the rungs above 10 "
      "x the rounding of their steps and whose slopes agree with the finest, on outputs at a + i x {:.4g} s in every "
      "piece [a, b] of the time line (whole steps of every rung: any honest placement of steps takes the same ones)",
      s.order, kOrderTol, D, kBaseRungs, kMaxRungs, grid.spacing);
  r.ladder_parameter = "dt";
  ErrorMetrics m;
  Counters c;
  // A rung whose steps exceed the budget is not run (a long recorded track): the ladder keeps the
  // rungs that fit, and says which it skipped and why.
  const long budget = solve_budget(run);
  std::string skipped;
  for (int k = 0; k < kMaxRungs; ++k) {
    interruption_point_now();
    if (k >= kBaseRungs) {
      mark_used(r.ladder, u);
      if (r.ladder.empty() || !r.ladder.back().used || settled(r.ladder)) break;
    }
    const double dt = D / std::pow(2.0, k);
    const long need = contract_steps(ps, dt);
    if (need > budget) {
      skipped +=
          fmt::format("{}dt = {:.4g} s ({:.3g} steps)", skipped.empty() ? "" : ", ", dt, static_cast<double>(need));
      if (k >= kBaseRungs) break;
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
  judge_order(r, s, u, grid.remainder_share, skipped);
  return r;
}

}  // namespace detail

}  // namespace gyro
