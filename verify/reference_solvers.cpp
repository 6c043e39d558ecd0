#include "gyrobench/verify/reference_solvers.hpp"

#include <stdexcept>

namespace gyro {

const std::string& reference_solver(ReferenceKind kind) {
  static const std::string exact = "expm", tight = "fehlberg78", extrapolation = "bulirsch_stoer", smooth = "dopri5",
                           stiff = "rosenbrock4";
  const std::string& id = kind == ReferenceKind::exact           ? exact
                          : kind == ReferenceKind::tight         ? tight
                          : kind == ReferenceKind::extrapolation ? extrapolation
                          : kind == ReferenceKind::stiff         ? stiff
                                                                 : smooth;
  if (!find_solver(id)) throw std::logic_error("reference solver '" + id + "' is not registered");
  return id;
}

const std::vector<std::string>& invariant_panel() {
  static const std::vector<std::string> panel = {"dopri5", "cash_karp54", "fehlberg78", "bulirsch_stoer", "rk4"};
  return panel;
}

const std::vector<std::string>& adaptive_panel() {
  static const std::vector<std::string> panel = [] {
    std::vector<std::string> p;
    for (const char* id :
         {"dopri5", "cash_karp54", "fehlberg78", "bulirsch_stoer", "rosenbrock4", "cvode_adams", "cvode_bdf"})
      if (find_solver(id)) p.push_back(id);
    return p;
  }();
  return panel;
}

}  // namespace gyro
