// One Monte Carlo sample of r6-schuler (gyrobench sweep monte-carlo's unit of work, expm) against
// its own limit, in one run (ratios from the same run: the machine is shared):
//
//   mc/sample   monte_carlo_sample: the case built for the seed, solved, its error measured —
//               the sweep's work per sample, over seeds 1..400; beside it (counters limit_us,
//               ratio_to_limit) the same 400 samples' limits (expm_limit.hpp: the segments'
//               closed-form steps and the bare x <- Φ x + c loop over the outputs)
//
// Counter: s_per_sample (CPU seconds per sample).
#include "expm_limit.hpp"

#include "gyrobench/cases/registry.hpp"
#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/sweeps/monte_carlo.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/problem_case.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace gyro;

constexpr int kSamples = 400;

void per_sample(benchmark::State& st) {
  st.counters["s_per_sample"] =
      benchmark::Counter(kSamples, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The limit of each of the 400 samples (expm_limit.hpp), on the problems the samples build.
struct LimitWork {
  std::vector<std::unique_ptr<CaseRun>> runs;  // owners of the problems the limits read
  std::vector<bench::ExpmLimit> limits;
};

const LimitWork& limit_work() {
  static const LimitWork w = [] {
    LimitWork out;
    const Case* c = find_case("r6-schuler");
    for (long i = 0; i < kSamples; ++i) {
      out.runs.push_back(build_case(*c, {{"seed", static_cast<double>(i + 1)}}));
      const auto* pc = dynamic_cast<const ProblemCaseRun<4>*>(out.runs.back().get());
      if (!pc) throw std::logic_error("mc/sample: r6-schuler is not a four-state problem");
      out.limits.push_back(bench::expm_limit(pc->problem()));
    }
    return out;
  }();
  return w;
}

void BM_mc_sample(benchmark::State& st) {
  const Case* c = find_case("r6-schuler");
  const Solver* s = find_solver("expm");
  const LimitWork& w = limit_work();
  bench::timed_against_limit(
      st,
      [&] {
        double sink = 0;
        for (long i = 0; i < kSamples; ++i) sink += monte_carlo_sample(*c, *s, i).rel_linf;
        benchmark::DoNotOptimize(sink);
      },
      [&] {
        double sink = 0;
        for (const bench::ExpmLimit& l : w.limits) sink += bench::run_limit(l);
        benchmark::DoNotOptimize(sink);
      });
  per_sample(st);
  double exps = 0;
  for (long i = 0; i < kSamples; ++i)
    exps += static_cast<double>(monte_carlo_sample(*c, *s, i).counters.matrix_exponentials);
  st.counters["exps_per_sample"] = exps / kSamples;
}

}  // namespace

BENCHMARK(BM_mc_sample)
    ->Name("mc/sample")
    ->UseManualTime()
    ->Iterations(15)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", bench::range_min)
    ->ComputeStatistics("max", bench::range_max);
