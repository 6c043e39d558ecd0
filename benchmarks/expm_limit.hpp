// The limit of the exact propagator on a problem, and a benchmark that times a solve beside it.
//
// The limit of expm on a piecewise-LTI problem of two complex equations is the work no
// implementation of it can skip: each segment's coefficients built (the problem's own
// PiecewiseLti::at) and read as two complex equations (closed_form), the closed-form step for
// every distinct step length the propagator takes on it (to each output inside it, the output
// spacing, to its end), and one bare x <- Φ x + c mat-vec per output on fixed-size 4 x 4 types.
// It does less than any solve: no generators carried, no result beyond the states.
//
// timed_against_limit times the solve and the limit alternately in batches of equal count,
// on the thread's CPU clock, in the same iteration, and reports the solve's time as the
// benchmark's (manual time) with the counters limit_us (the limit's median per call) and
// ratio_to_limit (the median over the iterations of the paired ratios): a slow spell of this
// shared machine falls on both halves of a pair.
#pragma once

#include "gyrobench/ode/counters.hpp"
#include "gyrobench/ode/problem.hpp"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace gyro::bench {

struct ExpmLimit {
  const PiecewiseLti<4>* lti = nullptr;
  std::vector<std::size_t> first_step;  // steps of segment i: step_h[first_step[i] .. first_step[i + 1])
  std::vector<double> step_h;
  std::size_t outputs = 0;
};

// Throws std::logic_error when a segment is not two complex equations (no closed form).
ExpmLimit expm_limit(const Problem<4>& p);
// The limit's work once; the returned value only keeps the work from being optimised away.
double run_limit(const ExpmLimit& w);

// CPU seconds of the calling thread.
double thread_cpu_seconds();

void timed_against_limit(benchmark::State& st, const std::function<void()>& solve, const std::function<void()>& limit);

// expm on `p` timed against `limit` (expm_limit(p)); the counters of its last solve.
Counters expm_against_limit(benchmark::State& st, const Problem<4>& p, const ExpmLimit& limit);

}  // namespace gyro::bench
