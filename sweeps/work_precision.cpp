#include "gyrobench/sweeps/work_precision.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include "gyrobench/verify/verify.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace gyro {

std::vector<WorkCase> work_cases() {
  // Ten output intervals, as verify's tolerance ladder: a solver without dense output must land
  // on every output time, and on the cases' own grids (240–600 intervals) its steps would be
  // set by the grid, not by rtol.
  std::vector<WorkCase> out;
  for (const auto& c : case_list()) {
    const std::optional<WorkPrecisionSetup> w = c->work_precision();
    if (!w) continue;
    ParamMap p = w->params;
    p["n_out"] = 10.0;
    // A case whose own reference is the truth must have one (a case file's is expm's solve).
    if (w->truth_by_expm || build_case(*c)->has_reference()) out.push_back({c->info().id, w->truth_by_expm, p});
  }
  return out;
}

std::vector<WorkRung> work_rungs(const CaseRun& run, const SolverInfo& solver) {
  std::vector<WorkRung> out;
  switch (solver.kind) {
    case SolverKind::exact:
      out.push_back({"exact", 0.0, SolverOptions{}});
      break;
    case SolverKind::fixed_step:
      for (double dt : dt_ladder(run)) {
        SolverOptions o;
        o.dt = dt;
        out.push_back({fmt::format("dt={:.4g}", dt), dt, o});
      }
      break;
    case SolverKind::adaptive:
      for (int e = 4; e <= 12; ++e) {
        const double rtol = std::pow(10.0, -e);
        SolverOptions o;
        o.rtol = rtol;
        o.atol = rtol * run.state_scale();  // the same relative demand on every component
        out.push_back({fmt::format("rtol=1e-{:02}", e), rtol, o});
      }
      break;
  }
  return out;
}

Trajectory expm_truth(const CaseRun& run) {
  RunOutput r = run.run(reference_solver(ReferenceKind::exact), SolverOptions{});
  if (r.status != SolveStatus::ok) throw FailureError("expm cannot give the truth: " + r.message);
  return std::move(r.numeric);
}

WorkPoint measure_rung(const CaseRun& run, const Solver& solver, const WorkRung& rung, const Trajectory* truth) {
  WorkPoint p;
  RunOutput r = run.run(solver, rung.options);
  p.status = r.status;
  p.message = r.message;
  p.counters = r.counters;
  if (r.status != SolveStatus::ok) return p;
  if (truth) {
    p.rel_error = error_metrics(r.numeric, *truth).linf_rel;
  } else {
    p.rel_error = error_metrics(r.numeric, *r.reference, run.state_scale()).linf_rel;
  }
  return p;
}

}  // namespace gyro
