// One case run with one solver as `gyrobench run` makes it, for every front end (the command
// line, the Python module): the options not given derived from the case, the solve, the error
// norms against the reference, and the run as the results schema's RunDocument.
#pragma once

#include "gyrobench/results/records.hpp"
#include "gyrobench/verify/case.hpp"

#include <optional>
#include <string>

namespace gyro {

// What a run is asked for: the solver's options, those not given derived (atol = rtol x the
// case's state scale, dt = the finest step of dt_ladder).
struct RunRequest {
  double rtol = 1e-10;
  std::optional<double> atol, dt;
  bool complex_form = false;
  // How the front end spells an option in a message that asks for one: "--atol" on the command
  // line, "atol" for a keyword argument in Python.
  std::string option_prefix = "--";
};

struct CaseRunResult {
  RunOutput out;  // status failed: the solve broke down (out.message says how), no trajectory
  SolverOptions options;
  std::optional<ErrorMetrics> errors;  // when the case has a reference
};

// Throws CaseInputError (or SolverUsageError for options outside the solver's range) with the
// command line's one-line message: a solver not applicable to the case, a reference out of
// range, a derived atol outside [0, 1).
CaseRunResult run_case(const std::string& case_id, const CaseRun& run, const Solver& solver, const RunRequest& request);

// The run in the results schema ("gyrobench.run"): what `gyrobench run --json` writes.
RunDocument run_document(const std::string& case_id, const SolverInfo& solver, const ParamMap& values,
                         const CaseRun& run, const RunRequest& request, const CaseRunResult& result);

}  // namespace gyro
