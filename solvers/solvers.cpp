#include "solvers.hpp"

#include "solver_impl.hpp"
#include "timeline.hpp"

#include <boost/numeric/odeint/util/odeint_error.hpp>

#include <cmath>
#include <limits>
#include <sstream>

namespace gyro {

const std::vector<SolverInfo>& solver_list() {
  static const std::vector<SolverInfo> list = {
      {"rk4", SolverKind::fixed_step, 4, false, false, false, false,
       "classic Runge-Kutta, fixed step (Boost.Odeint runge_kutta4)"},
      {"adams_bashforth_moulton", SolverKind::fixed_step, 4, false, false, false, false,
       "4-step Adams-Bashforth-Moulton predictor-corrector, fixed step, RK4 start"},
      {"dopri5", SolverKind::adaptive, 5, true, false, false, false,
       "Dormand-Prince 5(4), FSAL, dense output (Boost.Odeint runge_kutta_dopri5)"},
      {"cash_karp54", SolverKind::adaptive, 5, false, false, false, false,
       "Cash-Karp 5(4) embedded pair (Boost.Odeint runge_kutta_cash_karp54)"},
      {"fehlberg78", SolverKind::adaptive, 8, false, false, false, false,
       "Runge-Kutta-Fehlberg 7(8) embedded pair (Boost.Odeint runge_kutta_fehlberg78)"},
      {"bulirsch_stoer", SolverKind::adaptive, 0, false, false, false, false,
       "Bulirsch-Stoer extrapolation, variable order (Boost.Odeint bulirsch_stoer)"},
      {"rosenbrock4", SolverKind::adaptive, 4, true, true, false, true,
       "Rosenbrock 4(3), L-stable, implicit, dense output (Boost.Odeint rosenbrock4)"},
      {"expm", SolverKind::exact, 0, false, false, true, false,
       "exact propagator: Eigen matrix exponential of the augmented (Van Loan) matrix per "
       "constant-coefficient segment"},
#ifdef GYRO_HAVE_CVODE
      // Declared order: the largest of the variable-order family (CVODE picks 1..max itself).
      {"cvode_adams", SolverKind::adaptive, 12, true, false, false, false,
       "SUNDIALS CVODE Adams-Moulton, variable order 1-12, fixed-point iteration, CVODE's "
       "interpolant for output"},
      {"cvode_bdf", SolverKind::adaptive, 5, true, false, false, true,
       "SUNDIALS CVODE BDF, variable order 1-5, Newton with dense LU (the model's Jacobian, "
       "else difference quotients), CVODE's interpolant for output"},
#endif
  };
  return list;
}

const SolverInfo* find_solver(std::string_view id) {
  for (const auto& s : solver_list())
    if (s.id == id) return &s;
  return nullptr;
}

std::string_view kind_name(SolverKind kind) {
  switch (kind) {
    case SolverKind::fixed_step: return "fixed-step";
    case SolverKind::adaptive: return "adaptive";
    case SolverKind::exact: return "exact";
  }
  return "?";
}

void check_options(const SolverInfo& info, const SolverOptions& opt) {
  if (info.kind == SolverKind::fixed_step && !(opt.dt > 0 && std::isfinite(opt.dt)))
    throw SolverUsageError("solver " + info.id + " needs a step size --dt > 0");
  if (info.kind == SolverKind::adaptive) {
    // Below 1e-15 the controller asks for more than double precision can give.
    if (!(opt.rtol >= 1e-15 && opt.rtol < 1))
      throw SolverUsageError("rtol must lie in [1e-15, 1)");
    if (!(opt.atol >= 0 && opt.atol < 1) || (opt.atol == 0 && opt.rtol == 0))
      throw SolverUsageError("atol must lie in [0, 1)");
  }
  if (opt.max_steps <= 0) throw SolverUsageError("max_steps must be positive");
}

template <int N>
SolveResult<N> solve(std::string_view id, const Problem<N>& problem, const SolverOptions& opt) {
  const SolverInfo* info = find_solver(id);
  if (!info) throw SolverUsageError("unknown solver '" + std::string(id) + "'");
  check_options(*info, opt);
  try {
    if (id == "rk4") return detail::solve_rk4<N>(problem, opt);
    if (id == "adams_bashforth_moulton") return detail::solve_abm<N>(problem, opt);
    if (id == "dopri5") return detail::solve_dopri5<N>(problem, opt);
    if (id == "cash_karp54") return detail::solve_cash_karp54<N>(problem, opt);
    if (id == "fehlberg78") return detail::solve_fehlberg78<N>(problem, opt);
    if (id == "bulirsch_stoer") return detail::solve_bulirsch_stoer<N>(problem, opt);
    if (id == "rosenbrock4") return detail::solve_rosenbrock4<N>(problem, opt);
    if (id == "expm") return detail::solve_expm<N>(problem, opt);
#ifdef GYRO_HAVE_CVODE
    if (id == "cvode_adams") return detail::solve_cvode_adams<N>(problem, opt);
    if (id == "cvode_bdf") return detail::solve_cvode_bdf<N>(problem, opt);
#endif
  } catch (const detail::SolveFailure& e) {
    SolveResult<N> r;
    r.status = SolveStatus::failed;
    r.message = e.what();
    return r;
  } catch (const boost::numeric::odeint::step_adjustment_error& e) {
    SolveResult<N> r;
    r.status = SolveStatus::failed;
    r.message = std::string("step size control failed: ") + e.what();
    return r;
  }
  throw SolverUsageError("solver '" + std::string(id) + "' has no implementation");
}

#define GYRO_INST(n) \
  template SolveResult<n> solve<n>(std::string_view, const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro
