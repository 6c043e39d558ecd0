// A recorded track of 10^6 samples (1 s apart: speed 8 ± 1 m/s over 30 min, course 45° ± 20°
// over 10 min ± 5° over 97 s — a ship's log as a case file would give it) under Roitenberg's
// vertical, 10^3 outputs: the exact propagator against its own per-segment limit and against
// dopri5, all in one run (ratios from the same run: the machine is shared).
//
//   track/expm            the solve: one segment per sample, each with its own coefficients,
//                         beside its limit (expm_limit.hpp: counters limit_us, ratio_to_limit)
//   track/expm_straight   the same number of samples on a straight run at constant speed: every
//                         segment's coefficients alike, so consecutive segments share their
//                         exponential (one computed, 10^6 steps)
//   track/dopri5          dopri5 at rtol 1e-8 on the same track (the pieces between samples set
//                         its steps: 10^6 restarts)
//
// Counters: s_per_sample (CPU seconds), matrix_exponentials, rhs_evals.  Peak memory is the whole
// program's (a benchmark cannot separate it): measured by /usr/bin/time -v on
// `gyrobench run --case-file` with the same track (docs/case-files.md).
#include "expm_limit.hpp"

#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

namespace {

using namespace gyro;
using namespace gyro::roitenberg;

constexpr std::size_t kSamples = 1'000'000;
constexpr int kOutputs = 1000;

VerticalParams params() {
  VerticalParams p;
  p.phi = 60 * constants::deg;
  return p;
}

std::shared_ptr<const SegmentManoeuvre> track(bool straight) {
  std::vector<double> t(kSamples + 1), v(kSamples + 1), c(kSamples + 1);
  const double pi = std::numbers::pi;
  for (std::size_t i = 0; i <= kSamples; ++i) {
    const double ti = static_cast<double>(i);
    t[i] = ti;
    v[i] = straight ? 8.0 : 8 + std::sin(2 * pi * ti / 1800);
    c[i] = straight ? 45 * constants::deg
                    : (45 + 20 * std::sin(2 * pi * ti / 600) + 5 * std::sin(2 * pi * ti / 97)) * constants::deg;
  }
  return track_manoeuvre(t, v, c);
}

const Problem<4>& problem(bool straight) {
  static const Problem<4> p[2] = {
      make_problem(params(), track(false), State4{}, uniform_times(0, static_cast<double>(kSamples), kOutputs)),
      make_problem(params(), track(true), State4{}, uniform_times(0, static_cast<double>(kSamples), kOutputs))};
  return p[straight ? 1 : 0];
}

void report(benchmark::State& st, const Counters& c) {
  // CPU seconds per sample of the track (Google Benchmark prints it with its unit: "2.6u").
  st.counters["s_per_sample"] = benchmark::Counter(
      static_cast<double>(kSamples), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["matrix_exponentials"] = static_cast<double>(c.matrix_exponentials);
  st.counters["rhs_evals"] = static_cast<double>(c.rhs_evals);
}

void solve_track(benchmark::State& st, const char* id, bool straight, double rtol) {
  const Solver& solver = get_solver(id);
  const Problem<4>& pr = problem(straight);
  SolverOptions o;
  o.rtol = rtol;
  o.atol = rtol * 1e-3;
  o.max_steps = 100'000'000;
  Counters c;
  for (auto _ : st) {
    auto r = solve<4>(solver, pr, o);
    if (r.status != SolveStatus::ok) {
      st.SkipWithError(r.message.c_str());
      return;
    }
    c = r.counters;
    benchmark::DoNotOptimize(r.states.data());
  }
  report(st, c);
}

void BM_track_expm_straight(benchmark::State& st) { solve_track(st, "expm", true, 0); }
void BM_track_dopri5(benchmark::State& st) { solve_track(st, "dopri5", false, 1e-8); }

// The solve against its limit (expm_limit.hpp): each segment built and read as two complex
// equations, its closed-form steps, and the bare loop over the outputs, timed in pairs.
void BM_track_expm(benchmark::State& st) {
  const Problem<4>& pr = problem(false);
  static const bench::ExpmLimit limit = bench::expm_limit(pr);
  report(st, bench::expm_against_limit(st, pr, limit));
}

}  // namespace

BENCHMARK(BM_track_expm)
    ->Name("track/expm")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->ComputeStatistics("min", bench::range_min)
    ->ComputeStatistics("max", bench::range_max);
BENCHMARK(BM_track_expm_straight)
    ->Name("track/expm_straight")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->Repetitions(3);
BENCHMARK(BM_track_dopri5)->Name("track/dopri5")->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
