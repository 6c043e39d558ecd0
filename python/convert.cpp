#include "convert.hpp"
#include "py_solver.hpp"

#include "gyrobench/ode/error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

namespace gyro::python {

py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null:
      return py::none();
    case nlohmann::ordered_json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case nlohmann::ordered_json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case nlohmann::ordered_json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::ordered_json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case nlohmann::ordered_json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return l;
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    default:
      throw InternalError("a JSON value of no Python type (binary or discarded)");
  }
}

py::array_t<double> rows_array(const std::vector<std::vector<double>>& rows, std::size_t width) {
  const std::size_t w = rows.empty() ? width : rows.front().size();
  py::array_t<double> a({rows.size(), w});
  double* out = a.mutable_data();
  for (const auto& r : rows) {
    if (r.size() != w) throw InternalError("rows of unequal length");
    std::memcpy(out, r.data(), w * sizeof(double));
    out += w;
  }
  return a;
}

py::array_t<double> vector_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
  return a;
}

std::vector<double> float_vector(const py::handle& h, const std::string& what, long n) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  } catch (const py::error_already_set&) {
    a = {};
  }
  if (!a) throw InputError(what + ": expected a sequence of numbers");
  if (a.ndim() != 1)
    throw InputError(fmt::format("{}: expected a one-dimensional sequence, got {} dimensions", what, a.ndim()));
  if (n >= 0 && a.shape(0) != n) throw InputError(fmt::format("{}: expected {} numbers, got {}", what, n, a.shape(0)));
  std::vector<double> v(a.data(), a.data() + a.shape(0));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) throw InputError(fmt::format("{}: entry {} is not finite", what, i));
  return v;
}

std::string type_name(const py::handle& v) { return py::str(py::type::of(v).attr("__name__")).cast<std::string>(); }

namespace {

// A 0-d NumPy array or a NumPy scalar as Python's own value (item(): np.bool_ becomes a bool,
// np.int64 an int, np.float32 the float it holds exactly); anything else as it is.
py::object scalar_of(const py::handle& v) {
  if (py::isinstance<py::array>(v)) {
    const auto a = py::reinterpret_borrow<py::array>(v);
    if (a.ndim() != 0) return py::none();
    return a.attr("item")();
  }
  static const py::object generic = py::module_::import("numpy").attr("generic");
  if (py::isinstance(v, generic)) return v.attr("item")();
  return py::reinterpret_borrow<py::object>(v);
}

[[noreturn]] void not_a(const py::handle& v, const std::string& what, const char* expected) {
  const bool array = py::isinstance<py::array>(v);
  throw py::type_error(
      fmt::format("{}: expected {}, got {}{}", what, expected, type_name(v),
                  array ? fmt::format(" of shape {}", py::str(v.attr("shape")).cast<std::string>()) : std::string()));
}

std::string repr_of(const py::handle& v) {
  std::string r = py::repr(v).cast<std::string>();
  return r.size() > 60 ? r.substr(0, 57) + "..." : r;
}

}  // namespace

double real_arg(const py::handle& v, const std::string& what) {
  const py::object x = scalar_of(v);
  PyObject* o = x.ptr();
  if (x.is_none() || PyBool_Check(o) || PyUnicode_Check(o) || PyBytes_Check(o) ||
      !(PyFloat_Check(o) || PyIndex_Check(o) || PyNumber_Check(o)) || PyComplex_Check(o))
    not_a(v, what, "a real number");
  const double d = PyFloat_AsDouble(o);
  if (d == -1.0 && PyErr_Occurred()) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError);
    PyErr_Clear();
    if (overflow) throw InputError(fmt::format("{}: {} is outside double's range", what, repr_of(v)));
    not_a(v, what, "a real number");
  }
  return d;
}

std::optional<double> optional_real(const py::handle& v, const std::string& what) {
  if (v.is_none()) return std::nullopt;
  return real_arg(v, what);
}

long whole_arg(const py::handle& v, const std::string& what, long lo, long hi) {
  const py::object x = scalar_of(v);
  PyObject* o = x.ptr();
  if (x.is_none() || PyBool_Check(o) || !PyIndex_Check(o)) not_a(v, what, "a whole number (int)");
  int overflow = 0;
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(o));
  if (!index) throw py::error_already_set();
  const long long n = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow != 0 || n < lo || n > hi)
    throw InputError(fmt::format("{}: expected a whole number from {} to {}, got {}", what, lo, hi, repr_of(v)));
  return static_cast<long>(n);
}

std::string str_arg(const py::handle& v, const std::string& what) {
  if (!py::isinstance<py::str>(v)) not_a(v, what, "a str");
  return v.cast<std::string>();
}

namespace {

// Python's signal handlers, run where the work was interrupted; the error they set stays set
// while the work unwinds and is raised when the call returns.
void check_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw Interrupted{};
}

bool on_main_thread() {
  static const unsigned long main_ident =
      py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
  return PyThread_get_thread_ident() == main_ident;
}

}  // namespace

ReleasedGil::ReleasedGil()
    : check_(on_main_thread()
                 ? std::optional<ScopedInterruptCheck>(std::in_place, &check_signals, std::chrono::milliseconds(50))
                 : std::nullopt) {}

void register_exceptions(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const SolveContractError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const FailureError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const InternalError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("internal error: ") + e.what()).c_str());
    } catch (const Interrupted&) {
      if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
  (void)m;
}

}  // namespace gyro::python
