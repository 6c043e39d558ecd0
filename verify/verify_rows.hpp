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

VerifyRow base_row(const std::string& case_id, const SolverInfo& s, const char* check);

// Runs and measures; on a solver status other than ok, or counters no honest solve can report,
// fills the row's verdict and returns false.  `times` overrides the output grid; `history`: also
// store the run's error against time in the row.  `min_steps`: the fewest accepted steps the
// solve can have taken (a fixed-step solver's, by its contract).
bool measure(const CaseRun& run, const SolverInfo& s, const SolverOptions& opt, VerifyRow& row, ErrorMetrics& m,
             Counters& c, const std::vector<double>* times = nullptr, bool history = false, long min_steps = 1);

// The evidence of a ladder: on each rung used whose rung before is used too, the log-log slope
// between them (an observed order per halving of dt, a tolerance slope per rtol step).
void set_pair_slopes(std::vector<LadderPoint>& ladder);

// The order rule of a fixed-step solver (verify_order.cpp).
VerifyRow verify_order(const std::string& case_id, const CaseRun& run, const SolverInfo& s);

}  // namespace gyro::detail
