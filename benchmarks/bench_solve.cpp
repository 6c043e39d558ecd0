// Cost per solve: every case × solver at the verification settings (adaptive rtol 1e-10,
// fixed step at the finest rung of the order ladder).  Counters: RHS evaluations, steps and
// the achieved relative l∞ error, computed once outside the timed loop.
//   build/benchmarks/gyro_benchmarks --benchmark_repetitions=10 --benchmark_out=bench.json
#include "verification/verify.hpp"

#include <benchmark/benchmark.h>

using namespace gyro;

namespace {

void bench_solve(benchmark::State& state, const Case* c, const SolverInfo* s) {
  auto run = build_case(*c);
  SolverOptions o;
  o.rtol = kAdaptiveRtol;
  o.atol = kAdaptiveRtol * run->state_scale();
  o.dt = dt_ladder(*run).back();
  const RunOutput first = run->run(s->id, o);
  if (first.status != SolveStatus::ok) {
    state.SkipWithError(first.message.c_str());
    return;
  }
  const ErrorMetrics m = error_metrics(first.numeric, *first.reference, run->state_scale());
  for (auto _ : state) {
    RunOutput out = run->run(s->id, o);
    benchmark::DoNotOptimize(out.numeric.states.data());
  }
  state.counters["rhs_evals"] = static_cast<double>(first.counters.rhs_evals);
  state.counters["steps"] = static_cast<double>(first.counters.steps_accepted);
  state.counters["rejected"] = static_cast<double>(first.counters.steps_rejected);
  state.counters["rel_error"] = m.linf_rel;
}

const bool registered = [] {
  for (const auto& c : case_list())
    for (const auto& s : solver_list())
      benchmark::RegisterBenchmark((c->info().id + "/" + s.id).c_str(), bench_solve, c.get(), &s)
          ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
