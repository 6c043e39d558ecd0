// What the battery's integrators share, written as a user outside the project would write it:
// only the installed headers (the Problem, walk_timeline, the registry), an odeint system that
// counts its evaluations, and one interval loop per way of placing fixed steps.
#pragma once

#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/solvers/timeline.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gyro::battery {

namespace odeint = boost::numeric::odeint;

// An odeint system over one piece's right-hand side, counting into `evals`.
template <int N>
struct PieceSystem {
  const PieceFunctions<N>* f;
  long* evals;
  void operator()(const State<N>& x, State<N>& dxdt, double t) const {
    ++*evals;
    f->rhs(x, dxdt, t);
  }
};

// The stops inside one piece [a, b]: its output times, then b.
inline std::vector<double> piece_stops(double a, double b, const double* ot, std::size_t n_out) {
  std::vector<double> s(ot, ot + n_out);
  s.push_back(b);
  (void)a;
  return s;
}

// One classic RK4 step of length h (Kutta 1901), the battery's own.
template <int N, class F>
void rk4_step(F&& rhs, State<N>& x, double t, double h) {
  State<N> k1, k2, k3, k4, y;
  rhs(x, k1, t);
  for (int i = 0; i < N; ++i) y[i] = x[i] + 0.5 * h * k1[i];
  rhs(y, k2, t + 0.5 * h);
  for (int i = 0; i < N; ++i) y[i] = x[i] + 0.5 * h * k2[i];
  rhs(y, k3, t + 0.5 * h);
  for (int i = 0; i < N; ++i) y[i] = x[i] + h * k3[i];
  rhs(y, k4, t + h);
  for (int i = 0; i < N; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

// A fixed-step solver from a one-step rule step(rhs, x, t, h): steps of dt from each stop, the
// last one shortened to land on the next output time or the piece's end (odeint's
// integrate_times places its steps so).
template <int N, class Step>
SolveResult<N> march_shortened(const Problem<N>& p, const SolverOptions& opt, Step&& step) {
  SolveResult<N> res;
  detail::StepBudget budget(opt.max_steps);
  detail::walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        auto rhs = [&](const State<N>& y, State<N>& dy, double t) {
          ++res.counters.rhs_evals;
          f.rhs(y, dy, t);
        };
        double t = a;
        const std::vector<double> stops = piece_stops(a, b, ot, n_out);
        for (std::size_t k = 0; k < stops.size(); ++k) {
          while (t < stops[k]) {
            const double h = std::min(opt.dt, stops[k] - t);
            budget.spend();
            step(rhs, x, t, h);
            ++res.counters.steps_accepted;
            t = h == stops[k] - t ? stops[k] : t + h;
          }
          if (k < n_out) ox[k] = x;
        }
      },
      &res.counters);
  return res;
}

}  // namespace gyro::battery
