#include "reference_solvers.hpp"

#include <stdexcept>

namespace gyro {

const std::string& reference_solver(ReferenceKind kind) {
  static const std::string exact = "expm", tight = "fehlberg78", smooth = "dopri5";
  const std::string& id = kind == ReferenceKind::exact ? exact : kind == ReferenceKind::tight ? tight : smooth;
  if (!find_solver(id)) throw std::logic_error("reference solver '" + id + "' is not registered");
  return id;
}

const std::vector<std::string>& invariant_panel() {
  static const std::vector<std::string> panel = {"dopri5", "cash_karp54", "fehlberg78", "bulirsch_stoer", "rk4"};
  return panel;
}

}  // namespace gyro
