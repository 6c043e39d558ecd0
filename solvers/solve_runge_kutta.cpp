// Embedded Runge–Kutta pairs with odeint's standard error controller:
// err_i = |x_err_i| / (atol + rtol |x_i|); a step is accepted when max_i err_i <= 1.
//   dopri5       Dormand–Prince 5(4), FSAL, with its 4th-order continuous extension;
//   cash_karp54  Cash–Karp 5(4), output times hit exactly;
//   fehlberg78   Runge–Kutta–Fehlberg 7(8), output times hit exactly.
#include "odeint_drivers.hpp"
#include "solver_impl.hpp"

namespace gyro::detail {

template <int N>
SolveResult<N> solve_dopri5(const Problem<N>& p, const SolverOptions& opt) {
  SolveResult<N> res;
  const PieceFunctions<N>* piece = nullptr;
  CountingSystem<N> sys{&piece, &res.counters.rhs_evals};
  StepBudget budget(opt.max_steps);
  auto ctrl = odeint::make_controlled(opt.atol, opt.rtol, odeint::runge_kutta_dopri5<State<N>>());
  State<N> dxdt{}, x_new{}, dxdt_new{}, x_old{}, dxdt_old{};
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        piece = &f;
        ctrl.reset();
        const double dt0 = opt.dt_initial > 0 ? opt.dt_initial : (b - a) * 1e-3;
        dense_march<N>(
            x, a, b, ot, n_out, ox, dt0, budget, res.counters,
            [&](const State<N>& x0, double t0) { sys(x0, dxdt, t0); },  // FSAL: f at the start
            [&](State<N>& xx, double& t, double& dt) {
              if (ctrl.try_step(sys, xx, dxdt, t, x_new, dxdt_new, dt) != odeint::success) return false;
              x_old = xx;
              dxdt_old = dxdt;
              xx = x_new;
              dxdt = dxdt_new;
              return true;
            },
            [&](double t, double t_old, double t_new, State<N>& out) {
              ctrl.stepper().calc_state(t, out, x_old, dxdt_old, t_old, x_new, dxdt_new, t_new);
            });
      },
      &res.counters);
  return res;
}

template <int N>
SolveResult<N> solve_cash_karp54(const Problem<N>& p, const SolverOptions& opt) {
  return solve_controlled<N>(p, opt,
                             odeint::make_controlled(opt.atol, opt.rtol, odeint::runge_kutta_cash_karp54<State<N>>()));
}

template <int N>
SolveResult<N> solve_fehlberg78(const Problem<N>& p, const SolverOptions& opt) {
  return solve_controlled<N>(p, opt,
                             odeint::make_controlled(opt.atol, opt.rtol, odeint::runge_kutta_fehlberg78<State<N>>()));
}

#define GYRO_INST(n)                                                                     \
  template SolveResult<n> solve_dopri5<n>(const Problem<n>&, const SolverOptions&);      \
  template SolveResult<n> solve_cash_karp54<n>(const Problem<n>&, const SolverOptions&); \
  template SolveResult<n> solve_fehlberg78<n>(const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro::detail
