// Between gyrobench's values and Python's: the results schema's JSON as dicts and lists, states
// as NumPy arrays, gyrobench's errors as Python's exceptions.
#pragma once

#include "gyrobench/ode/interrupt.hpp"
#include "gyrobench/ode/problem.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include <optional>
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

// Python's numbers as gyrobench's, named in every refusal by `what` (the keyword argument, the
// parameter): Python's float and int, NumPy's scalars of either and 0-d arrays of them (anything
// with __float__ or __index__ that is not a bool, a str or an array of more dimensions).
// TypeError for what is not a number, ValueError for a value out of range.
double real_arg(const py::handle& v, const std::string& what);
std::optional<double> optional_real(const py::handle& v, const std::string& what);  // None: nullopt
// A whole number in [lo, hi]: ints and NumPy's integers (__index__); a float, even 3.0, is not one.
long whole_arg(const py::handle& v, const std::string& what, long lo, long hi);
// A str, else TypeError naming `what`.
std::string str_arg(const py::handle& v, const std::string& what);
// The Python type's name of `v`, for messages ("int64", "list").
std::string type_name(const py::handle& v);

// The GIL released while C++ works, and Ctrl-C heard meanwhile: on Python's main thread (the
// only one its signal handlers run on) the work's interruption points take the GIL every
// 50 ms to run the handlers, and a handler's exception (KeyboardInterrupt) stops the work and is
// raised by the call.  Declare it where py::gil_scoped_release would be.
class ReleasedGil {
 public:
  ReleasedGil();
  ReleasedGil(const ReleasedGil&) = delete;
  ReleasedGil& operator=(const ReleasedGil&) = delete;

 private:
  std::optional<ScopedInterruptCheck> check_;
  py::gil_scoped_release unlocked_;
};

// InputError -> ValueError, FailureError and InternalError -> RuntimeError, each with the
// command line's one-line message; Interrupted -> the exception a signal handler raised.
void register_exceptions(py::module_& m);

}  // namespace gyro::python
