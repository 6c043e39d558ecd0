// Declarations of the individual solver entry points (internal to solvers/).
#pragma once

#include "gyrobench/solvers/solve_types.hpp"
#include "gyrobench/solvers/solvers.hpp"

namespace gyro::detail {

#define GYRO_DECLARE_SOLVER(name) \
  template <int N>                \
  SolveResult<N> name(const Problem<N>& p, const SolverOptions& opt);
GYRO_DECLARE_SOLVER(solve_rk4)
GYRO_DECLARE_SOLVER(solve_abm)
GYRO_DECLARE_SOLVER(solve_dopri5)
GYRO_DECLARE_SOLVER(solve_cash_karp54)
GYRO_DECLARE_SOLVER(solve_fehlberg78)
GYRO_DECLARE_SOLVER(solve_bulirsch_stoer)
GYRO_DECLARE_SOLVER(solve_rosenbrock4)
GYRO_DECLARE_SOLVER(solve_expm)
#ifdef GYRO_HAVE_CVODE
GYRO_DECLARE_SOLVER(solve_cvode_adams)
GYRO_DECLARE_SOLVER(solve_cvode_bdf)
#endif
#undef GYRO_DECLARE_SOLVER

}  // namespace gyro::detail
