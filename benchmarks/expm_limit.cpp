// The exact propagator's limit (see expm_limit.hpp).
#include "expm_limit.hpp"

#include "gyrobench/solvers/closed_form_step.hpp"
#include "gyrobench/solvers/solvers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <stdexcept>

namespace gyro::bench {

ExpmLimit expm_limit(const Problem<4>& p) {
  if (!p.lti) throw std::logic_error("expm limit: the problem has no piecewise-LTI form");
  ExpmLimit w;
  w.lti = &*p.lti;
  w.outputs = p.times.size();
  const std::vector<double>& times = p.times;
  std::size_t next = 0;  // the first output not yet reached
  ClosedFormSegment cf;
  for (std::size_t i = 0; i < p.lti->size(); ++i) {
    const LtiSegment<4> s = p.lti->at(i);
    if (!closed_form(s, cf)) throw std::logic_error("expm limit: a segment is not two complex equations");
    w.first_step.push_back(w.step_h.size());
    const std::size_t first = w.step_h.size();
    auto add = [&](double h) {
      if (h <= 0) return;
      for (std::size_t k = first; k < w.step_h.size(); ++k)
        if (std::abs(w.step_h[k] - h) <= 1e-12 * std::max(h, 1.0)) return;
      w.step_h.push_back(h);
    };
    double t = std::max(s.t_begin, p.t0);
    while (next < times.size() && times[next] <= s.t_end) {
      if (times[next] > t) add(times[next] - t);
      t = std::max(t, times[next]);
      ++next;
    }
    add(s.t_end - t);
  }
  w.first_step.push_back(w.step_h.size());
  return w;
}

double run_limit(const ExpmLimit& w) {
  double sink = 0;
  ClosedFormSegment cf;
  Eigen::Matrix4d Phi;
  ClosedFormGamma Gamma;
  ClosedFormPsi Psi;
  PhiCache cache;  // as the solve keeps one: the fast path's own cost
  for (std::size_t i = 0; i + 1 < w.first_step.size(); ++i) {
    const LtiSegment<4> s = w.lti->at(i);
    closed_form(s, cf);
    for (std::size_t k = w.first_step[i]; k < w.first_step[i + 1]; ++k) {
      closed_form_step(cf, w.step_h[k], Phi, Gamma, Psi, cache);
      sink += Phi(0, 0) + Gamma(0, 0);
    }
  }
  // The outputs: one x <- Φ x + c each, stored as a solve stores them (the result allocated per call).
  std::vector<std::array<double, 4>> out(w.outputs);
  const Eigen::Matrix4d P = Phi;
  const Eigen::Vector4d c = Gamma.col(0);
  Eigen::Vector4d x = Eigen::Vector4d::Constant(1e-3);
  for (std::size_t k = 0; k < w.outputs; ++k) {
    x = P * x + c;
    for (int i = 0; i < 4; ++i) out[k][static_cast<std::size_t>(i)] = x[i];
  }
  benchmark::DoNotOptimize(out.data());
  return sink + (out.empty() ? 0.0 : out.back()[0]);
}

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
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  st.counters["limit_us"] = median(limits) * 1e6;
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
