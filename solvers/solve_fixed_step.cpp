// Fixed-step solvers: classic RK4 (order 4) and the Adams–Bashforth–Moulton
// predictor–corrector with 4 steps (order 4; started by RK4 steps, as odeint does).
#include "odeint_drivers.hpp"
#include "solver_impl.hpp"

namespace gyro::detail {

template <int N>
SolveResult<N> solve_rk4(const Problem<N>& p, const SolverOptions& opt) {
  return solve_fixed<N>(p, opt, odeint::runge_kutta4<State<N>>());
}

template <int N>
SolveResult<N> solve_abm(const Problem<N>& p, const SolverOptions& opt) {
  return solve_fixed<N>(p, opt, odeint::adams_bashforth_moulton<4, State<N>>());
}

#define GYRO_INST(n)                                                             \
  template SolveResult<n> solve_rk4<n>(const Problem<n>&, const SolverOptions&); \
  template SolveResult<n> solve_abm<n>(const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro::detail
