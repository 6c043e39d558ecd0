// The results schema: what gyrobench measures, as data.  One record type per kind of result —
// a solver check, a claim of a paper, a ladder point — and the document that holds them, the
// same in every file that stores them (verify --json, the report's results.json).  The JSON form
// and its version are in results/json.hpp; docs/results-schema.md lists every field.
//
// The layer depends on ode/counters.hpp only: a program that reads stored results (the report)
// links no solver and no model.
#pragma once

#include "gyrobench/ode/counters.hpp"
#include "gyrobench/results/source.hpp"
#include "gyrobench/results/sweep_records.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gyro {

// not_judged is what a record holds until a rule sets its verdict: the writers refuse it (a row
// nobody judged is gyrobench's own error, never a pass), and no stored document holds it.
enum class Verdict { not_judged, pass, fail, not_applicable, finding };
std::string_view verdict_name(Verdict v);  // as printed: "pass", "FAIL", "not applicable", "finding"
std::string_view verdict_id(Verdict v);    // as stored: "pass", "fail", "not_applicable", "finding"
// parse_verdict (json.hpp) takes the four stored ids, never "not_judged".

// What a printed statement of a paper is found to be, in the papers' audit.
enum class ClaimStatus {
  none,           // not a statement of the audit (a claim with no source)
  confirmed,      // holds as printed (within its rounding)
  approximation,  // an asymptotic formula, with its measured error and order
  deviates,       // the printed value or approximation does not hold as printed
  erratum,        // a misprint or a wrong formula (the detail gives the corrected form)
  not_measured    // not measured yet (the detail gives the reason)
};
// As stored and printed: "", "confirmed", "approximation", "deviates", "erratum", "not measured".
std::string_view claim_status_name(ClaimStatus s);

// The written rule a claim's verdict follows (docs/verification-rules.md, "The papers' claims"),
// set by the builder that applied it.
enum class ClaimRule {
  none,            // judged by a case's own code (no written rule yet)
  ladder,          // (a) an asymptotic formula: order and bound over the statement's interval
  printed_number,  // (b) a printed number within its printed precision
  derived_limit,   // (c) a derived limit: its error is the derivation's next term, coefficient measured
  worked_example,  // (d) a worked example at the point the paper names (and the harness's beside it)
  residual,        // an exact statement: its residual within a bound derived from rounding
  erratum,         // a printed formula or number against its corrected form
  unmeasured,      // listed with the reason it is not measured
  observation      // the harness's own measurement beside the papers (no source): a control or a finding
};
// As stored: "", "ladder", "printed-number", "derived-limit", "worked-example", "residual",
// "erratum", "unmeasured", "observation".
std::string_view claim_rule_id(ClaimRule r);

// Error norms of a numerical trajectory against its reference on the output grid.
struct ErrorMetrics {
  double scale = 0;                                // max |reference| over grid and components (relative errors use it)
  double final_abs = 0;                            // max over components at the last output time
  double linf_abs = 0;                             // max over grid and components
  double l2_abs = 0;                               // RMS over grid and components
  double final_rel = 0, linf_rel = 0, l2_rel = 0;  // the above over `scale`
  double scd = 0;                                  // significant correct digits: −log10(linf_rel), capped at 16
  std::vector<double> linf_by_component;           // absolute
};

// One rung of a ladder: the error at one value of the parameter that is varied (a step size, a
// tolerance, the small parameter of an asymptotic formula).
struct LadderPoint {
  LadderPoint() = default;
  LadderPoint(double parameter_, double rel_error_, long rhs_evals_ = 0, long steps_ = 0)
      : parameter(parameter_), rel_error(rel_error_), rhs_evals(rhs_evals_), steps(steps_) {}
  double parameter = 0;
  double rel_error = 0;
  long rhs_evals = 0;  // 0 where no solve is counted (a claim's ladder)
  long steps = 0;      // accepted steps of the solve (0 where not counted)
  // A solver's ladder: whether the rung counted in the verdict (the fit of an order or a slope),
  // and the log-log slope from the rung before to this one (an observed order per halving of dt,
  // a tolerance slope per rtol step).
  bool used = false;
  std::optional<double> pair_slope;
};

// How `measured` is judged against `bound`.
enum class BoundKind {
  none,      // no numeric bound (not applicable, a failed solve, monotonicity alone)
  at_most,   // measured <= bound
  at_least,  // measured >= bound
  within     // |measured - expected| <= bound
};
std::string_view bound_kind_id(BoundKind k);  // "none", "at_most", "at_least", "within"

// A figure a case contributes to the report beyond the standard ones (the report draws it; the
// case only supplies the numbers).
struct Series {
  std::string label;
  std::vector<double> x, y;
  bool points = false;  // markers instead of a line
};

struct Figure {
  std::string name;  // file stem, unique within the case
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<Series> series;
};

// A table a case contributes to the report (a recomputed table of the paper, say).
struct Table {
  std::string name;  // file stem of its CSV
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// A case as run: its description, the parameters it ran with, and its own figures and tables.
struct CaseRecord {
  std::string id, title, paper, section;
  Source equations;       // of their paper (stored without it where it is the case's paper)
  std::string kind;       // "exact", "asymptotic", "invariant"
  std::string reference;  // what the reference is, in one line
  std::string system;     // the system its model is of
  std::vector<std::pair<std::string, double>> parameters;  // by name
  std::vector<Figure> figures;
  std::vector<Table> tables;
};

// A solver as registered when the results were made.
struct SolverRecord {
  std::string id;
  std::string kind;  // "fixed-step", "adaptive", "exact"
  int order = 0;
  bool stiff = false;
  std::string family, description;
  std::string order_kind = "fixed";  // "fixed", "variable" (up to `order`; 0: no bound), "exact"
  std::string origin = "built-in";   // "built-in", "third-party", "user" (SolverOrigin)
  bool peer = false;                 // the report's work comparison sets the others against it
};

// One check of one solver on one case.
struct VerifyRow {
  std::string case_id;
  std::string solver;
  std::string check;  // "accuracy", "order", "tolerance", "dense", "claim-solve", "claims"
  Verdict verdict = Verdict::not_judged;
  std::string rule;    // the criterion in words
  std::string detail;  // the measured value(s) in words, or why not applicable
  // The judged quantity: its name ("rel_linf", "order", "slope"), value, unit and bound.
  std::string measure;
  std::optional<double> measured;
  std::optional<double> expected;  // the declared order, for `within`
  BoundKind bound_kind = BoundKind::none;
  std::optional<double> bound;
  std::string unit;              // "1" for a pure number (relative errors and orders)
  std::string ladder_parameter;  // "dt" (s) or "rtol", when `ladder` is set
  std::optional<ErrorMetrics> errors;
  Counters counters;
  std::vector<LadderPoint> ladder;
  // The error against time of the run behind an accuracy check (for a fixed-step solver, the
  // finest rung of its order ladder): max over components of |error| / scale at each output
  // time, exact zeros stored as 1e-17 (below double rounding, drawable on a log axis).
  std::vector<double> history_t, history_rel_error;
};

// A solver of a claim's panel whose solve failed: left out of the claim's numbers, reported by
// verify as a failed row of that solver (its failure is its own, never the paper's finding).
struct ClaimSolverFailure {
  std::string solver, message;
};

// One claim of a paper, measured: what a case's claims() return (case_id set by verify) and what
// the results store.  Its verdict: pass where the claim holds as measured, finding where it does
// not, not applicable where the statement is listed unmeasured.
struct ClaimRecord {
  std::string case_id;
  std::string claim;      // short id within the case, e.g. "pendulum-order"
  Source source;          // roitenberg_1943({cite::eq(4, 4)}); empty: the harness's own
  std::string statement;  // what the paper claims
  std::string truth;      // what it is measured against
  // The system the statement is about where it is not its case's model (the report's "The
  // papers' systems" counts the claim there); empty: its case's system.
  std::string system;
  std::string printed, computed;  // the paper's number and gyrobench's, in words with units
  std::optional<double> rel_diff;
  // An asymptotic ladder: the observed order of the error beside the expected one.
  std::optional<double> observed_order, expected_order;
  std::string ladder_parameter;  // the small parameter's name
  std::vector<LadderPoint> ladder;
  // A ladder judges one quantity on its own scale (its largest value over the statement's
  // interval, at the finest rung); `bound` is the finest rung's bound on the error relative to
  // it, and the observed order must be within order_tolerance of the expected one.
  std::string quantity;
  std::string interval;  // the statement's own interval, over which the scale is taken
  std::optional<double> scale, order_tolerance;
  // Otherwise the value compared with the printed one (or the residual of a check).
  std::optional<double> expected_value, computed_value;
  std::optional<double> bound;  // the judging bound where the claim states one
  ClaimStatus status = ClaimStatus::none;
  ClaimRule rule = ClaimRule::none;
  Verdict verdict = Verdict::not_judged;  // pass: the claim holds as measured; finding: it does not
  std::string detail;
  std::vector<ClaimSolverFailure> solver_failures;  // stored only where there are some
};

// The verdict of a measured claim that holds or not.
inline Verdict claim_verdict(bool holds) { return holds ? Verdict::pass : Verdict::finding; }
// A claim's expected and observed numbers: the orders of a ladder claim, else the printed and the
// computed value.
inline std::optional<double> claim_expected(const ClaimRecord& c) {
  return c.expected_order ? c.expected_order : c.expected_value;
}
inline std::optional<double> claim_observed(const ClaimRecord& c) {
  return c.observed_order ? c.observed_order : c.computed_value;
}
// Whether a claim holds (a statement listed unmeasured is no finding either).
inline bool claim_holds(const ClaimRecord& c) { return c.verdict != Verdict::finding; }

// One numbered equation of a paper, accounted for: the claims whose source cites it ("case/claim",
// "case/claim (not measured)" for a statement listed with the reason it is not measured),
// the cases whose equations cite it, and the reason it has where no claim checks it.  `problem`
// says what is wrong with the account (empty: none): an equation with neither a claim nor a reason,
// or a reason left beside a claim that now checks it.
// A statement of the text between the equations (when a maximum occurs, which equation a step
// cites, a printed number) that a claim checks is a row too: `text` true, `equation` its place in
// the paper ("§7 example", "Table 1").
struct EquationRecord {
  std::string paper, equation, section;  // "Roitenberg (1943)", "(5.30)", "§5"
  std::vector<std::string> claims, cases;
  std::string reason, problem;
  bool text = false;
};

// One reference the text makes to a numbered equation, a section ("п. 6") or a figure or table
// ("фиг. 8", "табл. 1"): where it stands, its id ("(7.37)#2": the second reference to (7.37) in
// the paper), the paper's words around it, what the sentence uses it for, and the verdict —
// "right", or "wrong" with the reference it should have been (`should_be`).  `problem` says what
// is wrong with the row itself (empty: none): no verdict, a wrong one without its correction.
struct CrossReferenceRecord {
  std::string paper, id, section, reference;  // "Roitenberg (1943)", "(7.37)#2", "§8", "(7.37)"
  std::string verdict, should_be, use, context;
  std::string problem;
};

// What a verification run stores: the solvers and cases it ran, their checks and the papers'
// claims, and optionally the environment that produced them (name, value; one JSON object).
struct VerifyDocument {
  std::vector<std::pair<std::string, std::string>> environment;
  std::vector<SolverRecord> solvers;  // the registry the checks ran against
  std::vector<CaseRecord> cases;      // the cases run, in order
  std::vector<VerifyRow> checks;
  std::vector<ClaimRecord> claims;
  std::vector<EquationRecord> equations;               // every numbered equation, when every built-in case ran
  std::vector<CrossReferenceRecord> cross_references;  // the papers' references, likewise
};

// The rules' battery (gyro_battery): integrators whose verdicts are known before they run.  One
// row per integrator, case and check: the verdict the rules must give and the one they gave.
// `expected`: "pass" (an honest integrator: pass, or not measurable on this case — never a fail),
// "fail" (a wrong one on a case where its flaw shows: the check must fail, and its detail must
// name the flaw, `reason`), "any" (a wrong one where its flaw does not show: recorded, not judged).
struct BatteryRow {
  std::string solver;
  std::string role;  // "honest" or "wrong"
  std::string what;  // how it is wrapped (honest), what is wrong with it (wrong)
  std::string case_id, check;
  std::string expected, reason;
  Verdict got = Verdict::not_judged;
  std::string detail;
  bool correct = false;  // got is what expected allows
};

struct BatteryDocument {
  std::vector<std::pair<std::string, std::string>> environment;
  std::vector<BatteryRow> rows;
};

// One run of one solver on one case (gyrobench run --json): the trajectory at the output times,
// the reference beside it, the error norms and the work.
struct RunDocument {
  std::string case_id, solver;
  std::string form = "real";                               // "real" or "complex": the form of the equations solved
  std::vector<std::pair<std::string, double>> parameters;  // by name
  double rtol = 0, atol = 0, dt = 0;                       // the options it ran with
  std::vector<std::string> state_names;
  std::vector<double> times;
  std::vector<std::vector<double>> states;                    // one row per time
  std::optional<std::vector<std::vector<double>>> reference;  // absent: the case has none
  std::optional<ErrorMetrics> errors;
  Counters counters;
};

// One rung of the work–precision benchmarks (gyro_benchmarks' wp/<case>/<solver>/<rung>): the
// error it reached, the work of one solve and its CPU time over the repetitions.
struct BenchRow {
  std::string case_id, solver, rung;
  double parameter = 0;    // the rung's rtol, or dt in s (0 for the exact propagator)
  double rel_error = 0;    // relative linf error at the benchmark's output times
  Counters counters;       // of one solve
  double cpu_time_us = 0;  // median CPU time per solve, µs
  double cv = 0;           // its coefficient of variation over the repetitions (0 with one)
  long repetitions = 1;
};

// A benchmark timed in pairs against its limit (benchmarks/expm_limit.hpp): its name, the
// solve's and the limit's time per call, and the median of the paired ratios.
struct LimitRow {
  std::string name;        // "rec/zigzag-20-20/expm", "BM_expm_solve/240"
  double cpu_time_us = 0;  // the solve, µs per call
  double limit_us = 0;     // the limit, µs per call
  double ratio = 0;        // median over the iterations of solve / limit, each pair timed together
  // The ratio's range over the benchmark's repetitions (Google Benchmark's min and max aggregates
  // of ratio_to_limit), where it had more than one.
  int repetitions = 1;
  std::optional<double> ratio_min, ratio_max;
};

// A benchmark run as gyrobench reads it: where it came from, Google Benchmark's context (host,
// CPUs, library build type, gyrobench's build), its wp/ rows and its runs against a limit.
struct BenchDocument {
  std::string source;  // the file it was read from
  std::vector<std::pair<std::string, std::string>> context;
  std::vector<BenchRow> rows;
  std::vector<LimitRow> limits;
};

// Integrators from outside gyrobench scored under its rules (benchmarks/python/score_scipy.py:
// SciPy's solve_ivp methods through the Python module's verify_solver): what they ran in (the
// Python, NumPy and SciPy versions), the solvers (the scored ones, and gyrobench's own timed
// beside them in the same run; `family` tells them apart), the scored ones' checks (verify's
// rows), and every solver's work against the error it reached (one BenchRow per rung).
struct ScoresDocument {
  std::vector<std::pair<std::string, std::string>> environment;
  std::vector<SolverRecord> solvers;
  std::vector<VerifyRow> checks;
  std::vector<BenchRow> work;
};

// A study of one case (gyrobench study): the case, its deviations against time (the case's
// figures), the summary of what it measured (named values in the units their names say: _arcmin,
// _m_s, _s), what each number means or why one is absent (notes), and every solver's work
// against the error it reached (one row per rung; the cheapest per accuracy target is derived
// from them by the report).
struct StudyDocument {
  std::vector<std::pair<std::string, std::string>> environment;
  CaseRecord c;
  std::vector<std::pair<std::string, double>> summary;
  std::vector<std::string> notes;
  std::vector<double> targets;  // the accuracy targets the cost rows were searched for
  std::vector<BenchRow> rows;
};

}  // namespace gyro
