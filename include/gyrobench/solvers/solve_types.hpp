// What a solver is asked for and what it returns: options, work counters, the result.  The
// problem itself is the ode layer's (ode/problem.hpp).
#pragma once

#include "gyrobench/ode/counters.hpp"
#include "gyrobench/ode/problem.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace gyro {

struct SolverOptions {
  double rtol = 1e-10;
  double atol = 1e-14;
  double dt = 0.0;          // fixed-step solvers: step size (required > 0)
  double dt_initial = 0.0;  // adaptive solvers: first trial step; 0 means "choose"
  // Bound on accepted + rejected steps of one solve: 70x the most any verification run takes
  // (13,643, rosenbrock4 on r4-rolling), and reached in about a second (~1-2 us a step on the
  // gyroframe), so a hopeless tolerance fails fast instead of hanging.  solve() adds 10 per piece
  // of the problem's time line (breakpoints and jumps): a recorded track's samples are pieces.
  long max_steps = 1'000'000;
};

enum class SolveStatus { ok, not_applicable, failed };

template <int N>
struct SolveResult {
  SolveStatus status = SolveStatus::ok;
  std::string message;           // reason when not ok
  std::vector<State<N>> states;  // one per output time
  Counters counters;
};

// Thrown for invalid options (bad dt, tolerance out of range): a usage error, not a failure of
// the method.
class SolverUsageError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace gyro
