#include "py_solver.hpp"

#include "gyrobench/results/json.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/solvers/timeline.hpp"
#include "gyrobench/verify/verify.hpp"

#include <fmt/format.h>

#include <limits>
#include <memory>

namespace gyro::python {

using namespace pybind11::literals;

namespace {

// The piece's right-hand side as a Python function; it refuses calls once the piece is done (a
// solver that kept it would read a piece that no longer exists).
template <int N>
struct PieceRhs {
  PieceFunctions<N> f;
  long evals = 0;
  bool live = true;
};

template <int N>
py::cpp_function rhs_function(std::shared_ptr<PieceRhs<N>> piece) {
  return py::cpp_function(
      [piece](double t, const py::handle& y) {
        if (!piece->live) throw FailureError("rhs called after its piece was solved");
        const std::vector<double> v = float_vector(y, "rhs: x", N);
        State<N> x{}, dx{};
        std::copy(v.begin(), v.end(), x.begin());
        piece->f.rhs(x, dx, t);
        ++piece->evals;
        return vector_array(std::vector<double>(dx.begin(), dx.end()));
      },
      "t"_a, "x"_a);
}

// The counters a solve returned: steps_accepted (required: the rules judge the error against the
// work), steps_rejected and jacobian_evals (optional), whole numbers >= 0; rhs_evals is
// gyrobench's own count.  Counters without the steps are the caller's slip, not a numerical
// failure: ValueError (SolveContractError) naming what to return, not a verdict.
void read_counters(const py::handle& h, const std::string& id, Counters& c) {
  if (h.is_none() || (py::isinstance<py::dict>(h) && !h.cast<py::dict>().contains("steps_accepted")))
    throw SolveContractError(
        id +
        ": solve's counters need 'steps_accepted', the steps it took ({'steps_accepted': n}; "
        "'steps_rejected' and 'jacobian_evals' where it has them; rhs_evals is counted by gyrobench)");
  if (!py::isinstance<py::dict>(h)) throw SolveFailure(id + ": solve's counters must be a dict");
  for (const auto& [k, v] : h.cast<py::dict>()) {
    const std::string name = py::str(k);
    if (name == "rhs_evals") continue;  // counted by gyrobench, whatever the solver says
    long* slot = name == "steps_accepted"   ? &c.steps_accepted
                 : name == "steps_rejected" ? &c.steps_rejected
                 : name == "jacobian_evals" ? &c.jacobian_evals
                                            : nullptr;
    if (!slot)
      throw SolveFailure(id + ": unknown counter '" + one_line(name) +
                         "' (steps_accepted, steps_rejected, jacobian_evals; rhs_evals is counted by gyrobench)");
    // Any whole number Python or NumPy makes (a step count summed by NumPy is an int64).
    try {
      *slot += whole_arg(v, id + ": counter " + name, 0, std::numeric_limits<long>::max() / 2);
    } catch (const py::type_error& e) {
      throw SolveFailure(e.what());
    } catch (const InputError& e) {
      throw SolveFailure(e.what());
    }
  }
}

template <int N>
void python_piece(const std::string& id, const py::object& solve, const SolverOptions& opt, const PieceFunctions<N>& f,
                  State<N>& x, double a, double b, const double* ot, std::size_t n_out, State<N>* ox, Counters& c) {
  auto piece = std::make_shared<PieceRhs<N>>(PieceRhs<N>{f});
  py::array_t<double> t_eval(static_cast<py::ssize_t>(n_out + 1));
  std::copy(ot, ot + n_out, t_eval.mutable_data());
  t_eval.mutable_data()[n_out] = b;
  py::object out;
  try {
    out = solve(rhs_function<N>(piece), py::make_tuple(a, b), vector_array(std::vector<double>(x.begin(), x.end())),
                t_eval, "rtol"_a = opt.rtol, "atol"_a = opt.atol, "dt"_a = opt.dt);
  } catch (py::error_already_set& e) {
    piece->live = false;
    if (e.matches(PyExc_KeyboardInterrupt) || e.matches(PyExc_SystemExit)) throw;
    throw SolveFailure(fmt::format("{}: solve raised {}", id, one_line(e.what())));
  }
  piece->live = false;
  c.rhs_evals += piece->evals;
  if (!py::isinstance<py::tuple>(out) || py::len(out) != 2)
    throw SolveFailure(id + ": solve must return (states, counters)");
  const auto states = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(out[py::int_(0)]);
  if (!states || states.ndim() != 2 || states.shape(0) != static_cast<py::ssize_t>(n_out + 1) || states.shape(1) != N)
    throw SolveFailure(fmt::format(
        "{}: solve returned states of shape {}; expected (len(t_eval), N) = ({}, {}) (SciPy's sol.y is the transpose)",
        id,
        states ? py::str(py::object(out[py::int_(0)]).attr("shape")).cast<std::string>()
               : std::string("(not an array)"),
        n_out + 1, N));
  const double* s = states.data();
  for (std::size_t k = 0; k < n_out; ++k) std::copy(s + k * N, s + (k + 1) * N, ox[k].begin());
  std::copy(s + n_out * N, s + (n_out + 1) * N, x.begin());
  read_counters(out[py::int_(1)], id, c);
}

template <int N>
SolveResult<N> solve_python(const std::string& id, const py::object& solve, const Problem<N>& p,
                            const SolverOptions& opt) {
  SolveResult<N> res;
  py::gil_scoped_acquire gil;
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) { python_piece<N>(id, solve, opt, f, x, a, b, ot, n_out, ox, res.counters); },
      &res.counters);
  return res;
}

SolverInfo python_info(const std::string& name, const std::string& kind, long order, const std::string& method_class,
                       const std::string& who) {
  SolverInfo s;
  if (!is_solver_id(name)) throw InputError(who + ": name '" + one_line(name) + "' is not [a-z0-9_]+");
  s.id = name;
  if (kind == "adaptive") {
    s.kind = SolverKind::adaptive;
  } else if (kind == "fixed_step" || kind == "fixed-step") {
    s.kind = SolverKind::fixed_step;
  } else {
    throw InputError(who + ": kind must be 'adaptive' or 'fixed_step', got '" + one_line(kind) + "'");
  }
  if (order < 0 || (s.kind == SolverKind::fixed_step && order < 1))
    throw InputError(fmt::format("{}: order must be {}, got {}", who,
                                 s.kind == SolverKind::fixed_step ? ">= 1 for a fixed-step solver" : ">= 0", order));
  if (method_class == "one_step")
    s.method_class = MethodClass::one_step;
  else if (method_class != "multistep")
    throw InputError(who + ": method_class must be 'multistep' or 'one_step', got '" + one_line(method_class) + "'");
  s.order = static_cast<int>(order);
  // An adaptive method's order is not judged (its tolerance slope is); 0 says none was declared.
  s.order_kind = order > 0 ? OrderKind::fixed : OrderKind::variable;
  s.family = "Python";
  s.origin = SolverOrigin::user;
  s.description = "a Python integrator (gyrobench.verify_solver)";
  return s;
}

py::list verify_python(const PyCase& pc, const py::object& solve, const py::handle& name, const py::handle& kind,
                       const py::handle& order, const py::handle& method_class) {
  if (pc.c->info().kind == CaseKind::asymptotic)
    throw InputError("verify_solver: case " + pc.id() +
                     " is asymptotic: it is judged by its claims only (its reference is the approximation)");
  const PythonSolver python(solve, name, kind, order, "verify_solver", method_class);
  std::vector<VerifyRow> rows;
  {
    const ReleasedGil unlocked;
    rows = verify_solver(pc.id(), *pc.run, python.solver());
  }
  py::list out;
  for (const VerifyRow& r : rows) {
    nlohmann::ordered_json j;
    to_json(j, r);
    out.append(to_python(j));
  }
  return out;
}

}  // namespace

PythonSolver::PythonSolver(const py::object& solve, const py::handle& name_arg, const py::handle& kind,
                           const py::handle& order, const char* who, const py::handle& method_class)
    : solve_(solve) {
  const std::string w(who);
  const std::string name = str_arg(name_arg, w + ": name");
  if (!PyCallable_Check(solve.ptr())) throw py::type_error(w + ": solve: expected a callable, got " + type_name(solve));
  const std::string cls = method_class.is_none() ? "multistep" : str_arg(method_class, w + ": method_class");
  SolverInfo info = python_info(name, str_arg(kind, w + ": kind"), whole_arg(order, w + ": order", 0, 100), cls, w);
  if (find_builtin(name))
    throw InputError(w + ": '" + one_line(name) + "' is a built-in solver's name (choose another)");
  const py::object* fn = &solve_;
  const std::string id = info.id;
  solver_ = make_solver(std::move(info),
                        [fn, id](const auto& p, const SolverOptions& o) { return solve_python(id, *fn, p, o); });
}

void bind_solver(py::module_& m) {
  m.def(
      "verify_solver",
      [](const py::object& c, const py::object& solve, const py::object& name, const py::object& kind,
         const py::object& order,
         const py::object& method_class) { return verify_python(*CaseArg(c), solve, name, kind, order, method_class); },
      "case"_a, "solve"_a, "name"_a, "kind"_a = "adaptive", "order"_a = 0, "method_class"_a = "multistep",
      R"(Judge a Python integrator on a case by the rules every built-in solver is judged by.

solve(rhs, t_span, x0, t_eval, rtol=..., atol=..., dt=...) -> (states, counters) integrates
rhs(t, x) (SciPy's fun(t, y)) from x0 at t_span[0] to t_span[1] and returns the states at
t_eval (len(t_eval) x N; t_eval ends at t_span[1]) and a dict of counters: steps_accepted (the
steps taken, required: the rules judge the error against the work; ValueError without it) and,
where it has them, steps_rejected and jacobian_evals.  gyrobench calls it once per smooth piece
of the case's time line (Case.segments), applies the jumps between pieces, and counts the rhs
evaluations itself.  An exception raised by solve, or states that are not finite, is a failed
solve, judged so.

case: a Case or a built-in case id.  name: [a-z0-9_]+, not a built-in solver's: the rows' solver
(nothing is registered: two calls may use one name, each its own function).  kind: 'adaptive' (judged on accuracy at rtol 1e-10 and
the slope of its error over rtol 1e-4 ... 1e-12) or 'fixed_step' (its observed order on a step
ladder against `order`, >= 1, and its accuracy); an adaptive solver's order, 0 when not
given, is only reported.  method_class: how an adaptive solver's error builds up, which sets its
accuracy bound (docs/verification-rules.md): 'multistep' (the default, the wider bound: each step
may leave its whole tolerance) or 'one_step' (a pair that carries its higher-order solution, like
RK45 and DOP853: a step leaves about h x rate of it).  Returns the rows `gyrobench verify` prints, as
dicts of the results schema (case, solver, check, verdict, measured, bound, detail, ladder ...).
ValueError for an asymptotic case (judged by its claims only), a bad name, kind, order or
method_class.)");
}

}  // namespace gyro::python
