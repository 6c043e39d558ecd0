#include "gyrobench/verify/verify.hpp"

#include "gyrobench/ode/interrupt.hpp"

#include "verify_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace gyro {

double adaptive_error_bound(double rtol, long accepted_steps, std::size_t dim) {
  return std::max(100 * rtol, 2 * std::sqrt(static_cast<double>(dim)) * rtol * static_cast<double>(accepted_steps));
}

double one_step_error_bound(double rtol, double rate_times_span, std::size_t dim) {
  return std::max(100 * rtol, 2 * std::sqrt(static_cast<double>(dim)) * rtol * rate_times_span);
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

double rung_floor(double u, long steps) {
  return std::max(10 * u, 10 * std::numeric_limits<double>::epsilon() * static_cast<double>(steps));
}

void set_pair_slopes(std::vector<LadderPoint>& ladder) {
  for (std::size_t i = 1; i < ladder.size(); ++i) {
    const LadderPoint &a = ladder[i - 1], &b = ladder[i];
    if (a.used && b.used)
      ladder[i].pair_slope = std::log(a.rel_error / b.rel_error) / std::log(a.parameter / b.parameter);
  }
}

VerifyRow base_row(const std::string& case_id, const Solver& s, const char* check) {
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
std::string implausible_counters(const Solver& s, const Counters& c, long min_steps) {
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

bool measure(const CaseRun& run, const Solver& s, const SolverOptions& opt, VerifyRow& row, ErrorMetrics& m,
             Counters& c, const std::vector<double>* times, bool history, long min_steps) {
  RunOutput out;
  try {
    out = run.run(s, opt, false, times);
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
  const Solver& s;
  double scale, u, floor;
  std::string u_text;
};

Judging judging(const std::string& case_id, const CaseRun& run, const Solver& s) {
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

// An adaptive solver's error at kAdaptiveRtol against the bound of its method class.
void judge_adaptive(const Judging& j, VerifyRow& row, const ErrorMetrics& m, const Counters& c) {
  const std::size_t n = j.run.state_names().size();
  const auto& ts = j.run.times();
  const double periods = j.run.fastest_rate() * (ts.back() - ts.front());
  const bool one_step = j.s.method_class == MethodClass::one_step;
  const double ratio = std::max(1.0, j.s.error_ratio);
  const double bound = (one_step ? one_step_error_bound(kAdaptiveRtol, periods * ratio, n)
                                 : adaptive_error_bound(kAdaptiveRtol, c.steps_accepted, n)) +
                       j.u;
  row.errors = m;
  judged(row, "rel_linf", m.linf_rel, BoundKind::at_most, bound);
  row.verdict = m.linf_rel <= bound ? Verdict::pass : Verdict::fail;
  row.detail = "rel linf " + fmt::format("{:.2e}", m.linf_rel) + " (bound " + fmt::format("{:.1e}", bound) +
               (one_step ? fmt::format(" for a one-step method over {:.3g} x the fastest rate's time{}", periods,
                                       ratio > 1 ? fmt::format(", x its error ratio {:.3g}", ratio) : "")
                         : " for " + std::to_string(c.steps_accepted) + " steps") +
               ")";
}

// An adaptive solver's rows: accuracy at kAdaptiveRtol, then (when that ran) the tolerance rule
// and, for a dense method, its interpolant between steps at 100 points not on the step grid.
void adaptive_rows(const Judging& j, std::vector<VerifyRow>& rows) {
  ErrorMetrics m;
  Counters c;
  VerifyRow r = base_row(j.case_id, j.s, "accuracy");
  const std::string bound_text = j.s.method_class == MethodClass::one_step
                                     ? "rel linf <= max(100 rtol, 2 sqrt(N) rtol rate span max(1, error ratio))"
                                     : "rel linf <= max(100 rtol, 2 sqrt(N) rtol steps)";
  r.rule = bound_text + j.u_text + " at rtol " + fmt::format("{:.0e}", kAdaptiveRtol);
  const bool ok = measure(j.run, j.s, adaptive_options(kAdaptiveRtol, j.scale), r, m, c, nullptr, true);
  r.counters = c;
  if (ok) judge_adaptive(j, r, m, c);
  if (!ok && !detail::failed_by_budget(r)) {
    rows.push_back(r);
    return;
  }
  VerifyRow t = detail::verify_tolerance(j.case_id, j.run, j.s, j.scale, j.u);
  if (!ok) {
    // Over the budget at kAdaptiveRtol: the solver's failure unless its own looser rungs predict
    // the steps it needs there, by its declared order, above what the budget affords.
    std::vector<LadderPoint> looser;
    for (const auto& p : t.ladder)
      if (p.parameter > kAdaptiveRtol) looser.push_back(p);
    const long budget = detail::solve_budget(j.run);
    if (detail::over_budget(looser, kAdaptiveRtol, j.s.order, budget)) {
      r.verdict = Verdict::not_applicable;
      r.detail = fmt::format(
          "not measurable on this case: rtol {:.0e} needs ~{:.3g} steps by the declared order (from {} at rtol "
          "{:.0e}), over half the step budget of {:.3g}",
          kAdaptiveRtol, detail::predicted_steps(looser, kAdaptiveRtol, j.s.order), looser.back().steps,
          looser.back().parameter, static_cast<double>(budget));
    }
  }
  rows.push_back(r);
  rows.push_back(std::move(t));
  if (!ok) return;
  if (!j.s.dense) return;
  VerifyRow d = base_row(j.case_id, j.s, "dense");
  d.rule = bound_text + j.u_text + " at 100 dense points, rtol " + fmt::format("{:.0e}", kAdaptiveRtol);
  const auto& ts = j.run.times();
  const std::vector<double> pts = uniform_times(ts.front(), ts.back(), 99);
  if (measure(j.run, j.s, adaptive_options(kAdaptiveRtol, j.scale), d, m, c, &pts)) judge_adaptive(j, d, m, c);
  d.counters = c;
  rows.push_back(d);
}

}  // namespace

std::vector<VerifyRow> verify_solver(const std::string& case_id, const CaseRun& run, const Solver& s) {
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
