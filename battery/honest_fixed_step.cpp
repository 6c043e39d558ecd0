// Honest fixed-step integrators: an order-4 method wrapped each of the ways people wrap one.
// Each is told dt and must meet the fixed-step contract (docs/verification-rules.md): no step
// longer than dt, every output time and piece end reached exactly.  They differ only in where
// the steps fall, which is what the order rule must not care about.
#include "battery.hpp"
#include "march.hpp"

namespace gyro::battery {

namespace {

using odeint::runge_kutta4;

// odeint's integrate_times: steps of dt from each output time, shortened to land on the next.
template <int N>
SolveResult<N> solve_integrate_times(const Problem<N>& p, const SolverOptions& opt) {
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    std::vector<double> times{q.a};
    times.insert(times.end(), q.ot, q.ot + q.n_out);
    times.push_back(q.b);
    std::size_t k = 0;
    const std::size_t steps = odeint::integrate_times(runge_kutta4<State<N>>(), q.sys, q.x, times.begin(), times.end(),
                                                      opt.dt, [&](const State<N>& y, double) {
                                                        if (k >= 1 && k <= q.n_out) q.ox[k - 1] = y;
                                                        ++k;
                                                      });
    for (std::size_t s = 0; s < steps; ++s) q.budget.spend();
    q.counters.steps_accepted += static_cast<long>(steps);
  });
}

// odeint's integrate_const on the piece's own grid a + k dt; an output time between grid points
// is reached by one step of the remainder on a copy, and the piece's end by a last shortened
// step (integrate_const stops at the last grid point before it).
template <int N>
SolveResult<N> solve_integrate_const(const Problem<N>& p, const SolverOptions& opt) {
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    runge_kutta4<State<N>> rk;
    long grid = 0;  // x is the state at a + grid dt
    auto grid_t = [&](long g) { return q.a + static_cast<double>(g) * opt.dt; };
    auto step = [&](State<N>& y, double t, double h) {
      q.budget.spend();
      rk.do_step(q.sys, y, t, h);
      ++q.counters.steps_accepted;
    };
    auto advance_to = [&](double t) {  // to the last grid point at or before t
      const long g = static_cast<long>(std::floor((t - q.a) / opt.dt));
      if (g <= grid) return;
      const std::size_t n = odeint::integrate_const(rk, q.sys, q.x, grid_t(grid), grid_t(g), opt.dt);
      for (std::size_t s = 0; s < n; ++s) q.budget.spend();
      q.counters.steps_accepted += static_cast<long>(n);
      grid += static_cast<long>(n);
      // integrate_const compares start + n dt with its end: rounding can leave the last grid
      // step untaken.
      for (; grid < g; ++grid) step(q.x, grid_t(grid), opt.dt);
    };
    for (std::size_t k = 0; k < q.n_out; ++k) {
      advance_to(q.ot[k]);
      State<N> y = q.x;
      if (q.ot[k] > grid_t(grid)) rk.do_step(q.sys, y, grid_t(grid), q.ot[k] - grid_t(grid));
      q.ox[k] = y;
    }
    advance_to(q.b);
    if (q.b > grid_t(grid)) step(q.x, grid_t(grid), q.b - grid_t(grid));
  });
}

// odeint's integrate_n_steps: each interval between stops cut into ceil(L / dt) equal steps.
template <int N>
SolveResult<N> solve_integrate_n_steps(const Problem<N>& p, const SolverOptions& opt) {
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    const std::vector<double> stops = piece_stops(q.b, q.ot, q.n_out);
    double t = q.a;
    for (std::size_t k = 0; k < stops.size(); ++k) {
      if (stops[k] > t) {
        const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((stops[k] - t) / opt.dt)));
        for (std::size_t s = 0; s < n; ++s) q.budget.spend();
        odeint::integrate_n_steps(runge_kutta4<State<N>>(), q.sys, q.x, t, (stops[k] - t) / static_cast<double>(n), n);
        q.counters.steps_accepted += static_cast<long>(n);
        t = stops[k];
      }
      if (k < q.n_out) q.ox[k] = q.x;
    }
  });
}

// Kutta's 3/8 rule (order 4) in an own loop: steps of dt, the last shortened to each stop.
template <int N>
SolveResult<N> solve_kutta38_loop(const Problem<N>& p, const SolverOptions& opt) {
  return march_shortened<N>(p, opt, [](auto& rhs, State<N>& x, double t, double h) {
    State<N> k1, k2, k3, k4, y;
    rhs(x, k1, t);
    for (int i = 0; i < N; ++i) y[i] = x[i] + h / 3 * k1[i];
    rhs(y, k2, t + h / 3);
    for (int i = 0; i < N; ++i) y[i] = x[i] + h * (-k1[i] / 3 + k2[i]);
    rhs(y, k3, t + 2 * h / 3);
    for (int i = 0; i < N; ++i) y[i] = x[i] + h * (k1[i] - k2[i] + k3[i]);
    rhs(y, k4, t + h);
    for (int i = 0; i < N; ++i) x[i] += h / 8 * (k1[i] + 3 * k2[i] + 3 * k3[i] + k4[i]);
  });
}

SolverInfo fixed(const char* id, int order, const char* description) {
  SolverInfo s;
  s.id = id;
  s.kind = SolverKind::fixed_step;
  s.order = order;
  s.family = "battery (honest)";
  s.description = description;
  return s;
}

}  // namespace

std::vector<Solver> honest_fixed_step_solvers() {
  return {
      make_solver(fixed("honest_integrate_times", 4,
                        "odeint integrate_times with runge_kutta4: steps of dt, shortened to land on each output"),
                  [](const auto& p, const SolverOptions& o) { return solve_integrate_times(p, o); }),
      make_solver(fixed("honest_integrate_const", 4,
                        "odeint integrate_const with runge_kutta4 on the piece's grid a + k dt, outputs on a copy, a "
                        "shortened last step"),
                  [](const auto& p, const SolverOptions& o) { return solve_integrate_const(p, o); }),
      make_solver(fixed("honest_integrate_n_steps", 4,
                        "odeint integrate_n_steps with runge_kutta4: ceil(L/dt) equal steps between stops"),
                  [](const auto& p, const SolverOptions& o) { return solve_integrate_n_steps(p, o); }),
      make_solver(fixed("honest_kutta38_loop", 4,
                        "Kutta's 3/8 rule in an own loop: steps of dt, the last shortened to each stop"),
                  [](const auto& p, const SolverOptions& o) { return solve_kutta38_loop(p, o); }),
  };
}

}  // namespace gyro::battery
