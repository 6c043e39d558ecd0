// The tolerance rule of an adaptive solver: its error follows rtol over kRtolLadder, judged on
// the rungs where the tolerance binds, and a rung the step budget cannot afford is skipped and
// named (as the order rule skips a fixed step's), not counted as the solver's failure.
#include "gyrobench/ode/interrupt.hpp"
#include "gyrobench/solvers/timeline.hpp"
#include "verify_rows.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace gyro::detail {

bool failed_by_budget(const VerifyRow& r) {
  const std::string prefix = "solver failed: ";
  return r.verdict == Verdict::fail && r.detail.rfind(prefix, 0) == 0 &&
         is_step_limit(std::string_view(r.detail).substr(prefix.size()));
}

long solve_budget(const CaseRun& run) {
  return step_budget(SolverOptions{}.max_steps, static_cast<long>(run.restarts().size()));
}

double predicted_steps(const std::vector<LadderPoint>& ladder, double rtol, int order) {
  if (ladder.empty() || ladder.back().steps < 1) return 0;
  const LadderPoint& b = ladder.back();
  // An order-p method's steps grow like rtol^(-1/p) (a step's error h^p per unit time held to rtol);
  // a variable-order one's by the growth between its last two rungs.
  double exponent = order > 0 ? 1.0 / order : 0;
  if (order <= 0 && ladder.size() >= 2 && ladder[ladder.size() - 2].steps > 0)
    exponent = std::log(static_cast<double>(b.steps) / static_cast<double>(ladder[ladder.size() - 2].steps)) /
               std::log(ladder[ladder.size() - 2].parameter / b.parameter);
  if (!(exponent > 0)) return 0;
  return static_cast<double>(b.steps) * std::pow(b.parameter / rtol, exponent);
}

bool over_budget(const std::vector<LadderPoint>& ladder, double rtol, int order, long budget) {
  // Rejected attempts count against the budget too; an honest controller rejects far fewer steps
  // than it accepts, so half the budget in accepted steps is already more than it can afford.
  return predicted_steps(ladder, rtol, order) > 0.5 * static_cast<double>(budget);
}

namespace {
// A rung binds only if its error is above what the next rung asks (the ladder steps rtol by 100):
// an error the next rtol already accepts was set by something other than its own tolerance.
// SciPy's Radau on m2-kinematics gives 2.0e-9, 1.0e-9 and 1.8e-9 at rtol 1e-4, 1e-6 and 1e-8 (the
// first two a thousandth of rtol and more), then 2.1e-11 and 2.8e-13: slope 0.95 over the last three.
constexpr double kBindingWindow = 1e-2;

// The tolerance rule on a measured ladder (t.ladder; xs, ys its rungs set by the tolerance).  A
// slope needs three informative rungs.  With fewer, the solver is far more accurate than asked on
// most of the ladder, and the evidence that it follows rtol at all is its work or its error: one
// of them must respond as rtol falls from the first rung to the last (the work by 1%, the error by
// ten times).  Neither responding is a solver that ignores its tolerance — a fail where its error
// is above what the tightest rung asks (100 rtol, the accuracy rule's floor, or the round-off
// floor), and "not measurable" (never a pass) where that same work meets even the tightest rung.
void judge_tolerance(VerifyRow& t, const std::vector<double>& xs, const std::vector<double>& ys, bool monotone,
                     double floor) {
  std::ostringstream d;
  const std::string grew = monotone ? "" : "; error grew as rtol fell, by more than 100 x the tighter rtol";
  if (xs.size() >= 3) {
    judged(t, "slope", loglog_slope(xs, ys), BoundKind::at_least, 0.5);
    d << "slope " << fmt::format("{:.2f}", *t.measured) << " over " << xs.size() << " rungs (rtol "
      << fmt::format("{:.0e} to {:.0e}", xs.front(), xs.back()) << ")" << grew;
    t.verdict = monotone && *t.measured >= 0.5 ? Verdict::pass : Verdict::fail;
    t.detail = d.str();
    return;
  }
  const long w0 = t.ladder.front().rhs_evals, w1 = t.ladder.back().rhs_evals;
  const double e0 = t.ladder.front().rel_error, e1 = t.ladder.back().rel_error;
  double worst = 0;
  for (const auto& p : t.ladder) worst = std::max(worst, p.rel_error);
  const double growth = w0 > 0 ? static_cast<double>(w1) / static_cast<double>(w0) : 1.0;
  const double fall = e1 > 0 ? e0 / e1 : INFINITY;
  const std::string span = fmt::format("rtol {:.0e} to {:.0e}", t.ladder.front().parameter, t.ladder.back().parameter);
  // The evidence below is the first and the last rung, not a slope.
  for (auto& p : t.ladder) p.used = false;
  for (auto& p : t.ladder) p.pair_slope.reset();
  t.ladder.front().used = t.ladder.back().used = true;
  const std::string few = "only " + std::to_string(xs.size()) +
                          " rung(s) tolerance-limited (the others far below rtol, at the round-off floor, or with the "
                          "steps of a neighbour); ";
  if (t.ladder.size() >= 2 && growth >= 1.01) {
    judged(t, "work_growth", growth, BoundKind::at_least, 1.01);
    d << few << "the work grew " << fmt::format("{:.3g}", growth) << "x (" << w0 << " to " << w1
      << " evaluations) over " << span << grew;
    t.verdict = monotone ? Verdict::pass : Verdict::fail;
  } else if (t.ladder.size() >= 2 && fall >= 10 && e0 > floor) {
    // The work is capped by the pieces (a recorded voyage's kinks every 2-3 s), but the error
    // still follows the tolerance: fehlberg78 on a 4-hour log, 564,486 to 564,902 evaluations,
    // 4.85e-8 to 1.98e-11.
    judged(t, "error_fall", fall, BoundKind::at_least, 10);
    d << few << "the work is set by the pieces (" << w0 << " to " << w1 << " evaluations), but the error fell "
      << fmt::format("{:.3g}", fall) << "x (" << fmt::format("{:.2e} to {:.2e}", e0, e1) << ") over " << span << grew;
    t.verdict = monotone ? Verdict::pass : Verdict::fail;
  } else if (worst <= std::max(floor, 100 * t.ladder.back().parameter)) {
    d << "not measurable on this case: the same work (" << w0 << " evaluations) at every rtol over " << span
      << " meets even the tightest (error at most " << fmt::format("{:.1e}", worst)
      << "): the case is exact to rounding for this solver";
    t.verdict = Verdict::not_applicable;
    t.ladder.front().used = t.ladder.back().used = false;
  } else {
    judged(t, "work_growth", growth, BoundKind::at_least, 1.01);
    d << "ignores its tolerance: the same work (" << w0 << " to " << w1 << " evaluations) over " << span
      << ", error up to " << fmt::format("{:.2e}", worst);
    t.verdict = Verdict::fail;
  }
  t.detail = d.str();
}

}  // namespace

VerifyRow verify_tolerance(const std::string& case_id, const CaseRun& run, const Solver& s, double scale, double u) {
  // The case's floor: where no rung's steps are counted yet, its rounding of ~500 steps or ten times
  // its reference's uncertainty.
  const double floor = std::max(kContinuedFloor, 10 * u);
  // A rung's own floor: the rounding of its steps (rung_floor, as for the order rule).
  const auto floor_of = [&](const LadderPoint& p) { return std::max(floor, rung_floor(u, p.steps)); };
  ErrorMetrics m;
  Counters c;
  VerifyRow t = base_row(case_id, s, "tolerance");
  t.rule = fmt::format(
      "error falls with rtol over 1e-4..1e-12: no rung above the one before by more than 100 x its own rtol and the "
      "round-off floor (max({:.1e}, 10 eps steps)); slope >= 0.5 fitted over the rungs whose error is above 1e-2 "
      "rtol (what the next rung asks), above that floor, and whose work grew (by 1%) from the looser rung's; with "
      "fewer than 3 such rungs the work must grow (by "
      "1%) "
      "or the error fall (by 10x) from the first rung to the last — neither is a solver that ignores its tolerance "
      "where its error is above 100 x the tightest rtol, not measurable where it is below; a rung whose steps, "
      "predicted by the declared order from the rung before, exceed half the step budget is not run",
      floor);
  // Ten output intervals: a solver that must land on every output time would otherwise
  // have its steps set by the output grid at loose tolerances, not by rtol.
  const auto& ts = run.times();
  const std::vector<double> sparse = uniform_times(ts.front(), ts.back(), 10);
  const long budget = solve_budget(run);
  bool monotone = true;
  double prev = INFINITY;
  std::string skipped;
  for (double rtol : kRtolLadder) {
    interruption_point_now();
    if (!skipped.empty() || over_budget(t.ladder, rtol, s.order, budget)) {
      skipped += fmt::format("{}rtol {:.0e} (~{:.3g} steps)", skipped.empty() ? "" : ", ", rtol,
                             predicted_steps(t.ladder, rtol, s.order));
      continue;
    }
    if (!measure(run, s, adaptive_options(rtol, scale), t, m, c, &sparse)) break;
    t.ladder.push_back({rtol, m.linf_rel, c.rhs_evals, c.steps_accepted});
    t.ladder_parameter = "rtol";
    // Growth within what the tighter rtol allows (the accuracy rule's floor, 100 rtol) or the
    // rounding floor is the solver meeting its tolerance, not losing it: the zig-zag's 5 s pieces
    // cap a pair's steps, and its error moves from 2.9e-7 at rtol 1e-4 to 5.3e-7 at 1e-6; on four
    // hours of 2-3 s pieces ARKODE's ARK3(2) DIRK takes 22,862 steps at rtol 1e-4 and 16,784 at
    // 1e-6 (its first step on each piece set by the tolerance), 7.0e-7 then 2.8e-6 = 2.8 rtol;
    // two runs a few steps apart round differently (rosenbrock4 2.59932e-11 at rtol 1e-8,
    // 2.59938e-11 at 1e-10).
    if (m.linf_rel > prev + std::max(floor_of(t.ladder.back()), 100 * rtol)) monotone = false;
    prev = m.linf_rel;
  }
  const std::string skip_text =
      skipped.empty() ? ""
                      : fmt::format("; not run, over half the step budget of {:.3g} steps by the declared order: {}",
                                    static_cast<double>(budget), skipped);
  // A rung informs the slope only if its error is set by the tolerance: above the round-off
  // floor of its steps, above what the next rung's rtol asks, and responding to the tolerance
  // against its neighbour (the looser rung; for the loosest, the next one) — its work by the
  // square root of what the declared order q predicts, a factor (rtol ratio)^(1/(2(q+1))) (1.58
  // for q = 4 over a ratio of 100), or its error by the square root of the rtol ratio.  Where
  // neither moves that much the steps are set by the pieces (a track's kink every few seconds) or
  // the outputs, not by the controller: ARKODE's ARK3(2) on m2-kinematics takes 115, 111 and 107
  // evaluations at rtol 1e-4, 1e-6 and 1e-8, its error 6.8e-9, 8.2e-9 and 5.8e-9 set by the ten
  // output intervals; TR-BDF2 on voyage-nmea's 2-3 s samples 47,517 and 52,427 at 1e-4 and 1e-6
  // (order 2 predicts 4.6 times more), its error 2.3e-5 and 1.1e-5.
  // No declared bound on the order (Bulirsch–Stoer's variable order): as for order 16, whose work
  // grows by 1.14 over a ratio of 100, about what an extrapolation column of that order takes.
  const int q = s.order > 0 ? s.order : 16;
  const auto grew_from = [&](std::size_t a, std::size_t b) {
    const double ratio = t.ladder[a].parameter / t.ladder[b].parameter;
    const LadderPoint &pa = t.ladder[a], &pb = t.ladder[b];
    return static_cast<double>(pb.rhs_evals) >= std::pow(ratio, 0.5 / (q + 1)) * static_cast<double>(pa.rhs_evals) ||
           pa.rel_error >= std::sqrt(ratio) * pb.rel_error;
  };
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < t.ladder.size(); ++i) {
    const LadderPoint& p = t.ladder[i];
    const bool chosen = i > 0 ? grew_from(i - 1, i) : t.ladder.size() > 1 && grew_from(0, 1);
    if (p.rel_error > floor_of(p) && p.rel_error >= kBindingWindow * p.parameter && chosen) {
      t.ladder[i].used = true;
      xs.push_back(p.parameter);
      ys.push_back(p.rel_error);
    }
  }
  set_pair_slopes(t.ladder);
  if (t.verdict != Verdict::fail && t.verdict != Verdict::not_applicable) {
    if (t.ladder.empty()) {
      t.verdict = Verdict::not_applicable;
      t.detail = "not measurable on this case: no rung fits the step budget";
    } else {
      judge_tolerance(t, xs, ys, monotone, floor_of(t.ladder.front()));
    }
  }
  t.detail += skip_text;
  return t;
}

}  // namespace gyro::detail
