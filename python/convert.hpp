// Between gyrobench's values and Python's: the results schema's JSON as dicts and lists, states
// as NumPy arrays, gyrobench's errors as Python's exceptions.
#pragma once

#include "gyrobench/ode/problem.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace gyro::python {

namespace py = pybind11;

// A JSON value as Python's: objects as dicts in their order, arrays as lists.
py::object to_python(const nlohmann::ordered_json& j);

// Rows of equal length as a 2-D float64 array (rows x width); width when there are no rows.
py::array_t<double> rows_array(const std::vector<std::vector<double>>& rows, std::size_t width);
py::array_t<double> vector_array(const std::vector<double>& v);

// A sequence of floats from Python (any array-like NumPy converts): ValueError naming `what`
// unless it is one-dimensional of length `n` (n < 0: any length) with finite entries.
std::vector<double> float_vector(const py::handle& h, const std::string& what, long n = -1);

// InputError -> ValueError, FailureError and InternalError -> RuntimeError, each with the
// command line's one-line message.
void register_exceptions(py::module_& m);

}  // namespace gyro::python
