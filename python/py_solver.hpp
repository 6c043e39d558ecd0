// A Python integrator as a gyrobench solver: registered under the name its user gives, judged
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

// A Python function bound to `name` while this object lives: the registered solver `info()` (a
// name is registered once and keeps its kind and order) runs it.  ValueError (`who` naming the
// function called) for a bad name, kind or order, or a `solve` that is not callable.
class BoundSolver {
 public:
  // method_class: "multistep" or "one_step" (None: multistep, the wider bound).
  BoundSolver(const py::object& solve, const py::handle& name, const py::handle& kind, const py::handle& order,
              const char* who, const py::handle& method_class = py::none());
  ~BoundSolver();
  BoundSolver(const BoundSolver&) = delete;
  BoundSolver& operator=(const BoundSolver&) = delete;
  const SolverInfo& info() const { return info_; }

 private:
  SolverInfo info_;
};

// Whether `id` is a Python solver (list_solvers and verify leave them out: they exist only while
// verify_solver runs them).
bool is_python_solver(const std::string& id);

}  // namespace gyro::python
