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

// The stops inside one piece: its output times, then its end b.
inline std::vector<double> piece_stops(double b, const double* ot, std::size_t n_out) {
  std::vector<double> s(ot, ot + n_out);
  s.push_back(b);
  return s;
}

// One piece of the time line as the battery's integrators see it: the piece's counted system,
// the counters, the state (at a on entry, at b on return), [a, b], its outputs ot[0, n_out) and
// where their states go.
template <int N>
struct Piece {
  PieceSystem<N> sys;
  Counters& counters;
  StepBudget& budget;
  State<N>& x;
  double a, b;
  const double* ot;
  std::size_t n_out;
  State<N>* ox;
};

// walk_timeline with a counted system: advance(Piece<N>&) for each piece.
template <int N, class Advance>
SolveResult<N> by_pieces(const Problem<N>& p, const SolverOptions& opt, Advance&& advance) {
  SolveResult<N> res;
  StepBudget budget(opt.max_steps);
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        Piece<N> piece{PieceSystem<N>{&f, &res.counters.rhs_evals}, res.counters, budget, x, a, b, ot, n_out, ox};
        advance(piece);
      },
      &res.counters);
  return res;
}

// One classic RK4 step of length h (Kutta 1901), the battery's own; `w4` is the last weight
// (1/6; anything else is the battery's RK4 with a typo).
template <int N, class F>
void rk4_step(F&& rhs, State<N>& x, double t, double h, double w4 = 1.0 / 6) {
  State<N> k1, k2, k3, k4, y;
  rhs(x, k1, t);
  for (int i = 0; i < N; ++i) y[i] = x[i] + 0.5 * h * k1[i];
  rhs(y, k2, t + 0.5 * h);
  for (int i = 0; i < N; ++i) y[i] = x[i] + 0.5 * h * k2[i];
  rhs(y, k3, t + 0.5 * h);
  for (int i = 0; i < N; ++i) y[i] = x[i] + h * k3[i];
  rhs(y, k4, t + h);
  for (int i = 0; i < N; ++i) x[i] += h * (k1[i] / 6 + k2[i] / 3 + k3[i] / 3 + w4 * k4[i]);
}

// A fixed-step solver from a one-step rule step(rhs, x, t, h): steps of dt from each stop, the
// last one shortened to land on the next output time or the piece's end (odeint's
// integrate_times places its steps so).
template <int N, class Step>
SolveResult<N> march_shortened(const Problem<N>& p, const SolverOptions& opt, Step&& step) {
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    double t = q.a;
    const std::vector<double> stops = piece_stops(q.b, q.ot, q.n_out);
    for (std::size_t k = 0; k < stops.size(); ++k) {
      while (t < stops[k]) {
        const double h = std::min(opt.dt, stops[k] - t);
        q.budget.spend();
        step(q.sys, q.x, t, h);
        ++q.counters.steps_accepted;
        t = h == stops[k] - t ? stops[k] : t + h;
      }
      if (k < q.n_out) q.ox[k] = q.x;
    }
  });
}

// integrate_times over each piece with an adaptive stepper built from (atol, rtol).
template <int N, class Make>
SolveResult<N> march_times(const Problem<N>& p, const SolverOptions& opt, Make make) {
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    std::vector<double> times{q.a};
    times.insert(times.end(), q.ot, q.ot + q.n_out);
    times.push_back(q.b);
    std::size_t k = 0;
    auto st = make(opt.atol, opt.rtol);
    const std::size_t steps = odeint::integrate_times(st, q.sys, q.x, times.begin(), times.end(), (q.b - q.a) * 1e-3,
                                                      [&](const State<N>& y, double) {
                                                        if (k >= 1 && k <= q.n_out) q.ox[k - 1] = y;
                                                        ++k;
                                                      });
    for (std::size_t s = 0; s < steps; ++s) q.budget.spend();
    q.counters.steps_accepted += static_cast<long>(steps);
  });
}

}  // namespace gyro::battery
