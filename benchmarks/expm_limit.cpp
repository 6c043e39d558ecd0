// The exact propagator's limit timed beside its solve (see expm_limit.hpp).
#include "expm_limit.hpp"

#include "gyrobench/solvers/solvers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <stdexcept>

namespace gyro::bench {

double run_limit(const ExpmLimit& w) {
  // The outputs stored as a solve stores them (the result allocated per call).
  std::vector<std::array<double, 4>> out(w.outputs);
  const double sink = run_expm_limit(w, out.data());
  benchmark::DoNotOptimize(out.data());
  return sink + (out.empty() ? 0.0 : out.back()[0]);
}

double range_min(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }
double range_max(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

double thread_cpu_seconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) throw std::runtime_error("no thread CPU clock");
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void timed_against_limit(benchmark::State& st, const std::function<void()>& solve, const std::function<void()>& limit) {
  // A batch long enough (>= 200 µs) for the clock's own cost (a system call) not to count.
  long n = 1;
  for (;;) {
    const double t0 = thread_cpu_seconds();
    for (long i = 0; i < n; ++i) solve();
    if (thread_cpu_seconds() - t0 >= 2e-4 || n >= (1L << 20)) break;
    n *= 2;
  }
  std::vector<double> ratios, limits;
  for (auto _ : st) {
    const double t0 = thread_cpu_seconds();
    for (long i = 0; i < n; ++i) solve();
    const double t1 = thread_cpu_seconds();
    for (long i = 0; i < n; ++i) limit();
    const double t2 = thread_cpu_seconds();
    st.SetIterationTime((t1 - t0) / static_cast<double>(n));
    ratios.push_back((t1 - t0) / (t2 - t1));
    limits.push_back((t2 - t1) / static_cast<double>(n));
  }
  set_limit_counters(st, limits, ratios);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

void set_limit_counters(benchmark::State& st, const std::vector<double>& limit_s, const std::vector<double>& ratios) {
  st.counters["limit_us"] = median(limit_s) * 1e6;
  st.counters["ratio_to_limit"] = median(ratios);
}

Counters expm_against_limit(benchmark::State& st, const Problem<4>& p, const ExpmLimit& limit) {
  Counters c;
  const Solver& expm = get_solver("expm");
  timed_against_limit(
      st,
      [&] {
        auto r = solve<4>(expm, p, SolverOptions{});
        c = r.counters;
        benchmark::DoNotOptimize(r.states.data());
      },
      [&] { benchmark::DoNotOptimize(run_limit(limit)); });
  return c;
}

}  // namespace gyro::bench
