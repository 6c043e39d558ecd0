// The Python module gyrobench: the cases (gyrobench.Case), the solvers, one run, verify, and a
// Python integrator judged by the rules (verify_solver).  Every function is the command line's
// own, called through the public API; long work releases the GIL.
#include "convert.hpp"
#include "py_case.hpp"
#include "py_solver.hpp"

#include "gyrobench/cases/equations.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/sweeps/timing.hpp"
#include "gyrobench/verify/listing.hpp"
#include "gyrobench/verify/run_case.hpp"
#include "gyrobench/verify/verify_run.hpp"

#include <pybind11/stl.h>

#include <functional>
#include <optional>

namespace gyro::python {

using namespace pybind11::literals;

namespace {

const Solver& solver_arg(const py::handle& arg) {
  const std::string id = str_arg(arg, "solver");
  const Solver* s = find_solver(id);
  if (!s) throw InputError("unknown solver '" + one_line(id) + "' (gyrobench.list_solvers() lists them)");
  return *s;
}

// The run's options from their keyword arguments, each a real number or None.
RunRequest request_of(const py::handle& rtol, const py::handle& atol, const py::handle& dt, bool complex_form) {
  RunRequest r;
  if (const auto v = optional_real(rtol, "rtol")) r.rtol = *v;
  r.atol = optional_real(atol, "atol");
  r.dt = optional_real(dt, "dt");
  r.complex_form = complex_form;
  r.option_prefix = "";
  return r;
}

// One run as run_case makes it, as the results schema's run document with its arrays in NumPy.
py::dict run_document_py(const PyCase& pc, const Solver& s, const RunRequest& req) {
  CaseRunResult r;
  {
    const ReleasedGil unlocked;
    r = run_case(pc.id(), *pc.run, s, req);
  }
  if (r.out.status == SolveStatus::failed)
    throw FailureError("solver " + s.id + " failed on " + pc.id() + ": " + r.out.message);
  // The schema's document without its arrays, which go to NumPy directly.
  Trajectory numeric = std::move(r.out.numeric);
  std::optional<Trajectory> reference = std::move(r.out.reference);
  r.out.reference.reset();
  nlohmann::ordered_json j;
  to_json(j, run_document(pc.id(), s, pc.values, *pc.run, req, r));
  py::dict d = to_python(j);
  const std::size_t n = pc.run->state_names().size();
  d["times"] = vector_array(numeric.times);
  d["states"] = rows_array(numeric.states, n);
  d["reference"] = reference ? py::object(rows_array(reference->states, n)) : py::object(py::none());
  return d;
}

py::dict run_py(const py::object& c, const py::object& solver, const py::object& rtol, const py::object& atol,
                const py::object& dt, bool complex_form) {
  return run_document_py(*CaseArg(c), solver_arg(solver), request_of(rtol, atol, dt, complex_form));
}

py::dict run_solver_py(const py::object& c, const py::object& solve, const py::object& name, const py::object& kind,
                       const py::object& order, const py::object& rtol, const py::object& atol, const py::object& dt,
                       const py::object& method_class) {
  const CaseArg arg(c);
  const PyCase& pc = *arg;
  const RunRequest req = request_of(rtol, atol, dt, false);
  const PythonSolver python(solve, name, kind, order, "run_solver", method_class);
  return run_document_py(pc, python.solver(), req);
}

py::dict verify_py(const py::object& c, const py::object& solver) {
  std::vector<CaseAt> cases;
  if (c.is_none()) {
    for (const auto& k : case_list()) cases.push_back({k.get(), {}});
  } else {
    const CaseArg arg(c);
    cases.push_back({(*arg).c, (*arg).values});
  }
  std::vector<const Solver*> solvers;
  if (solver.is_none()) {
    for (const Solver& s : solver_list()) solvers.push_back(&s);
  } else {
    solvers.push_back(&solver_arg(solver));
  }
  VerifyDocument doc;
  {
    const ReleasedGil unlocked;
    doc = run_verification(cases, solvers, false);
    // Every built-in case ran: every numbered equation of the papers accounted for, as verify does.
    if (c.is_none()) {
      doc.equations = account_equations(doc.claims, doc.cases);
      doc.cross_references = account_cross_references();
    }
  }
  nlohmann::ordered_json j;
  to_json(j, doc);
  return to_python(j);
}

// The C++ side of the benchmarks (benchmarks/python/): the median CPU time per call (time_calls,
// the study's timing) of a run as run() makes it (run_case: the solve, the reference, the error
// norms) without the document and its conversion to Python ("run"), or of the solve alone at
// the options run() derives ("solve").
py::dict cpp_seconds(const py::object& c, const py::object& solver, const std::string& what, const py::object& reps,
                     const py::object& rtol, const py::object& dt, const py::object& min_batch) {
  const CaseArg arg(c);
  const PyCase& pc = *arg;
  const Solver& s = solver_arg(solver);
  const RunRequest req = request_of(rtol, py::none(), dt, false);
  if (what != "run" && what != "solve") throw InputError("_cpp_seconds: what is 'run' or 'solve'");
  const int repetitions = static_cast<int>(whole_arg(reps, "repetitions", 1, 1000));
  const double min_batch_seconds = real_arg(min_batch, "min_batch_seconds");
  check_timing(repetitions, min_batch_seconds);
  Timing t;
  {
    const ReleasedGil unlocked;
    const SolverOptions opt = run_case(pc.id(), *pc.run, s, req).options;
    const auto call =
        what == "run" ? std::function<void()>([&] { run_case(pc.id(), *pc.run, s, req); }) : std::function<void()>([&] {
          if (pc.run->solve_only(s, opt) != SolveStatus::ok)
            throw FailureError("solver " + s.id + " failed on " + pc.id());
        });
    t = time_calls(call, repetitions, min_batch_seconds);
  }
  py::dict d;
  d["us"] = t.us;
  d["cv"] = t.cv;
  d["repetitions"] = t.repetitions;
  return d;
}

// A scores document from Python's JSON text, checked and written by the results schema's own
// writer: the document the report reads is the schema's, whoever assembled it.
std::string scores_json(const std::string& text) {
  return scores_document_json(parse_scores_document(text, "the scores document"));
}

}  // namespace

}  // namespace gyro::python

PYBIND11_MODULE(gyrobench, m) {
  using namespace gyro;
  using namespace gyro::python;
  m.doc() = R"(gyrobench: the cases of Roitenberg (1943) and Merkin (1963) as ODE problems with references,
every solver of gyrobench, and the rules that judge an integrator, from Python.

  gyrobench.list_cases(), gyrobench.list_solvers()  what there is
  gyrobench.Case(id, **parameters)                   a case: rhs, jacobian, x0, times, reference
  gyrobench.run(case, solver)                        one solve, as `gyrobench run --json`
  gyrobench.verify(case, solver)                     the rules and the claims, as `gyrobench verify --json`
  gyrobench.verify_solver(case, solve, name, ...)    your own integrator under the same rules

docs/python.md is the reference.)";
  m.attr("__version__") = GYRO_VERSION;  // the project's version (CMake's), as `gyrobench --version` prints it
  register_exceptions(m);
  bind_case(m);
  bind_solver(m);
  m.def(
      "list_cases",
      [] {
        py::list l;
        for (const auto& c : case_list()) l.append(to_python(case_listing(*c)));
        return l;
      },
      R"(The built-in cases, as `gyrobench list --json` gives them: dicts of id, title, paper, section,
equations, kind, reference and parameters (each: name, default, unit, help, domain, and max
for a bounded domain).)");
  m.def(
      "list_solvers",
      [] {
        py::list l;
        for (const auto& s : solver_list()) l.append(to_python(solver_listing(s)));
        return l;
      },
      R"(The solvers, as `gyrobench list --json` gives them: dicts of id, kind ('fixed-step',
'adaptive', 'exact'), order, order_kind, dense, needs_jacobian, needs_lti, stiff, family (its library), origin
('built-in'), description.)");
  m.def("run", &run_py, "case"_a, "solver"_a, "rtol"_a = py::none(), "atol"_a = py::none(), "dt"_a = py::none(),
        "complex_form"_a = false,
        R"(Solve a case with a solver, as `gyrobench run CASE --solver ID --json` does.

case: a Case or a built-in case id.  rtol (default 1e-10) and atol (default rtol x the case's
state scale) for an adaptive solver, dt (default 0.025 / the case's fastest rate) for a
fixed-step one.  complex_form: integrate the complex form (6.3)/(7.1) instead of (2.12).
Returns the results schema's run document as a dict: schema, case, solver, form, parameters,
options (the rtol, atol and dt it ran with), state_names, times (array), states (array, one row
per time), reference (array, or None), errors (final, l-inf, l2 and scd, absolute and relative,
with the scale they are relative to), counters.  ValueError for
bad input (a solver not applicable to the case, options out of range); RuntimeError when the
solve fails.  The GIL is released while it runs.)");
  m.def("verify", &verify_py, "case"_a = py::none(), "solver"_a = py::none(),
        R"(The rules and the claims, as `gyrobench verify --json` does: every built-in case (or `case`,
a Case at its parameters, or an id) with every solver (or `solver`, an id).  Returns the results
schema's verify document as a dict: schema, cases, solvers, checks (one row per case, solver and
rule, with its verdict and numbers), claims, and with every case the papers' equations
accounted for; without the cases' figures and the build environment the command line adds.
The GIL is released while it runs.)");
  m.def("run_solver", &run_solver_py, "case"_a, "solve"_a, "name"_a, "kind"_a = "adaptive", "order"_a = 0,
        "rtol"_a = py::none(), "atol"_a = py::none(), "dt"_a = py::none(), "method_class"_a = "multistep",
        R"(Run a Python integrator on a case as run() runs a built-in solver: the same options derived,
the same document (errors against the reference, counters).  solve, name, kind, order and
method_class as verify_solver's.  ValueError for bad input, RuntimeError when the solve fails.)");
  m.def("scores_json", &scores_json, "text"_a,
        R"(The results schema's scores document ("gyrobench.scores": environment, solvers, checks, work)
from JSON text, checked and written by gyrobench's own writer; ValueError naming what is wrong.
benchmarks/python/score_scipy.py writes the report's SciPy section with it.)");
  m.def("_cpp_seconds", &cpp_seconds, "case"_a, "solver"_a, "what"_a, "repetitions"_a, "rtol"_a = py::none(),
        "dt"_a = py::none(), "min_batch_seconds"_a = 0.02,
        "The median CPU time per call, {us, cv, repetitions}, of the C++ run ('run': what run() wraps) or solve "
        "('solve') over timed batches of at least min_batch_seconds, for the benchmarks.");
}
