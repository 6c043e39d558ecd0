// Where a long computation may be stopped from outside (Ctrl-C in Python).  A front end whose
// user can interrupt it installs a check for the thread that calls into gyrobench
// (ScopedInterruptCheck); the computation passes interruption points between its units of work
// (every step a solver's StepBudget counts, every piece of a time line, every rung of a ladder,
// every case), and the check, called there at most once a period (the front end's choice: a
// check that takes a lock is called less often), throws Interrupted to stop it.  Without a check installed an
// interruption point costs a thread-local load. The command line installs none: its signals end the process
// (cli/output.hpp).
#pragma once

#include <chrono>
#include <cstdint>

namespace gyro {

// What a check throws.  Not a std::exception, so that no `catch (const std::exception&)` that
// makes a failure into a verdict (a claim that cannot be evaluated, a failed sample) takes it
// for one: it unwinds to the front end, which says why (its own error, set before the throw).
struct Interrupted {};

using InterruptCheck = void (*)();

namespace detail {
struct InterruptState {
  InterruptCheck check = nullptr;
  std::chrono::steady_clock::duration period{};
  std::uint32_t calls = 0;
  std::chrono::steady_clock::time_point last{};
};
inline thread_local InterruptState interrupt_state;
}  // namespace detail

// Calls the installed check if one is and its period has passed since the last call (the clock
// is read every 256th point: a point may sit in a loop of 50 ns steps).
inline void interruption_point() {
  detail::InterruptState& s = detail::interrupt_state;
  if (!s.check || (++s.calls & 255u) != 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - s.last < s.period) return;
  s.last = now;
  s.check();
}

// The same with the clock read every time: for points between units of work that may be long
// themselves (pieces of a time line, rungs, cases).
inline void interruption_point_now() {
  detail::InterruptState& s = detail::interrupt_state;
  if (!s.check) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - s.last < s.period) return;
  s.last = now;
  s.check();
}

// Installs `check`, called at most once a `period`, for this thread while it lives (the previous
// one, if any, afterwards).
class ScopedInterruptCheck {
 public:
  ScopedInterruptCheck(InterruptCheck check, std::chrono::steady_clock::duration period)
      : previous_(detail::interrupt_state) {
    detail::interrupt_state.check = check;
    detail::interrupt_state.period = period;
  }
  ~ScopedInterruptCheck() { detail::interrupt_state = previous_; }
  ScopedInterruptCheck(const ScopedInterruptCheck&) = delete;
  ScopedInterruptCheck& operator=(const ScopedInterruptCheck&) = delete;

 private:
  detail::InterruptState previous_;
};

}  // namespace gyro
