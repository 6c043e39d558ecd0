// SUNDIALS ARKODE's ERK tables as battery integrators (arkode_erk.cpp): each table fixed-step
// and, where it has an embedding, adaptive; where ARKODE 6.4 reuses a stage it must not, also the
// form with that reuse turned off.
#pragma once

#include "march.hpp"

#include <string>
#include <vector>

namespace gyro::battery {

struct ErkEntry {
  Solver solver;
  bool defective = false;           // ARKODE's stage reuse lowers the table's order (predicted from the table)
  int order = 0, reused_order = 0;  // the table's, and what the reuse leaves of it
  std::string defect;               // what the reuse does to this table, empty where ARKODE does not reuse
};

std::vector<ErkEntry> arkode_erk_integrators();

}  // namespace gyro::battery
