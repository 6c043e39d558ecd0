// Work against precision: every case of the study (gyrobench/sweeps/work_precision.hpp) × every
// solver × every rung of its ladder, timed per solve (the solve alone, at 11 output times).
// Counters (computed once, outside the timed loop), in the results schema's vocabulary:
// rhs_evals, jacobian_evals, steps_accepted, steps_rejected, matrix_exponentials, rel_error (the
// achieved relative l∞ error) and parameter (the rung's rtol or dt; 0 for exact).
//
// Names: wp/<case>/<solver>/<rung>, e.g. wp/r4-rolling/dopri5/rtol=1e-08.  The report reads the
// JSON of these (`gyrobench report --bench FILE`); docs/benchmarks-and-sweeps.md gives the commands.
#include "gyrobench/benchmarks/work_precision_bench.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/sweeps/work_precision.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <optional>

using namespace gyro;

namespace {

struct Subject {
  std::shared_ptr<const CaseRun> run;
  std::shared_ptr<const Trajectory> truth;  // only for the stiff case
};

// Google Benchmark calls the function several times per repetition (to size the iteration
// count): the untimed measurement is made once per benchmark and kept.
void bench_rung(benchmark::State& state, Subject subj, const Solver* s, WorkRung rung,
                std::shared_ptr<std::optional<WorkPoint>> measured) {
  if (!*measured) *measured = measure_rung(*subj.run, *s, rung, subj.truth.get());
  const WorkPoint& first = **measured;
  if (first.status != SolveStatus::ok) {
    state.SkipWithError(first.message.c_str());
    return;
  }
  // The solve alone: no reference evaluation, no conversion of the result (CaseRun::solve_only).
  for (auto _ : state) {
    SolveStatus st = subj.run->solve_only(*s, rung.options);
    benchmark::DoNotOptimize(st);
  }
  const Counters& c = first.counters;
  state.counters["rhs_evals"] = static_cast<double>(c.rhs_evals);
  state.counters["jacobian_evals"] = static_cast<double>(c.jacobian_evals);
  state.counters["steps_accepted"] = static_cast<double>(c.steps_accepted);
  state.counters["steps_rejected"] = static_cast<double>(c.steps_rejected);
  state.counters["matrix_exponentials"] = static_cast<double>(c.matrix_exponentials);
  state.counters["rel_error"] = first.rel_error;
  state.counters["parameter"] = rung.knob;
}

}  // namespace

namespace {

void register_subject(const std::string& id, const Subject& subj) {
  for (const auto& s : solver_list())
    for (const WorkRung& r : work_rungs(*subj.run, s))
      benchmark::RegisterBenchmark(("wp/" + id + "/" + s.id + "/" + r.label).c_str(), bench_rung, subj, &s, r,
                                   std::make_shared<std::optional<WorkPoint>>())
          ->Unit(benchmark::kMicrosecond);
}

}  // namespace

void gyro::bench::register_work_precision() {
  for (const WorkCase& wc : work_cases()) {
    Subject subj;
    subj.run = build_case(*find_case(wc.id), wc.params);
    if (wc.truth_by_expm) subj.truth = std::make_shared<const Trajectory>(expm_truth(*subj.run));
    register_subject(wc.id, subj);
  }
}

void gyro::bench::register_work_precision(const std::string& id, std::shared_ptr<const CaseRun> run) {
  Subject subj;
  subj.run = std::move(run);
  // A case whose reference is the exact propagator itself measures every solver against the
  // same propagator on the complex form (7.1), an independent assembly of the exact solution
  // (as study does): expm's own error is then its rounding, not 0.
  if (subj.run->has_complex_form()) {
    RunOutput c = subj.run->run(reference_solver(ReferenceKind::exact), SolverOptions{}, true);
    if (c.status == SolveStatus::ok) subj.truth = std::make_shared<const Trajectory>(std::move(c.numeric));
  }
  register_subject(id, subj);
}
