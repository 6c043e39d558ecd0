// A Python integrator as a gyrobench solver: a Solver value under the name its user gives, judged
// by verify_solver under the same rules as every built-in solver.
//
// The solver walks the problem's time line as every built-in one does (walk_timeline): on each
// smooth piece [a, b] it calls the Python function once,
//     states, counters = solve(rhs, (a, b), x0, t_eval, rtol=..., atol=..., dt=...)
// with rhs(t, x) that piece's right-hand side (SciPy's fun(t, y)), x0 the state at a, and t_eval
// the outputs inside the piece followed by b; `states` is len(t_eval) x N.  The rhs evaluations
// are counted by gyrobench, the steps taken from `counters`.
#pragma once

#include "py_case.hpp"

#include "gyrobench/solvers/solvers.hpp"

namespace gyro::python {

void bind_solver(py::module_& m);

// A Python solve that broke verify_solver's contract (returned no steps_accepted): the caller's
// usage error, raised as ValueError from the call, not judged as a failed solve.
class SolveContractError : public Error {
 public:
  using Error::Error;
};

// A Python function as a Solver value for the length of one call (verify_solver, run_solver):
// never registered, so nothing outlives the call and another thread's call under the same name
// runs its own function.  ValueError (`who` naming the function called) for a bad name (not
// [a-z0-9_]+, or a built-in solver's), kind or order, or a `solve` that is not callable.  Made
// and destroyed with the GIL held; its solver may run in any thread (each solve takes the GIL).
class PythonSolver {
 public:
  // method_class: "multistep" or "one_step" (None: multistep, the wider bound).
  PythonSolver(const py::object& solve, const py::handle& name, const py::handle& kind, const py::handle& order,
               const char* who, const py::handle& method_class = py::none());
  PythonSolver(const PythonSolver&) = delete;
  PythonSolver& operator=(const PythonSolver&) = delete;
  const Solver& solver() const { return solver_; }

 private:
  py::object solve_;  // what solver_'s functions call, by this object's address
  Solver solver_;
};

}  // namespace gyro::python
