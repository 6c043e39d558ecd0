#include "gyrobench/verify/run_case.hpp"

#include "gyrobench/verify/metrics.hpp"
#include "gyrobench/verify/verify.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace gyro {

namespace {

// The options not given derived from the case (atol from its state scale, dt from its fastest
// rate), and checked for the solver.
SolverOptions derive_options(const RunRequest& req, const Solver& s, const CaseRun& run, double scale) {
  SolverOptions opt;
  opt.rtol = req.rtol;
  opt.atol = req.atol ? *req.atol : opt.rtol * (scale > 0 ? scale : 1.0);
  opt.dt = req.dt ? *req.dt : dt_ladder(run).back();
  try {
    check_options(s, opt);
  } catch (const SolverUsageError& e) {
    if (req.atol || s.kind != SolverKind::adaptive || (opt.atol >= 0 && opt.atol < 1)) throw;
    throw SolverUsageError(
        fmt::format("run: the derived atol = rtol x state scale = {:.3g} x {:.3g} = {:.3g} is outside [0, 1); "
                    "give {}atol, or smaller initial values",
                    opt.rtol, scale, opt.atol, req.option_prefix));
  }
  // A subnormal tolerance asks for more than doubles hold near zero; CVODE's error weights
  // 1/atol overflow and it reports a convergence failure instead.
  if (!req.atol && s.kind == SolverKind::adaptive && opt.atol > 0 && opt.atol < std::numeric_limits<double>::min())
    throw SolverUsageError(
        fmt::format("run: the derived atol = rtol x state scale = {:.3g} x {:.3g} = {:.3g} is below the smallest "
                    "normal double ({:.3g}); give {}atol, or larger initial values",
                    opt.rtol, scale, opt.atol, std::numeric_limits<double>::min(), req.option_prefix));
  return opt;
}

}  // namespace

CaseRunResult run_case(const std::string& case_id, const CaseRun& run, const Solver& s, const RunRequest& req) {
  if (const std::string why = run.not_applicable_reason(s); !why.empty())  // before the reference's work
    throw CaseInputError("solver " + s.id + " is not applicable to case " + case_id + ": " + why);
  const double scale = run.has_reference() ? run.state_scale() : 0.0;
  if (!std::isfinite(scale) || scale > kMaxStateMagnitude)
    throw CaseInputError("run: the reference of " + case_id + " reaches " + fmt::format("{:.3g}", scale) +
                         ": inputs this large are out of range (states must stay below " +
                         fmt::format("{:.0e}", kMaxStateMagnitude) + ")");
  CaseRunResult r;
  r.options = derive_options(req, s, run, scale);
  r.out = run.run(s, r.options, req.complex_form);
  if (r.out.status == SolveStatus::not_applicable)
    throw CaseInputError("solver " + s.id + " is not applicable to case " + case_id + ": " + r.out.message);
  if (r.out.status == SolveStatus::ok && r.out.reference)
    r.errors = error_metrics(r.out.numeric, *r.out.reference, scale);
  return r;
}

RunDocument run_document(const std::string& case_id, const SolverInfo& s, const ParamMap& values, const CaseRun& run,
                         const RunRequest& req, const CaseRunResult& r) {
  RunDocument d;
  d.case_id = case_id;
  d.solver = s.id;
  d.form = req.complex_form ? "complex" : "real";
  for (const auto& [k, v] : values) d.parameters.emplace_back(k, v);
  d.rtol = r.options.rtol;
  d.atol = r.options.atol;
  d.dt = r.options.dt;
  d.state_names = run.state_names();
  d.times = r.out.numeric.times;
  d.states = r.out.numeric.states;
  if (r.out.reference) d.reference = r.out.reference->states;
  d.errors = r.errors;
  d.counters = r.out.counters;
  return d;
}

}  // namespace gyro
