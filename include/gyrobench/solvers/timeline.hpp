// The part every solver shares, the API a solver of your own is written against
// (docs/extending.md): walk the problem's time line piece by piece (walk_timeline), bound the
// work of one solve (StepBudget), say that the integration broke down (SolveFailure).
//
// A piece is an interval [a, b] between two consecutive restart instants (breakpoints, jumps,
// the last output time).  Inside a piece the right-hand side is smooth, so a solver integrates
// it in one go; at its end the solver stops exactly, jumps are applied, and the next piece
// starts afresh (multistep histories and step-size controllers reset).
//
// Convention: an output time equal to a jump time reports the state after the jump.
#pragma once

#include "gyrobench/ode/error.hpp"
#include "gyrobench/ode/interrupt.hpp"
#include "gyrobench/solvers/solve_types.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string_view>
#include <type_traits>

namespace gyro {

// Thrown inside a solver when the integration breaks down; turned into SolveStatus::failed.
class SolveFailure : public FailureError {
 public:
  using FailureError::FailureError;
};

// How a failure over the step budget begins (StepBudget, CVODE's and a wrapper's own limits): the
// rules tell a rung the budget cannot afford from a solver that broke down by it.
inline constexpr std::string_view kStepLimitReached = "step limit reached";
inline bool is_step_limit(std::string_view message) {
  return message.substr(0, kStepLimitReached.size()) == kStepLimitReached;
}

template <int N>
bool all_finite(const State<N>& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// For the implicit and multistep solvers, which check f itself: their error estimates turn NaN
// with it, and a step controller then shrinks the step towards the bad instant without end.
inline std::string non_finite_rhs_message(double t) {
  std::ostringstream msg;
  msg << "the right-hand side became non-finite at t = " << t;
  return msg.str();
}

template <int N>
void check_problem(const Problem<N>& p) {
  if (!p.rhs) throw SolverUsageError("problem has no right-hand side");
  if (!std::isfinite(p.t0)) throw SolverUsageError("problem start time is not finite");
  // The times themselves were checked when they were set (OutputTimes): finite, non-decreasing.
  if (!p.times.empty() && !(p.times.front() >= p.t0))
    throw SolverUsageError("output times must not precede the start time");
}

namespace detail {

// A piece shorter than 1e-12 max(1, |a|) s lies below the time resolution of a step-size
// controller (an initial step of (b - a) 1e-3 underflows to 0, and CVODE calls the stop time
// "behind" t0): it is one explicit trapezoid (Heun) step from a to each output and to b, error
// O(h^3 |d3x/dt3|), below rounding for any rate under 1e3/s.  Counted in `counters`.
inline bool short_piece(double a, double b) { return b - a < 1e-12 * std::max(1.0, std::abs(a)); }

template <int N>
void heun_piece(const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
                State<N>* ox, Counters* counters) {
  auto heun = [&](double h) {
    State<N> f0, y1, f1, y;
    f.rhs(x, f0, a);
    for (int i = 0; i < N; ++i) y1[i] = x[i] + h * f0[i];
    f.rhs(y1, f1, a + h);
    for (int i = 0; i < N; ++i) y[i] = x[i] + 0.5 * h * (f0[i] + f1[i]);
    if (counters) counters->rhs_evals += 2;
    return y;
  };
  for (std::size_t k = 0; k < n_out; ++k) ox[k] = heun(ot[k] - a);
  x = heun(b - a);
  if (counters) ++counters->steps_accepted;
}

}  // namespace detail

// advance(f, x, a, b, out_t, n_out, out_x): integrate x from a to b with the piece's functions
// f (x holds the state at a on entry and at b on return), writing the state at each out_t[i]
// (a < out_t[i] < b) to out_x[i].  An advance without the f parameter (a solver that reads the
// problem's other forms, as expm its lti) is called so, and no piece's functions are built for
// it: on a recorded track that is a closure per sample.
// Pieces too short for any step control are taken by heun_piece instead (work into `counters`).
template <int N, class Advance>
void walk_timeline(const Problem<N>& p, std::vector<State<N>>& out, Advance&& advance, Counters* counters = nullptr) {
  check_problem(p);
  // A fresh, value-initialised vector: one memset, where assign() stores state by state.
  out = std::vector<State<N>>(p.times.size());
  if (p.times.empty()) return;
  const double t_last = p.times.back();

  // The stops: the breakpoints and jumps inside (t0, t_last], sorted and distinct, then t_last.
  // Breakpoints already sorted and distinct with no jumps (a recorded track's 10^6 segment
  // boundaries) are walked where they are, not copied.
  std::vector<double> merged;
  const double* first = nullptr;
  const double* last = nullptr;
  const auto& bp = p.breakpoints;
  bool ascending = p.jumps.empty();  // and every breakpoint finite, each above the one before
  for (std::size_t k = 0; ascending && k < bp.size(); ++k)
    ascending = std::isfinite(bp[k]) && (k == 0 || bp[k] > bp[k - 1]);
  if (ascending) {
    first = bp.data() + (std::upper_bound(bp.begin(), bp.end(), p.t0) - bp.begin());
    last = bp.data() + (std::lower_bound(bp.begin(), bp.end(), t_last) - bp.begin());
  } else {
    for (double t : bp)
      if (t > p.t0 && t < t_last) merged.push_back(t);
    for (const auto& j : p.jumps)
      if (j.t > p.t0 && j.t <= t_last) merged.push_back(j.t);
    std::sort(merged.begin(), merged.end());
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
    if (!merged.empty() && merged.back() == t_last) merged.pop_back();  // t_last is the last stop below
    first = merged.data();
    last = merged.data() + merged.size();
  }

  auto apply_jumps_at = [&](double t, State<N>& x) {
    for (const auto& j : p.jumps)
      if (j.t == t)
        for (int i = 0; i < N; ++i) x[i] += j.delta[i];
  };

  State<N> x = p.x0;
  double t = p.t0;
  apply_jumps_at(t, x);
  std::size_t i = 0;
  while (i < p.times.size() && p.times[i] == t) out[i++] = x;

  for (const double* sp = first;; ++sp) {
    const double b = sp < last ? *sp : t_last;
    interruption_point_now();
    // The outputs before b (times are sorted): ot[i, j).  A few are looked at one by one before
    // a binary search (a recorded track's piece holds none or one or two); both give the first
    // output at or after b.
    std::size_t j = i;
    for (int probe = 0; probe < 4 && j < p.times.size() && p.times[j] < b; ++probe) ++j;
    if (j < p.times.size() && p.times[j] < b)
      j = static_cast<std::size_t>(
          std::lower_bound(p.times.begin() + static_cast<std::ptrdiff_t>(j), p.times.end(), b) - p.times.begin());
    constexpr bool without_functions =
        std::is_invocable_v<Advance&, State<N>&, double, double, const double*, std::size_t, State<N>*>;
    if (detail::short_piece(t, b)) {
      detail::heun_piece<N>(piece_functions(p, t, b), x, t, b, p.times.data() + i, j - i, out.data() + i, counters);
    } else if constexpr (without_functions) {
      advance(x, t, b, p.times.data() + i, j - i, out.data() + i);
    } else {
      advance(piece_functions(p, t, b), x, t, b, p.times.data() + i, j - i, out.data() + i);
    }
    if (!all_finite<N>(x)) {
      std::ostringstream msg;
      msg << "the solution became non-finite before t = " << b;
      throw SolveFailure(msg.str());
    }
    t = b;
    apply_jumps_at(t, x);
    i = j;
    while (i < p.times.size() && p.times[i] == t) out[i++] = x;
    if (sp >= last) break;  // t_last reached
  }
}

// Bound on the total number of step attempts of one solve (odeint's max_step_checker does the
// same per observer interval; a solve-wide bound is what keeps a bad tolerance from hanging).
class StepBudget {
 public:
  explicit StepBudget(long max_steps) : max_(max_steps) {}
  void spend() {
    interruption_point();
    if (++used_ > max_) {
      std::ostringstream msg;
      msg << kStepLimitReached << " (" << max_ << " steps): tolerance or step size too demanding";
      throw SolveFailure(msg.str());
    }
  }

 private:
  long max_;
  long used_ = 0;
};

}  // namespace gyro
