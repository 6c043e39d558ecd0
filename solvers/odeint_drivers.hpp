// Boost.Odeint steppers behind the Problem interface: the integration loops.
//
// The loops are written here rather than taken from odeint's integrate_* functions so that
// accepted and rejected steps can be counted exactly and every piece of the time line ends
// exactly on its restart instant.  The steppers, controllers and dense-output interpolants are
// odeint's own.
#pragma once

#include "dense_march.hpp"
#include "gyrobench/solvers/solve_types.hpp"
#include "gyrobench/solvers/timeline.hpp"

#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace gyro::detail {

namespace odeint = boost::numeric::odeint;

// odeint copies systems by value: count through a pointer so that copies share the counter,
// and reach the current piece's functions through a pointer the solve sets per piece.
template <int N>
struct CountingSystem {
  const PieceFunctions<N>* const* piece;
  long* evals;
  void operator()(const State<N>& x, State<N>& dxdt, double t) const {
    ++*evals;
    (*piece)->rhs(x, dxdt, t);
  }
};

// True when t lies on a grid point within rounding of the grid arithmetic.
inline bool same_time(double t, double u, double h) { return std::abs(t - u) <= 1e-9 * h; }

// Fixed step: each piece [a, b] is cut into n = ceil((b - a)/dt) equal steps, so the step
// actually used is (b - a)/n <= dt.  An output time between grid points is reached by one
// classic RK4 step of the remaining length from the grid point before it, on a copy: it does
// not disturb the march (nor a multistep history) and is accurate to the method's order.
template <int N, class Stepper>
SolveResult<N> solve_fixed(const Problem<N>& p, const SolverOptions& opt, Stepper stepper) {
  SolveResult<N> res;
  const PieceFunctions<N>* piece = nullptr;
  CountingSystem<N> sys{&piece, &res.counters.rhs_evals};
  StepBudget budget(opt.max_steps);
  // The whole march is counted before it starts (in floating point: len/dt may exceed a long),
  // so a step too small is refused at once, not after hours or through an integer overflow.
  if (!p.times.empty()) {
    const double steps = (p.times.back() - p.t0) / opt.dt;
    if (!(steps <= static_cast<double>(opt.max_steps))) {
      std::ostringstream msg;
      // The count in whole steps (the march ends with a shorter one): 1200 s / 0.0012 s is
      // 1000000.0000000001 in doubles, 1000001 steps, which "1e+06" would hide.
      msg << "dt = " << opt.dt << " s needs ";
      if (steps < 1e15)
        msg << std::fixed << std::setprecision(0) << std::ceil(steps) << std::defaultfloat << std::setprecision(6);
      else
        msg << steps;
      msg << " steps over [" << p.t0 << ", " << p.times.back() << "] s, more than the step budget (" << opt.max_steps
          << "): give a larger --dt";
      throw SolverUsageError(msg.str());
    }
  }
  odeint::runge_kutta4<State<N>> partial;
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        piece = &f;
        if constexpr (requires { stepper.reset(); }) stepper.reset();
        const double len = b - a;
        long n = std::max(1L, static_cast<long>(std::ceil(len / opt.dt - 1e-9)));
        const double h = len / static_cast<double>(n);
        long j = 0;  // grid index of x
        std::size_t k = 0;
        auto grid_t = [&](long idx) { return idx == n ? b : a + static_cast<double>(idx) * h; };
        auto step_to = [&](long target) {
          while (j < target) {
            budget.spend();
            stepper.do_step(sys, x, grid_t(j), h);
            ++j;
            ++res.counters.steps_accepted;
          }
        };
        for (; k < n_out; ++k) {
          const double t = ot[k];
          long g = std::min(n, static_cast<long>(std::floor((t - a) / h)));
          if (g + 1 <= n && same_time(t, grid_t(g + 1), h)) ++g;
          step_to(g);
          if (same_time(t, grid_t(g), h)) {
            ox[k] = x;
          } else {
            State<N> y = x;
            partial.do_step(sys, y, grid_t(g), t - grid_t(g));
            ox[k] = y;
          }
        }
        step_to(n);
      },
      &res.counters);
  return res;
}

// Controlled stepper without dense output: every output time is hit exactly by shortening the
// step that would pass it.
template <int N, class Controlled>
SolveResult<N> solve_controlled(const Problem<N>& p, const SolverOptions& opt, Controlled ctrl) {
  SolveResult<N> res;
  const PieceFunctions<N>* piece = nullptr;
  CountingSystem<N> sys{&piece, &res.counters.rhs_evals};
  StepBudget budget(opt.max_steps);
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        piece = &f;
        if constexpr (requires { ctrl.reset(); }) ctrl.reset();
        double t = a;
        double dt = opt.dt_initial > 0 ? opt.dt_initial : (b - a) * 1e-3;
        for (std::size_t k = 0; k <= n_out; ++k) {
          const double target = k < n_out ? ot[k] : b;
          while (t < target) {
            const double remaining = target - t;
            const bool clamped = dt >= remaining;
            const double saved = dt;
            double dt_try = clamped ? remaining : dt;
            budget.spend();
            if (ctrl.try_step(sys, x, t, dt_try) == odeint::success) {
              ++res.counters.steps_accepted;
              if (clamped) t = target;  // land exactly, whatever rounding t += dt did
              dt = clamped ? std::max(dt_try, saved) : dt_try;
              if (!all_finite<N>(x)) throw SolveFailure("the solution became non-finite");
            } else {
              ++res.counters.steps_rejected;
              dt = dt_try;
            }
          }
          if (k < n_out) ox[k] = x;
        }
      },
      &res.counters);
  return res;
}

}  // namespace gyro::detail
