// CPU time per call of a piece of work, on the calling thread's clock: the study's timings and
// the Python module's (its benchmarks against SciPy and against itself).
#pragma once

#include <functional>

namespace gyro {

// The calling thread's CPU time, s.  FailureError where the system has no thread CPU clock.
double thread_cpu_seconds();

struct Timing {
  double us = 0, cv = 0;  // median CPU time per call, µs; coefficient of variation over the batches
  long repetitions = 0;   // timed batches
};

// InputError unless min_batch_seconds lies in (0, 10] and repetitions in [1, 1000].
void check_timing(int repetitions, double min_batch_seconds);

// Median CPU time of one call of `f` over `repetitions` batches (at least 1), each of as many
// calls (doubling from 1, at most 2^20) as last at least `min_batch_seconds`, so that the
// clock's resolution does not matter.  check_timing's InputError first; an interruption point
// after each batch.
Timing time_calls(const std::function<void()>& f, int repetitions, double min_batch_seconds);

}  // namespace gyro
