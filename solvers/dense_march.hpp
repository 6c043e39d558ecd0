// Free stepping with a method's own interpolant for the output times (dopri5, rosenbrock4).
// Kept free of C++20 so that the rosenbrock4 unit, which Boost 1.74's uBLAS forces to C++17
// (it calls std::allocator::construct, removed in C++20), can include it.
#pragma once

#include "gyrobench/solvers/timeline.hpp"

#include <algorithm>

namespace gyro::detail {

// Free stepping with the method's own interpolant for the output times.  `Step` performs one
// attempt and reports success; `Interp` evaluates the last accepted step's interpolant.  The
// step is only ever shortened to end a piece exactly (its end is a kink or a jump).
template <int N, class Begin, class Attempt, class Interp>
void dense_march(State<N>& x, double a, double b, const double* ot, std::size_t n_out, State<N>* ox, double dt,
                 StepBudget& budget, Counters& c, Begin&& begin, Attempt&& attempt, Interp&& interp) {
  double t = a;
  std::size_t k = 0;
  begin(x, t);
  while (t < b) {
    const double remaining = b - t;
    const bool clamped = dt >= remaining;
    const double saved = dt;
    double dt_try = clamped ? remaining : dt;
    const double t_old = t;
    budget.spend();
    if (!attempt(x, t, dt_try)) {
      ++c.steps_rejected;
      dt = dt_try;
      continue;
    }
    ++c.steps_accepted;
    if (clamped) t = b;
    dt = clamped ? std::max(dt_try, saved) : dt_try;
    if (!all_finite<N>(x)) throw SolveFailure("the solution became non-finite");
    while (k < n_out && ot[k] <= t) {
      if (ot[k] == t)
        ox[k] = x;
      else
        interp(ot[k], t_old, t, ox[k]);
      ++k;
    }
  }
  // Times that rounding left behind (ot[k] < b but > the last t) cannot exist: t ends at b.
}

}  // namespace gyro::detail
