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
#include "order_grid.hpp"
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

// The per-halving slopes of the used rungs, coarsest first.
std::vector<double> used_slopes(const std::vector<LadderPoint>& ladder) {
  std::vector<double> v;
  for (const auto& p : ladder)
    if (p.used && p.pair_slope) v.push_back(*p.pair_slope);
  return v;
}

// Still on the way to the declared order p: the finest per-halving slope outside kOrderTol of p,
// on the same side as the ones before, and nearer p than the one before by half the tolerance
// (slopes that have not settled), or by kApproachStep (a tenth of the tolerance, more than the
// slopes' scatter where they have settled: r4-rolling's rk4 gives 4.00, 4.00, 3.99) at each of
// the last two halvings.  Settled slopes can still be on their way: QESDIRK 4(3)6's 4.60, 4.44,
// 4.40 on m5-gyroframe-merkin-file, whose finer rungs are at the case's floor; one small step
// alone is not enough (ARK3(2)4 under ARKODE's stage reuse, declared 3, on the chartplotter log:
// 1.97, 1.99).
constexpr double kApproachStep = kOrderTol / 10;
// `confirmed` false: one small step is enough, to decide that the ladder goes on (a finer rung costs
// only time, a verdict on too few rungs a wrong one).
bool approaching(const std::vector<LadderPoint>& ladder, int p, bool confirmed = true) {
  const std::vector<double> v = used_slopes(ladder);
  const std::size_t n = v.size();
  if (n < 2) return false;
  const auto d = [&](std::size_t i) { return std::abs(v[i] - p); };
  const bool same_side = (v[n - 1] - p) * (v[n - 2] - p) > 0 && (n < 3 || (v[n - 2] - p) * (v[n - 3] - p) > 0);
  if (!(d(n - 1) > kOrderTol) || !same_side) return false;
  if (d(n - 2) - d(n - 1) > kOrderTol / 2) return true;
  if (!confirmed) return d(n - 2) - d(n - 1) >= kApproachStep;
  return n >= 3 && d(n - 2) - d(n - 1) >= kApproachStep && d(n - 3) - d(n - 2) >= kApproachStep;
}

// The verdict on a measured ladder: the slope fitted over fit_range, within kOrderTol of the
// declared order; fewer than three rungs in that range is "not measurable", with the reason.
void judge_order(VerifyRow& r, const Solver& s, double u, double remainder_share, const std::string& skipped) {
  mark_used(r.ladder, u);
  const auto [first, last] = fit_range(r.ladder);
  const double worst = std::max_element(r.ladder.begin(), r.ladder.end(), [](const auto& x, const auto& y) {
                         return x.rel_error < y.rel_error;
                       })->rel_error;
  const long n_used = std::count_if(r.ladder.begin(), r.ladder.end(), [](const auto& p) { return p.used; });
  const std::vector<double> finest = used_slopes(r.ladder);
  const std::string slopes = slopes_text(r.ladder);
  // Not yet in the asymptotic range: the finest slopes still move towards the declared order and
  // the ladder can go no finer (the rounding floor, the budget or its last rung).
  const bool still_moving = approaching(r.ladder, s.order);
  if (still_moving || n_used < 3) {
    for (auto& p : r.ladder) p.used = false;
    for (auto& p : r.ladder) p.pair_slope.reset();
    r.verdict = Verdict::not_applicable;
    if (still_moving)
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
    // Slopes that have not settled where the ladder ends: the finest one within kOrderTol of the
    // declared order is the method's order as far as the ladder can tell; outside it, scattered
    // slopes show no asymptotic range to judge (odeint's abm5 on r7-worst-case, restarted at every
    // piece: 4.57, 4.74, 4.65, then 4.98 into the rounding), and the order is not measurable.
    // Over the three finest slopes (coarser ones may be far from the asymptotic range): where
    // each is farther from p than the tolerance and their spread, no scatter explains the
    // distance (Heun declared 4 on m2-kinematics: 2.87, 2.76); where each is farther from p than
    // the one before, they leave it (ARK4(3)6 under ARKODE's stage reuse on r4-rolling: 3.88,
    // 3.78, 3.63).  Either way the order is not p.
    const std::vector<double> last3(finest.end() - std::min<std::ptrdiff_t>(3, std::ssize(finest)), finest.end());
    const auto [lo, hi] = std::minmax_element(last3.begin(), last3.end());
    double nearest = INFINITY;
    for (double x : last3) nearest = std::min(nearest, std::abs(x - s.order));
    bool receding = last3.size() == 3;
    for (std::size_t i = 1; i < last3.size(); ++i)
      receding = receding && std::abs(last3[i] - s.order) > std::abs(last3[i - 1] - s.order);
    const bool excluded = nearest > kOrderTol + (*hi - *lo) || receding;
    if (std::abs(finest.back() - s.order) <= kOrderTol || excluded) {
      judged(r, "order", finest.back(), BoundKind::within, kOrderTol);
      r.verdict = excluded ? Verdict::fail : Verdict::pass;
      r.detail = fmt::format(
          "observed order {:.3f} at the finest halving (the per-halving slopes ({}) differ by more than {:.3f}: only "
          "the finest is taken{})",
          finest.back(), slopes, kOrderTol / 2,
          !excluded ? ""
          : receding
              ? fmt::format("; the finest three move away from {}", s.order)
              : fmt::format("; the finest are each farther from {} than {:.2f} plus their spread", s.order, kOrderTol));
    } else {
      for (auto& p : r.ladder) p.used = false;
      for (auto& p : r.ladder) p.pair_slope.reset();
      r.verdict = Verdict::not_applicable;
      r.detail = fmt::format(
          "order not measurable on this case: the per-halving slopes ({}) scatter by more than {:.3f} down to where "
          "the "
          "ladder ends (the rounding floor, the step budget or its {} rungs): no asymptotic range",
          slopes, kOrderTol / 2, kMaxRungs);
    }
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
  // Slopes that come nearer p at every halving of the range are still converging: the finest
  // halving is the nearest the asymptotic range, the fit would weigh in the coarser rungs
  // (Kvaerno 5(3)4 on m5-gyroframe-merkin: 4.18, 4.12, fitted 4.153).
  bool converging = last >= first + 2;
  for (std::size_t i = first + 2; i <= last && converging; ++i)
    converging = std::abs(*r.ladder[i].pair_slope - s.order) < std::abs(*r.ladder[i - 1].pair_slope - s.order);
  const double fitted = loglog_slope(xs, ys);
  // The fitted slopes' spread is the measurement's own scatter (at most kOrderTol, by fit_range):
  // half of it is how well the order is known (ESDIRK 4(3)I6 on m5-gyroframe-merkin-file: 4.24,
  // 4.14, 4.17 down to the case's floor, fitted 4.182 +- 0.05).
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = first + 1; i <= last; ++i) {
    lo = std::min(lo, *r.ladder[i].pair_slope);
    hi = std::max(hi, *r.ladder[i].pair_slope);
  }
  const double tol = kOrderTol + (hi - lo) / 2;
  judged(r, "order", converging ? *r.ladder[last].pair_slope : fitted, BoundKind::within, tol);
  r.verdict = std::abs(*r.measured - s.order) <= tol ? Verdict::pass : Verdict::fail;
  r.detail = converging ? fmt::format(
                              "observed order {:.3f} at the finest halving, the per-halving slopes ({}) nearer {} at "
                              "each (fitted over the {} rungs: {:.3f}), finest rel linf {:.2e}",
                              *r.measured, slopes_text(r.ladder), s.order, xs.size(), fitted, ys.back())
                        : fmt::format("observed order {:.3f} over {} rungs (per halving {}), finest rel linf {:.2e}",
                                      *r.measured, xs.size(), slopes_text(r.ladder), ys.back());
  if (hi > lo + 1e-3)
    r.detail += fmt::format("; within {:.3f} of {}: {:.2f} plus half the slopes' spread", tol, s.order, kOrderTol);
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

VerifyRow verify_order(const std::string& case_id, const CaseRun& run, const Solver& s) {
  VerifyRow r = base_row(case_id, s, "order");
  r.expected = s.order;
  const double u = run.reference_uncertainty();
  const auto ps = pieces(run);
  const double L = common_piece_length(ps, run.times().back() - run.times().front());
  const double D = coarsest_rung(L, coarsest_order_rung(run.fastest_rate(), s.order));
  const OrderGrid grid = order_grid(run, ps, D, L);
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
      if (r.ladder.empty() || !r.ladder.back().used || (settled(r.ladder) && !approaching(r.ladder, s.order, false)))
        break;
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
