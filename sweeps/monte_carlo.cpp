#include "gyrobench/sweeps/monte_carlo.hpp"

#include "gyrobench/verify/verify.hpp"

namespace gyro {

SolverOptions sample_options(const CaseRun& run, const SolverInfo& solver) {
  SolverOptions o;
  if (solver.kind == SolverKind::adaptive) {
    // atol in the state's units, as verify sets it (the scale costs a pass over the reference,
    // which only an adaptive solver's options need).
    o = adaptive_options(kAdaptiveRtol, run.state_scale());
  }
  if (solver.kind == SolverKind::fixed_step) o.dt = dt_ladder(run).back();
  return o;
}

ErrorRun monte_carlo_sample(const Case& c, const Solver& solver, long index) {
  const auto run = build_case(c, {{"seed", static_cast<double>(index + 1)}});
  return run->run_error(solver, sample_options(*run, solver));
}

}  // namespace gyro
