// The built-in solvers, registered once: each entry is a solver's description and its solve
// functions (the implementations are in solve_*.cpp, declared in solver_impl.hpp).  Adding a
// built-in solver is its own file plus one entry here; a program of its own calls
// register_solver() instead (examples/own-solver).
#include "gyrobench/solvers/solvers.hpp"
#include "solver_impl.hpp"

namespace gyro {

namespace {

SolverInfo info(std::string id, SolverKind kind, int order, std::string family, std::string description) {
  SolverInfo i;
  i.id = std::move(id);
  i.kind = kind;
  i.order = order;
  i.family = std::move(family);
  i.description = std::move(description);
  i.origin = SolverOrigin::built_in;
  return i;
}

SolverInfo dense(SolverInfo i) {
  i.dense = true;
  return i;
}

SolverInfo stiff(SolverInfo i) {
  i.stiff = true;
  return i;
}

// An embedded pair carrying its higher-order solution, or an extrapolation method (MethodClass).
SolverInfo one_step(SolverInfo i) {
  i.method_class = MethodClass::one_step;
  return i;
}

// The method picks its order itself, up to the declared one.
SolverInfo variable(SolverInfo i) {
  i.order_kind = OrderKind::variable;
  return i;
}

}  // namespace

std::vector<Solver> make_builtin_solvers() {
  using namespace detail;
  const std::string odeint = "Boost.Odeint";
  std::vector<Solver> out;
  out.push_back(make_solver(
      info("rk4", SolverKind::fixed_step, 4, odeint, "classic Runge-Kutta, fixed step (Boost.Odeint runge_kutta4)"),
      [](const auto& p, const SolverOptions& o) { return solve_rk4(p, o); }));
  out.push_back(make_solver(info("adams_bashforth_moulton", SolverKind::fixed_step, 4, odeint,
                                 "4-step Adams-Bashforth-Moulton predictor-corrector, fixed step, RK4 start"),
                            [](const auto& p, const SolverOptions& o) { return solve_abm(p, o); }));
  out.push_back(
      make_solver(one_step(dense(info("dopri5", SolverKind::adaptive, 5, odeint,
                                      "Dormand-Prince 5(4), FSAL, dense output (Boost.Odeint runge_kutta_dopri5)"))),
                  [](const auto& p, const SolverOptions& o) { return solve_dopri5(p, o); }));
  out.push_back(make_solver(one_step(info("cash_karp54", SolverKind::adaptive, 5, odeint,
                                          "Cash-Karp 5(4) embedded pair (Boost.Odeint runge_kutta_cash_karp54)")),
                            [](const auto& p, const SolverOptions& o) { return solve_cash_karp54(p, o); }));
  out.push_back(
      make_solver(one_step(info("fehlberg78", SolverKind::adaptive, 8, odeint,
                                "Runge-Kutta-Fehlberg 7(8) embedded pair (Boost.Odeint runge_kutta_fehlberg78)")),
                  [](const auto& p, const SolverOptions& o) { return solve_fehlberg78(p, o); }));
  out.push_back(make_solver(
      one_step(variable(info("bulirsch_stoer", SolverKind::adaptive, 0, odeint,
                             "Bulirsch-Stoer extrapolation, variable order (Boost.Odeint bulirsch_stoer)"))),
      [](const auto& p, const SolverOptions& o) { return solve_bulirsch_stoer(p, o); }));
  {
    SolverInfo r =
        one_step(stiff(dense(info("rosenbrock4", SolverKind::adaptive, 4, odeint,
                                  "Rosenbrock 4(3), L-stable, implicit, dense output (Boost.Odeint rosenbrock4)"))));
    r.needs_jacobian = true;
    out.push_back(make_solver(r, [](const auto& p, const SolverOptions& o) { return solve_rosenbrock4(p, o); }));
  }
  {
    SolverInfo e = info("expm", SolverKind::exact, 0, "gyrobench (Eigen)",
                        "exact propagator per constant-coefficient segment: the closed-form step of two complex "
                        "equations (phi-functions of the 2x2 matrix), else Eigen's exponential of the augmented "
                        "(Van Loan) matrix");
    e.needs_lti = true;
    e.order_kind = OrderKind::exact;
    out.push_back(make_solver(e, [](const auto& p, const SolverOptions& o) { return solve_expm(p, o); }));
  }
#ifdef GYRO_HAVE_CVODE
  // Declared order: the largest of the variable-order family (CVODE picks 1..max itself).
  const std::string cvode = "SUNDIALS CVODE";
  // The peer the report's work comparison sets the others against.
  const auto peer = [](SolverInfo i) {
    i.peer = true;
    return i;
  };
  out.push_back(
      make_solver(peer(variable(dense(info("cvode_adams", SolverKind::adaptive, 12, cvode,
                                           "SUNDIALS CVODE Adams-Moulton, variable order 1-12, fixed-point iteration, "
                                           "CVODE's interpolant for output")))),
                  [](const auto& p, const SolverOptions& o) { return solve_cvode_adams(p, o); }));
  out.push_back(make_solver(
      peer(variable(stiff(dense(info("cvode_bdf", SolverKind::adaptive, 5, cvode,
                                     "SUNDIALS CVODE BDF, variable order 1-5, Newton with dense LU (the "
                                     "model's Jacobian, else difference quotients), CVODE's interpolant for "
                                     "output"))))),
      [](const auto& p, const SolverOptions& o) { return solve_cvode_bdf(p, o); }));
#endif
  return out;
}

}  // namespace gyro
