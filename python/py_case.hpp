// gyrobench.Case: one case at resolved parameters (a built-in case by id, or a case file's), its
// problem read through the ode layer's Problem<N>, its reference, and its solve.
#pragma once

#include "convert.hpp"

#include "gyrobench/verify/case.hpp"

#include <memory>
#include <optional>
#include <string>

namespace gyro::python {

struct PyCase {
  std::shared_ptr<const Case> owned;  // a case file's case (a built-in one lives in the registry)
  const Case* c = nullptr;
  ParamMap values;  // every parameter, defaults merged in
  std::shared_ptr<const CaseRun> run;
  std::string file;  // the case file, or empty

  const std::string& id() const { return id_; }
  std::string id_;
};

// A Case from an id and parameters (ValueError for an unknown id or parameter).
PyCase make_case(const std::string& id, const ParamMap& params);
PyCase case_from_file(const std::string& path, const ParamMap& params);

// A Case argument of a function: the caller's own Case (read in place, not copied), or the
// built-in case of that id at its defaults.
struct CaseArg {
  std::optional<PyCase> built;
  const PyCase* p = nullptr;
  explicit CaseArg(const py::object& c) {
    if (py::isinstance<py::str>(c)) {
      built = make_case(c.cast<std::string>(), {});
      p = &*built;
    } else if (py::isinstance<PyCase>(c)) {
      p = &c.cast<const PyCase&>();
    } else {
      throw py::type_error("case: expected a gyrobench.Case or a case id (str), got " + type_name(c));
    }
  }
  const PyCase& operator*() const { return *p; }
};

// Parameters from Python keyword arguments: every value a real number.
ParamMap params_of(const py::kwargs& kw);

void bind_case(py::module_& m);

}  // namespace gyro::python
