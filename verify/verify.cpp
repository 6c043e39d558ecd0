#include "gyrobench/verify/verify.hpp"

#include "gyrobench/ode/interrupt.hpp"

#include "verify_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace gyro {

double adaptive_error_bound(double rtol, long accepted_steps, std::size_t dim) {
  return std::max(100 * rtol, 2 * std::sqrt(static_cast<double>(dim)) * rtol * static_cast<double>(accepted_steps));
}

SolverOptions adaptive_options(double rtol, double scale) {
  SolverOptions o;
  o.rtol = rtol;
  o.atol = rtol * (scale > 0 ? scale : 1.0);
  if (!(o.atol < 1))
    throw CaseInputError(
        fmt::format("the case's states reach {:.3g}, so the tolerance relative to them (atol = rtol "
                    "x scale = {:.3g} x {:.3g}) is not below 1: inputs this large are out of range",
                    scale, rtol, scale));
  return o;
}

namespace detail {

void judged(VerifyRow& r, const char* measure, double value, BoundKind kind, double bound) {
  r.measure = measure;
  r.measured = value;
  r.bound_kind = kind;
  r.bound = bound;
  r.unit = "1";
}

void set_pair_slopes(std::vector<LadderPoint>& ladder) {
  for (std::size_t i = 1; i < ladder.size(); ++i) {
    const LadderPoint &a = ladder[i - 1], &b = ladder[i];
    if (a.used && b.used)
      ladder[i].pair_slope = std::log(a.rel_error / b.rel_error) / std::log(a.parameter / b.parameter);
  }
}

VerifyRow base_row(const std::string& case_id, const SolverInfo& s, const char* check) {
  VerifyRow r;
  r.case_id = case_id;
  r.solver = s.id;
  r.check = check;
  return r;
}

namespace {

// Counters no solve can report: none of the work, fewer steps than a fixed-step contract
// requires, or more accepted steps than right-hand-side evaluations (every method that is not
// exact evaluates f at least once a step: a claimed step it did not take would widen the
// accuracy bound, which grows with the steps).  Empty when plausible.
std::string implausible_counters(const SolverInfo& s, const Counters& c, long min_steps) {
  if (s.kind == SolverKind::exact) return {};
  if (c.rhs_evals < 1 || c.steps_accepted < 1)
    return fmt::format("counters no solve can report: {} right-hand-side evaluations and {} accepted steps",
                       c.rhs_evals, c.steps_accepted);
  if (c.steps_accepted < min_steps)
    return fmt::format("counters no solve can report: {} accepted steps where the contract needs {} at least",
                       c.steps_accepted, min_steps);
  if (c.rhs_evals < c.steps_accepted)
    return fmt::format("counters no solve can report: {} right-hand-side evaluations for {} steps", c.rhs_evals,
                       c.steps_accepted);
  return {};
}

}  // namespace

bool measure(const CaseRun& run, const SolverInfo& s, const SolverOptions& opt, VerifyRow& row, ErrorMetrics& m,
             Counters& c, const std::vector<double>* times, bool history, long min_steps) {
  RunOutput out;
  try {
    out = run.run(s.id, opt, false, times);
  } catch (const InputError& e) {
    // What this solver was asked cannot be done on this case (a step over the budget, say): its
    // row says so, and the other solvers' verdicts go on.
    row.verdict = Verdict::not_applicable;
    row.detail = std::string("not run: ") + e.what();
    return false;
  }
  c = out.counters;
  if (out.status == SolveStatus::not_applicable) {
    row.verdict = Verdict::not_applicable;
    row.detail = out.message;
    return false;
  }
  if (out.status == SolveStatus::failed) {
    row.verdict = Verdict::fail;
    row.detail = "solver failed: " + out.message;
    return false;
  }
  if (const std::string why = implausible_counters(s, c, min_steps); !why.empty()) {
    row.verdict = Verdict::fail;
    row.detail = why;
    return false;
  }
  m = error_metrics(out.numeric, *out.reference, run.state_scale());
  if (history) {
    // The scale error_metrics took (state_scale evaluates the reference at every output time).
    const double scale = m.scale > 0 ? m.scale : 1.0;
    row.history_t = out.numeric.times;
    row.history_rel_error.clear();
    for (std::size_t i = 0; i < out.numeric.times.size(); ++i) {
      double e = 0;
      for (std::size_t k = 0; k < out.numeric.states[i].size(); ++k)
        e = std::max(e, std::abs(out.numeric.states[i][k] - out.reference->states[i][k]));
      row.history_rel_error.push_back(std::max(e / scale, 1e-17));  // exact zeros: below rounding
    }
  }
  return true;
}

}  // namespace detail

namespace {

using detail::base_row;
using detail::judged;
using detail::measure;

// The tolerance rule on a measured ladder (t.ladder; xs, ys its rungs set by the tolerance).  A
// slope needs three informative rungs.  With fewer, the solver is far more accurate than asked on
// most of the ladder, and the evidence that it follows rtol at all is its work: it must grow as
// rtol falls from 1e-4 to 1e-12 (by 1% at least).  The same work at every rtol is a solver that
// ignores its tolerance — a fail where its error is above what the tightest rung asks (100 rtol,
// the accuracy rule's floor, or the round-off floor), and "not measurable" (never a pass) where
// that same work meets even the tightest rung: the case is then exact to rounding for the solver,
// and only another case can show what it does with rtol.
void judge_tolerance(VerifyRow& t, const std::vector<double>& xs, const std::vector<double>& ys, bool monotone,
                     double floor) {
  std::ostringstream d;
  const std::string grew = monotone ? "" : "; error grew as rtol fell";
  if (xs.size() >= 3) {
    judged(t, "slope", loglog_slope(xs, ys), BoundKind::at_least, 0.5);
    d << "slope " << fmt::format("{:.2f}", *t.measured) << " over " << xs.size() << " rungs (rtol "
      << fmt::format("{:.0e} to {:.0e}", xs.front(), xs.back()) << ")" << grew;
    t.verdict = monotone && *t.measured >= 0.5 ? Verdict::pass : Verdict::fail;
    t.detail = d.str();
    return;
  }
  const long w0 = t.ladder.front().rhs_evals, w1 = t.ladder.back().rhs_evals;
  double worst = 0;
  for (const auto& p : t.ladder) worst = std::max(worst, p.rel_error);
  const double growth = w0 > 0 ? static_cast<double>(w1) / static_cast<double>(w0) : 1.0;
  const std::string span = fmt::format("rtol {:.0e} to {:.0e}", t.ladder.front().parameter, t.ladder.back().parameter);
  // The evidence below is the work of the first and the last rung, not a slope.
  for (auto& p : t.ladder) p.used = false;
  for (auto& p : t.ladder) p.pair_slope.reset();
  t.ladder.front().used = t.ladder.back().used = true;
  if (t.ladder.size() >= 2 && growth >= 1.01) {
    judged(t, "work_growth", growth, BoundKind::at_least, 1.01);
    d << "only " << xs.size() << " rung(s) tolerance-limited (the others far below rtol, at the round-off floor, or "
      << "with the steps of a neighbour); the work grew " << fmt::format("{:.3g}", growth) << "x (" << w0 << " to "
      << w1 << " evaluations) over " << span << grew;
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

VerifyDocument verify_claims(const Case& c, const ParamMap& overrides) {
  VerifyDocument doc;
  std::vector<ClaimRecord> claims;
  try {
    claims = c.claims(resolve_params(c, overrides));
    for (const UnmeasuredStatement& u : c.unmeasured()) claims.push_back(not_measured_claim(u));
  } catch (const CaseInputError&) {
    throw;  // bad input is the caller's
  } catch (const std::exception& e) {
    // A claim that cannot be evaluated (a reference solve broke down) is a failed row of this
    // case; the audit of every other case goes on.
    VerifyRow r;
    r.case_id = c.info().id;
    r.solver = "claims";
    r.check = "claims";
    r.verdict = Verdict::fail;
    r.rule = "the case's claims evaluate";
    r.detail = e.what();
    doc.checks.push_back(std::move(r));
    return doc;
  }
  for (ClaimRecord& cl : claims) {
    cl.case_id = c.info().id;
    for (const ClaimSolverFailure& s : cl.solver_failures) {
      VerifyRow f;
      f.case_id = c.info().id;
      f.solver = s.solver;
      f.check = "claim-solve";
      f.verdict = Verdict::fail;
      f.rule = "the solver completes the solves of claim " + cl.claim;
      f.detail = s.message;
      doc.checks.push_back(std::move(f));
    }
    doc.claims.push_back(std::move(cl));
  }
  return doc;
}

namespace {

// What every rule of one solver on one case shares: the run, its scale, and the reference's own
// uncertainty u (relative).  A solver's measured error may hold u of the reference's own, so u
// is added to every bound, and errors within 10 u are at the floor.
struct Judging {
  const std::string& case_id;
  const CaseRun& run;
  const SolverInfo& s;
  double scale, u, floor;
  std::string u_text;
};

Judging judging(const std::string& case_id, const CaseRun& run, const SolverInfo& s) {
  const double u = run.reference_uncertainty();
  return {case_id,
          run,
          s,
          run.state_scale(),
          u,
          std::max(kRoundoffFloor, 10 * u),
          u > 0 ? fmt::format(" + reference uncertainty {:.1e}", u) : std::string()};
}

VerifyRow exact_accuracy(const Judging& j) {
  ErrorMetrics m;
  Counters c;
  VerifyRow r = base_row(j.case_id, j.s, "accuracy");
  r.rule = "rel linf <= " + fmt::format("{:.0e}", kExactTol) + j.u_text;
  if (measure(j.run, j.s, SolverOptions{}, r, m, c, nullptr, true)) {
    r.errors = m;
    judged(r, "rel_linf", m.linf_rel, BoundKind::at_most, kExactTol + j.u);
    r.verdict = m.linf_rel <= kExactTol + j.u ? Verdict::pass : Verdict::fail;
    r.detail = "rel linf " + fmt::format("{:.2e}", m.linf_rel);
  }
  r.counters = c;
  return r;
}

// An adaptive solver's error at kAdaptiveRtol against the bound for the steps it accepted.
void judge_adaptive(const Judging& j, VerifyRow& row, const ErrorMetrics& m, const Counters& c) {
  const double bound = adaptive_error_bound(kAdaptiveRtol, c.steps_accepted, j.run.state_names().size()) + j.u;
  row.errors = m;
  judged(row, "rel_linf", m.linf_rel, BoundKind::at_most, bound);
  row.verdict = m.linf_rel <= bound ? Verdict::pass : Verdict::fail;
  row.detail = "rel linf " + fmt::format("{:.2e}", m.linf_rel) + " (bound " + fmt::format("{:.1e}", bound) + " for " +
               std::to_string(c.steps_accepted) + " steps)";
}

// The tolerance rule: the error falls with rtol over kRtolLadder.
VerifyRow adaptive_tolerance(const Judging& j) {
  ErrorMetrics m;
  Counters c;
  VerifyRow t = base_row(j.case_id, j.s, "tolerance");
  t.rule =
      "error falls with rtol over 1e-4..1e-12: each rung <= previous + the 1e-12 "
      "round-off floor (a difference below it is rounding" +
      (j.u > 0 ? fmt::format(", here 10 x the reference uncertainty, {:.1e}", j.floor) : std::string()) +
      "); slope >= 0.5 fitted over the rungs whose error is within 1e-3 of rtol "
      "and whose work differs from their neighbours'; with fewer than 3 such rungs the work must grow "
      "(by 1% at least) from the first rung to the last — the same work is a solver that ignores its "
      "tolerance where its error is above 100 x the tightest rtol, not measurable where it is below";
  // Ten output intervals: a solver that must land on every output time would otherwise
  // have its steps set by the output grid at loose tolerances, not by rtol.
  const auto& ts = j.run.times();
  const std::vector<double> sparse = uniform_times(ts.front(), ts.back(), 10);
  bool monotone = true;
  double prev = INFINITY;
  for (double rtol : kRtolLadder) {
    interruption_point_now();
    if (!measure(j.run, j.s, adaptive_options(rtol, j.scale), t, m, c, &sparse)) break;
    t.ladder.push_back({rtol, m.linf_rel, c.rhs_evals, c.steps_accepted});
    t.ladder_parameter = "rtol";
    // Growth below the floor is rounding, not growth: two runs a few steps apart accumulate
    // different rounding (a 4-hour log: rosenbrock4 2.59932e-11 at rtol 1e-8, 2.59938e-11 at 1e-10
    // with two steps more).
    if (m.linf_rel > prev + j.floor) monotone = false;
    prev = m.linf_rel;
  }
  // A rung informs the slope only if its error is set by the tolerance: above the round-off
  // floor, within three decades of rtol, and with work of its own — a rung that took exactly
  // the right-hand-side evaluations of a neighbour had its steps set by the pieces (a track's
  // kink every few seconds, the output grid), not by the controller.  (On a benign problem
  // the error sits far below every rtol for the same reason.)
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < t.ladder.size(); ++i) {
    const LadderPoint& p = t.ladder[i];
    const bool own_work = (i == 0 || t.ladder[i - 1].rhs_evals != p.rhs_evals) &&
                          (i + 1 == t.ladder.size() || t.ladder[i + 1].rhs_evals != p.rhs_evals);
    if (p.rel_error > j.floor && p.rel_error >= 1e-3 * p.parameter && own_work) {
      t.ladder[i].used = true;
      xs.push_back(p.parameter);
      ys.push_back(p.rel_error);
    }
  }
  detail::set_pair_slopes(t.ladder);
  if (t.verdict != Verdict::fail && t.verdict != Verdict::not_applicable) judge_tolerance(t, xs, ys, monotone, j.floor);
  return t;
}

// An adaptive solver's rows: accuracy at kAdaptiveRtol, then (when that ran) the tolerance rule
// and, for a dense method, its interpolant between steps at 100 points not on the step grid.
void adaptive_rows(const Judging& j, std::vector<VerifyRow>& rows) {
  ErrorMetrics m;
  Counters c;
  VerifyRow r = base_row(j.case_id, j.s, "accuracy");
  r.rule =
      "rel linf <= max(100 rtol, 2 sqrt(N) rtol steps)" + j.u_text + " at rtol " + fmt::format("{:.0e}", kAdaptiveRtol);
  const bool ok = measure(j.run, j.s, adaptive_options(kAdaptiveRtol, j.scale), r, m, c, nullptr, true);
  r.counters = c;
  if (ok) judge_adaptive(j, r, m, c);
  rows.push_back(r);
  if (!ok) return;
  rows.push_back(adaptive_tolerance(j));
  if (!j.s.dense) return;
  VerifyRow d = base_row(j.case_id, j.s, "dense");
  d.rule = "rel linf <= max(100 rtol, 2 sqrt(N) rtol steps)" + j.u_text + " at 100 dense points, rtol " +
           fmt::format("{:.0e}", kAdaptiveRtol);
  const auto& ts = j.run.times();
  const std::vector<double> pts = uniform_times(ts.front(), ts.back(), 99);
  if (measure(j.run, j.s, adaptive_options(kAdaptiveRtol, j.scale), d, m, c, &pts)) judge_adaptive(j, d, m, c);
  d.counters = c;
  rows.push_back(d);
}

}  // namespace

std::vector<VerifyRow> verify_solver(const std::string& case_id, const CaseRun& run, const SolverInfo& s) {
  std::vector<VerifyRow> rows;
  if (!run.has_reference()) {
    VerifyRow r = base_row(case_id, s, "accuracy");
    r.verdict = Verdict::not_applicable;
    r.detail = "the case has no reference";
    rows.push_back(r);
    return rows;
  }
  const Judging j = judging(case_id, run, s);
  if (s.kind == SolverKind::exact)
    rows.push_back(exact_accuracy(j));
  else if (s.kind == SolverKind::adaptive)
    adaptive_rows(j, rows);
  else
    rows.push_back(detail::verify_order(case_id, run, s));
  return rows;
}

}  // namespace gyro
