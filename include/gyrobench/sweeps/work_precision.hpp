// The work–precision ladder, one definition for the benchmarks (which time it) and the report
// (which plots it and picks the time-to-accuracy winners).
//
// Per case × solver, the rungs are
//   adaptive     rtol = 1e-4, 1e-5, ..., 1e-12 with atol = rtol × state scale (verify's setting);
//   fixed step   the order-check ladder dt = (0.2, 0.1, 0.05, 0.025) / fastest rate;
//   exact        one rung.
// The error of a rung is the relative l∞ error at 11 output times (n_out = 10, so that the
// tolerance, not the output grid, sets the steps) against the case's reference; for the stiff case (r2-nutation started
// on the slow manifold, whose reference is the precession approximation) against the exact propagator's solution of the
// full equations.
#pragma once

#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/metrics.hpp"

#include <string>
#include <vector>

namespace gyro {

struct WorkRung {
  std::string label;  // "rtol=1e-08", "dt=0.5", "exact"
  double knob = 0;    // rtol or dt (0 for exact)
  SolverOptions options;
};

struct WorkCase {
  std::string id;
  bool truth_by_expm = false;  // error measured against expm's solution (stiff case)
  ParamMap params;             // overrides of the case's defaults
};

// The cases of the work–precision study: every case with an exact reference, and the stiff one.
std::vector<WorkCase> work_cases();

std::vector<WorkRung> work_rungs(const CaseRun& run, const SolverInfo& solver);

struct WorkPoint {
  SolveStatus status = SolveStatus::ok;
  std::string message;
  double rel_error = 0;
  Counters counters;
};

// One solve of `run` at `rung`, its error measured as described above.  `truth` is expm's
// trajectory when the case's error is taken against it (computed once by the caller).
WorkPoint measure_rung(const CaseRun& run, const Solver& solver, const WorkRung& rung, const Trajectory* truth);

// expm's trajectory of `run`, for a WorkCase with truth_by_expm; throws if expm cannot solve it.
Trajectory expm_truth(const CaseRun& run);

}  // namespace gyro
