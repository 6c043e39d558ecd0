#include "py_case.hpp"

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/problem_case.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <type_traits>

namespace gyro::python {

using namespace pybind11::literals;

namespace {

// f(problem) on the case's Problem<N>, whatever N: the ode layer's problem is what a case hands
// every solver, so it is what Python reads.
template <class F>
py::object with_problem(const PyCase& pc, F&& f) {
#define GYRO_PY_TRY(N) \
  if (const auto* p = dynamic_cast<const ProblemCaseRun<N>*>(pc.run.get())) return f(p->problem());
  GYRO_FOR_EACH_DIM(GYRO_PY_TRY)
#undef GYRO_PY_TRY
  throw InputError("case " + pc.id() + " does not expose its problem (its run is not a Problem<N>)");
}

double t0_of(const PyCase& pc) {
  return with_problem(pc, [](const auto& p) -> py::object { return py::float_(p.t0); }).cast<double>();
}

template <class P>
constexpr int dim_of() {
  return static_cast<int>(std::tuple_size_v<typename std::decay_t<P>::StateType>);
}

template <int N>
State<N> state_of(py::handle x, const std::string& what) {
  const std::vector<double> v = float_vector(x, what, N);
  State<N> s{};
  std::copy(v.begin(), v.end(), s.begin());
  return s;
}

double finite_time(double t, const std::string& what) {
  if (!std::isfinite(t)) throw InputError(what + ": t is not finite");
  return t;
}

// A read-only view of a vector the case owns: no copy, the case kept alive by the array.
py::array_t<double> view_of(const std::vector<double>& v, const py::object& owner) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()), v.data(), owner);
  a.attr("setflags")("write"_a = false);
  return a;
}

PyCase finish(PyCase pc) {
  pc.id_ = pc.c->info().id;
  const ReleasedGil unlocked;  // a case file's reference, a nonlinear case's: real work
  pc.run = pc.c->build(pc.values);
  return pc;
}

std::string repr(const PyCase& pc) {
  const auto& t = pc.run->times();
  return fmt::format("<gyrobench.Case {} ({}), {} states, {} output times to t = {:g} s{}>", pc.id(),
                     kind_name(pc.c->info().kind), pc.run->state_names().size(), t.size(), t.empty() ? 0.0 : t.back(),
                     pc.file.empty() ? "" : ", from " + pc.file);
}

py::array_t<double> reference_of(const PyCase& pc, const py::object& times) {
  if (!pc.run->has_reference()) throw InputError("case " + pc.id() + " has no reference");
  const std::vector<double> t = times.is_none() ? pc.run->times() : float_vector(times, "reference: times");
  const auto& own = pc.run->times();
  if (!std::is_sorted(t.begin(), t.end())) throw InputError("reference: times must be non-decreasing");
  if (!t.empty() && !own.empty() && (t.front() < t0_of(pc) || t.back() > own.back()))
    throw InputError(fmt::format("reference: times must lie within the case's interval [t0, {:g}] s", own.back()));
  std::vector<std::vector<double>> rows;
  {
    const ReleasedGil unlocked;
    rows = pc.run->reference_at(t);
  }
  return rows_array(rows, pc.run->state_names().size());
}

}  // namespace

ParamMap params_of(const py::kwargs& kw) {
  ParamMap m;
  for (const auto& [k, v] : kw) {
    const std::string name = py::str(k);
    m[name] = real_arg(v, "parameter " + name);
  }
  return m;
}

PyCase make_case(const std::string& id, const ParamMap& params) {
  const Case* c = find_case(id);
  if (!c) throw InputError("unknown case '" + one_line(id) + "' (gyrobench.list_cases() lists them)");
  PyCase pc;
  pc.c = c;
  pc.values = resolve_params(*c, params);
  return finish(std::move(pc));
}

PyCase case_from_file(const std::string& path, const ParamMap& params) {
  LoadedCase loaded = load_case_file(path);
  PyCase pc;
  pc.owned = std::move(loaded.c);
  pc.c = pc.owned.get();
  pc.file = path;
  pc.values = resolve_params(*pc.c, params);
  return finish(std::move(pc));
}

void bind_case(py::module_& m) {
  py::class_<PyCase>(m, "Case", R"(One case at given parameters: a model and claim of the papers, or a case file's.

Case(id, **parameters) takes a built-in case (gyrobench.list_cases() lists the ids and each
parameter's default, unit and domain); Case.from_file(path) a TOML case file (whose values are its keys: it has no parameters)
(docs/case-files.md).  ValueError, with the command line's one-line message, for an unknown id
or parameter, a value outside its domain, a case file that cannot be used.)")
      .def(py::init(
               [](const py::object& id, const py::kwargs& kw) { return make_case(str_arg(id, "id"), params_of(kw)); }),
           "id"_a, "Case(id, **parameters): the built-in case `id`, parameters by name (SI units; *_deg in degrees).")
      .def_static(
          "from_file",
          [](const std::filesystem::path& path, const py::kwargs& kw) {
            return case_from_file(path.string(), params_of(kw));
          },
          "path"_a,
          "Case.from_file(path): the case of a TOML case file (its values are its keys; it has no parameters); its "
          "reference is the exact propagator.")
      .def_property_readonly("id", &PyCase::id, "The case's id.")
      .def_property_readonly(
          "title", [](const PyCase& pc) { return pc.c->info().title; }, "The case's title, one line.")
      .def_property_readonly(
          "kind", [](const PyCase& pc) { return std::string(kind_name(pc.c->info().kind)); },
          "'exact', 'asymptotic' or 'invariant': asymptotic cases are judged by their claims only.")
      .def_property_readonly(
          "file", [](const PyCase& pc) { return pc.file; }, "The case file, or '' for a built-in case.")
      .def_property_readonly(
          "parameters", [](const PyCase& pc) { return pc.values; },
          "Every parameter as the case runs at it (defaults merged in), by name.")
      .def_property_readonly(
          "state_names", [](const PyCase& pc) { return pc.run->state_names(); },
          "The names of the state's components, in the order of x0, rhs and the states' columns.")
      .def_property_readonly("t0", &t0_of, "The start time, s.")
      .def_property_readonly(
          "t_end", [](const PyCase& pc) { return pc.run->times().empty() ? 0.0 : pc.run->times().back(); },
          "The last output time, s.")
      .def_property_readonly(
          "x0",
          [](const PyCase& pc) {
            return with_problem(pc, [](const auto& p) -> py::object {
              return vector_array(std::vector<double>(p.x0.begin(), p.x0.end()));
            });
          },
          "The initial state (a new array).")
      .def_property_readonly(
          "times", [](const py::object& self) { return view_of(self.cast<const PyCase&>().run->times(), self); },
          "The output times, s: a read-only view of the case's own (no copy).")
      .def_property_readonly(
          "segments",
          [](const PyCase& pc) {
            std::vector<double> s = pc.run->restarts();
            const double t0 = t0_of(pc);
            s.insert(s.begin(), t0);
            if (!pc.run->times().empty() && pc.run->times().back() > t0) s.push_back(pc.run->times().back());
            return vector_array(s);
          },
          R"(The time line's break points: t0, every instant where the right-hand side has a corner or the
state jumps, and t_end.  Between two consecutive ones the right-hand side is smooth; a solver
restarts at each, as verify_solver does for a Python solver.)")
      .def_property_readonly(
          "has_reference", [](const PyCase& pc) { return pc.run->has_reference(); },
          "Whether the case has a reference (reference() raises ValueError where it has none).")
      .def_property_readonly(
          "fastest_rate", [](const PyCase& pc) { return pc.run->fastest_rate(); },
          "An upper bound on the problem's rates, 1/s (it sets the fixed-step ladder).")
      .def(
          "rhs",
          [](const PyCase& pc, const py::handle& t_arg, const py::handle& x) {
            const double t = real_arg(t_arg, "rhs: t");
            return with_problem(pc, [&](const auto& p) -> py::object {
              constexpr int N = dim_of<decltype(p)>();
              const State<N> s = state_of<N>(x, "rhs: x");
              State<N> dx{};
              p.rhs(s, dx, finite_time(t, "rhs"));
              return vector_array(std::vector<double>(dx.begin(), dx.end()));
            });
          },
          "t"_a, "x"_a, R"(dx/dt at (t, x), SciPy's fun(t, y) order.  At a break point, the segment that holds t.)")
      .def(
          "jacobian",
          [](const PyCase& pc, const py::handle& t_arg, const py::handle& x) {
            const double t = real_arg(t_arg, "jacobian: t");
            return with_problem(pc, [&](const auto& p) -> py::object {
              constexpr int N = dim_of<decltype(p)>();
              if (!p.jacobian) throw InputError("case " + pc.id() + " gives no Jacobian");
              const State<N> s = state_of<N>(x, "jacobian: x");
              Jacobian<N> J;
              State<N> dfdt{};
              p.jacobian(s, J, finite_time(t, "jacobian"), dfdt);
              py::array_t<double> a({N, N});
              auto w = a.mutable_unchecked<2>();
              for (int i = 0; i < N; ++i)
                for (int j = 0; j < N; ++j) w(i, j) = J(i, j);
              return a;
            });
          },
          "t"_a, "x"_a, "df/dx at (t, x) as an N x N array; ValueError when the case gives none.")
      .def(
          "not_applicable_reason",
          [](const PyCase& pc, const py::handle& solver) {
            const std::string id = str_arg(solver, "solver");
            const Solver* s = find_solver(id);
            if (!s) throw InputError("unknown solver '" + one_line(id) + "' (gyrobench.list_solvers() lists them)");
            return pc.run->not_applicable_reason(*s);
          },
          "solver"_a,
          "Why `solver` cannot treat this case (it needs a form or a Jacobian the case lacks), decided before any "
          "work; '' when it can, or when only a solve can tell.")
      .def("reference", &reference_of, "times"_a = py::none(),
           R"(The reference (the closed form, or the exact propagator for a case file) at `times`
(default: the case's output times), non-decreasing within [t0, t_end]: an array of
len(times) rows, one column per state.)")
      .def("__repr__", &repr);
}

}  // namespace gyro::python
