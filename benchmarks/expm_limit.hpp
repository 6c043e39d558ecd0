// The limit of the exact propagator on a problem, and a benchmark that times a solve beside it.
//
// The limit of expm on a piecewise-LTI problem of two complex equations is the work no
// implementation of it can skip (gyrobench/solvers/expm_limit.hpp): each segment's coefficients
// built and read as two complex equations, the closed-form step for every distinct step length
// the propagator takes on it, and one bare product per step it takes, to each output and to
// each segment's end (x <- Φ x + c, or with the generators of a ramping or rotating input
// carried, x <- Φ x + Γ z, z <- Ψ z).  It does less than any solve: no time line walked, no
// look-up per step, no result beyond the states.
//
// timed_against_limit times the solve and the limit alternately in batches of equal count,
// on the thread's CPU clock, in the same iteration, and reports the solve's time as the
// benchmark's (manual time) with the counters limit_us (the limit's median per call) and
// ratio_to_limit (the median over the iterations of the paired ratios): a slow spell of this
// shared machine falls on both halves of a pair.
#pragma once

#include "gyrobench/ode/counters.hpp"
#include "gyrobench/ode/problem.hpp"
#include "gyrobench/solvers/expm_limit.hpp"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace gyro::bench {

using gyro::expm_limit;
using gyro::ExpmLimit;
using gyro::run_expm_limit;

// The limit's work once, its outputs stored in a vector allocated per call as a solve's are; the
// returned value only keeps the work from being optimised away.
double run_limit(const ExpmLimit& w);

// CPU seconds of the calling thread.
double thread_cpu_seconds();

void timed_against_limit(benchmark::State& st, const std::function<void()>& solve, const std::function<void()>& limit);

// The median of v (its upper middle value; 0 for none).
double median(std::vector<double> v);

// The counters every run against a limit reports, from its iterations' limits (seconds per
// call) and paired ratios: limit_us and ratio_to_limit, their medians.
void set_limit_counters(benchmark::State& st, const std::vector<double>& limit_s, const std::vector<double>& ratios);

// The smallest and largest value over a benchmark's repetitions, as statistics
// (->ComputeStatistics("min", range_min)->ComputeStatistics("max", range_max)): the report gives
// ratio_to_limit's range over the repetitions beside its median.
double range_min(const std::vector<double>& v);
double range_max(const std::vector<double>& v);

// expm on `p` timed against `limit` (expm_limit(p)); the counters of its last solve.
Counters expm_against_limit(benchmark::State& st, const Problem<4>& p, const ExpmLimit& limit);

}  // namespace gyro::bench
