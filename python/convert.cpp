#include "convert.hpp"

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

void register_exceptions(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const FailureError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const InternalError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("internal error: ") + e.what()).c_str());
    }
  });
  (void)m;
}

}  // namespace gyro::python
