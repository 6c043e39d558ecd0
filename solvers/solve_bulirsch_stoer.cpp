// Bulirsch–Stoer extrapolation (odeint's bulirsch_stoer: modified midpoint, Richardson
// extrapolation with order and step control).  Output times are hit exactly.
#include "odeint_drivers.hpp"
#include "solver_impl.hpp"

namespace gyro::detail {

template <int N>
SolveResult<N> solve_bulirsch_stoer(const Problem<N>& p, const SolverOptions& opt) {
  return solve_controlled<N>(p, opt, odeint::bulirsch_stoer<State<N>>(opt.atol, opt.rtol));
}

#define GYRO_INST(n) template SolveResult<n> solve_bulirsch_stoer<n>(const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro::detail
