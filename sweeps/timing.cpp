#include "gyrobench/sweeps/timing.hpp"

#include "gyrobench/ode/error.hpp"
#include "gyrobench/ode/interrupt.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <vector>

namespace gyro {

double thread_cpu_seconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) throw FailureError("no thread CPU clock");
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void check_timing(int repetitions, double min_batch_seconds) {
  // A batch at least this long, at most ten seconds: a bound no NaN slips past.
  if (!(min_batch_seconds > 0 && min_batch_seconds <= 10))
    throw InputError(fmt::format("min_batch_seconds: expected a number in (0, 10] s, got {}", min_batch_seconds));
  if (repetitions < 1 || repetitions > 1000)
    throw InputError(fmt::format("repetitions: expected a whole number from 1 to 1000, got {}", repetitions));
}

Timing time_calls(const std::function<void()>& f, int repetitions, double min_batch_seconds) {
  check_timing(repetitions, min_batch_seconds);
  long n = 1;
  for (;;) {
    const double t0 = thread_cpu_seconds();
    for (long i = 0; i < n; ++i) f();
    interruption_point_now();
    if (thread_cpu_seconds() - t0 >= min_batch_seconds || n >= (1L << 20)) break;
    n *= 2;
  }
  std::vector<double> per;
  for (int r = 0; r < std::max(1, repetitions); ++r) {
    const double t0 = thread_cpu_seconds();
    for (long i = 0; i < n; ++i) f();
    interruption_point_now();
    per.push_back((thread_cpu_seconds() - t0) / static_cast<double>(n) * 1e6);
  }
  std::vector<double> sorted = per;
  std::sort(sorted.begin(), sorted.end());
  Timing t;
  t.us = sorted[sorted.size() / 2];
  double mean = 0, var = 0;
  for (double x : per) mean += x / static_cast<double>(per.size());
  for (double x : per) var += (x - mean) * (x - mean) / static_cast<double>(per.size());
  t.cv = mean > 0 ? std::sqrt(var) / mean : 0;
  t.repetitions = static_cast<long>(per.size());
  return t;
}

}  // namespace gyro
