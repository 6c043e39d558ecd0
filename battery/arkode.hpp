// SUNDIALS ARKODE's Runge–Kutta tables as battery integrators: ERKStep's explicit ones
// (arkode_erk.cpp) and ARKStep's diagonally implicit ones (arkode_dirk.cpp), each table
// fixed-step and, where it has an embedding, adaptive; where ARKODE 6.4 reuses a stage it must
// not, also the form with that reuse turned off.
#pragma once

#include "march.hpp"

#include <string>
#include <vector>

namespace gyro::battery {

struct ArkodeEntry {
  Solver solver;
  bool defective = false;           // ARKODE's stage reuse lowers the table's order (predicted from the table)
  int order = 0, reused_order = 0;  // the table's, and what the reuse leaves of it
  std::string defect;               // what the reuse does to this table, empty where ARKODE does not reuse
  std::string finding;              // what the rules flag on an honest table, its cause (empty: none)
};

std::vector<ArkodeEntry> arkode_erk_integrators();
std::vector<ArkodeEntry> arkode_dirk_integrators();

}  // namespace gyro::battery
