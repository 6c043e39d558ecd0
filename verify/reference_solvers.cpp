#include "gyrobench/verify/reference_solvers.hpp"

#include <stdexcept>
#include <string_view>

namespace gyro {

namespace {

const Solver& required(std::string_view id) {
  const Solver* s = find_builtin(id);
  if (!s) throw std::logic_error("reference solver '" + std::string(id) + "' is not built in");
  return *s;
}

}  // namespace

const Solver& reference_solver(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::exact:
      return required("expm");
    case ReferenceKind::tight:
      return required("fehlberg78");
    case ReferenceKind::extrapolation:
      return required("bulirsch_stoer");
    case ReferenceKind::stiff:
      return required("rosenbrock4");
    case ReferenceKind::smooth:
      break;
  }
  return required("dopri5");
}

const std::vector<const Solver*>& invariant_panel() {
  static const std::vector<const Solver*> panel = {&required("dopri5"), &required("cash_karp54"),
                                                   &required("fehlberg78"), &required("bulirsch_stoer"),
                                                   &required("rk4")};
  return panel;
}

const std::vector<const Solver*>& adaptive_panel() {
  static const std::vector<const Solver*> panel = [] {
    std::vector<const Solver*> p;
    for (const char* id :
         {"dopri5", "cash_karp54", "fehlberg78", "bulirsch_stoer", "rosenbrock4", "cvode_adams", "cvode_bdf"})
      if (const Solver* s = find_builtin(id)) p.push_back(s);
    return p;
  }();
  return panel;
}

}  // namespace gyro
