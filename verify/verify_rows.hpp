// What the rules of verify.cpp and verify_order.cpp share: a row's judged quantity, a fresh row,
// and one measured run of a solver (with the checks every run must pass before it is judged).
#pragma once

#include "gyrobench/verify/verify.hpp"

#include <string>
#include <vector>

namespace gyro::detail {

// The judged quantity as data (the bound beside the prose of `rule`).  Relative errors, orders
// and slopes are pure numbers: unit "1".
void judged(VerifyRow& r, const char* measure, double value, BoundKind kind, double bound);

VerifyRow base_row(const std::string& case_id, const Solver& s, const char* check);

// Runs and measures; on a solver status other than ok, or counters no honest solve can report,
// fills the row's verdict and returns false.  `times` overrides the output grid; `history`: also
// store the run's error against time in the row.  `min_steps`: the fewest accepted steps the
// solve can have taken (a fixed-step solver's, by its contract).
bool measure(const CaseRun& run, const Solver& s, const SolverOptions& opt, VerifyRow& row, ErrorMetrics& m,
             Counters& c, const std::vector<double>* times = nullptr, bool history = false, long min_steps = 1);

// The evidence of a ladder: on each rung used whose rung before is used too, the log-log slope
// between them (an observed order per halving of dt, a tolerance slope per rtol step).
void set_pair_slopes(std::vector<LadderPoint>& ladder);

// Where a rung's error is rounding rather than the method's: n accepted steps each round the state
// to about one unit of its last place (2.2e-16 of its scale), and on these stable systems that
// accumulates at most linearly (Higham, Accuracy and Stability of Numerical Algorithms, §1.12:
// n u for a recurrence of n steps); r4-rolling's plateau, 6e-13 after 8393 steps, is a third of
// it.  A rung is used only if its error is ten times above that and above ten times a numerical
// reference's uncertainty u: rounding then moves an observed order by log2(1.1) at most.
double rung_floor(double u, long steps);
// ~500 roundings of a unit state: no power law below it, whatever the count of steps.
inline constexpr double kContinuedFloor = 1e-13;

// The order rule's ladder: kBaseRungs rungs dt = D / 2^k from D = coarsest_order_rung, and finer
// ones up to kMaxRungs while the per-halving slopes still move.
inline constexpr int kBaseRungs = 4;
inline constexpr int kMaxRungs = 8;
double coarsest_order_rung(double rate, int order);

// The tolerance rule of an adaptive solver (verify_tolerance.cpp) on states of `scale`, whose
// reference has the relative uncertainty `u`.
VerifyRow verify_tolerance(const std::string& case_id, const CaseRun& run, const Solver& s, double scale, double u);
// Whether a measured row failed at the step budget (SolveFailure's kStepLimitReached).
bool failed_by_budget(const VerifyRow& r);
// The steps one solve of `run` may take (max_steps plus 10 per piece), for every rule's budget.
long solve_budget(const CaseRun& run);
// The accepted steps predicted at `rtol` from a tolerance ladder's tightest rung (0: none can be).
double predicted_steps(const std::vector<LadderPoint>& ladder, double rtol, int order);
// Whether those exceed half of `budget` (rejected attempts count against it too).
bool over_budget(const std::vector<LadderPoint>& ladder, double rtol, int order, long budget);

// The order rule of a fixed-step solver (verify_order.cpp).
VerifyRow verify_order(const std::string& case_id, const CaseRun& run, const Solver& s);

}  // namespace gyro::detail
