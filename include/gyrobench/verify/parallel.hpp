// A small thread pool for embarrassingly parallel sweeps: job(i) for i in [0, n) on `threads`
// std::threads that take indices from a counter.  Results are meant to be stored at
// their index, so that a reduction in index order gives the same numbers whatever the thread
// count.  The calling thread sleeps while it waits (progress on a terminal every 200 ms).
#pragma once

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace gyro {

// Runs job(t) for every ticket t = next() below n, on `threads` workers that draw tickets until
// one is n or more: `next` may be shared with other processes (a sweep's ranks draw from one
// counter), so this process runs some of [0, n), the others the rest.  `next` is called by one
// worker at a time.  Progress on a terminal shows the highest ticket drawn here, the whole run's
// progress when every process draws from the one counter.
template <class Next, class Job>
void parallel_drain(long n, int threads, const char* what, Next&& next, Job&& job, bool progress = true) {
  std::mutex m, draw;
  std::condition_variable finished;
  std::atomic<long> highest{0};
  std::atomic<int> running{threads};
  std::exception_ptr error;  // the first error caught, rethrown as it was (its type says its exit code)
  auto worker = [&] {
    for (;;) {
      long t;
      try {
        std::lock_guard<std::mutex> lock(draw);
        t = next();
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
        break;
      }
      if (t >= n) break;
      for (long h = highest.load(); t + 1 > h && !highest.compare_exchange_weak(h, t + 1);) {
      }
      try {
        job(t);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
      }
    }
    if (--running == 0) {
      std::lock_guard<std::mutex> lock(m);
      finished.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  const bool tty = progress && isatty(fileno(stderr));
  {
    std::unique_lock<std::mutex> lock(m);
    while (!finished.wait_for(lock, std::chrono::milliseconds(200), [&] { return running.load() == 0; }))
      if (tty) std::fprintf(stderr, "\r%s: %ld/%ld\033[K", what, highest.load(), n);
  }
  for (auto& th : pool) th.join();
  if (tty) std::fprintf(stderr, "\r\033[K");
  if (error) std::rethrow_exception(error);
}

// Runs job(i) for i in [0, n) on `threads` workers that take the indices from a counter;
// shows progress on a terminal.
template <class Job>
void parallel_for(std::size_t n, int threads, const char* what, Job&& job, bool progress = true) {
  long next = 0;  // drawn under parallel_drain's lock
  parallel_drain(
      static_cast<long>(n), threads, what, [&next] { return next++; },
      [&job](long i) { job(static_cast<std::size_t>(i)); }, progress);
}

}  // namespace gyro
