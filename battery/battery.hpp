// The rules' battery: integrators whose verdicts are known before they are run — wrong ones
// that must fail the rule they break, honest ones that must pass — and the table of what the
// rules gave them.  A wrong verdict in the table is a defect of the rules.
#pragma once

#include "gyrobench/results/records.hpp"
#include "gyrobench/solvers/solvers.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gyro::battery {

std::vector<Solver> honest_fixed_step_solvers();
std::vector<Solver> honest_adaptive_solvers();
std::vector<Solver> wrong_solvers();
// A library's integrator with what the rules found on it, not yet known to be the library's or
// the rules' (empty for an honest one): a finding is recorded in the battery, judged by neither.
struct Listed {
  Solver solver;
  std::string finding;
};
// Boost.Odeint's stepper set, each wrapped as a user would (odeint_steppers.cpp).
std::vector<Listed> odeint_stepper_solvers();

// Registers every integrator of the battery (call before anything lists or solves).
void register_battery();
// Every integrator of the battery through verify's rules on the battery's cases and the case files
// given (a recorded voyage: honest integrators must pass there too; the defects' verdicts there
// are recorded), on `threads` threads: one row per integrator, case and judged check, with the
// verdict the rules must give.
// `more_cases`: built-in case ids judged the same way (an asymptotic one is skipped: it is judged
// by its claims only).
BatteryDocument run_battery(int threads, const std::vector<std::filesystem::path>& case_files = {},
                            const std::vector<std::string>& more_cases = {});

}  // namespace gyro::battery
