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

// The cases, each there for a reason:
//   r3-fixed-base  one smooth piece, outputs every 5 s, finer than the coarsest step (6.7 s);
//   r4-rolling     forced oscillation, the fastest rate of the five;
//   r6-schuler     nine restarts, states identically zero for long stretches (atol matters);
//   r7-worst-case  restarts and jumps, pieces of 293 s to 2263 s;
//   m2-kinematics  exact to rounding for every order-4 method: the rules' "not measurable" path.
inline const std::vector<std::string> kCases = {"r3-fixed-base", "r4-rolling", "r6-schuler", "r7-worst-case",
                                                "m2-kinematics"};
inline const std::vector<std::string> kOrderCases = {"r3-fixed-base", "r4-rolling", "r6-schuler", "r7-worst-case"};
// Where an adaptive pair's lost order shows in its accuracy at rtol 1e-10.
inline const std::vector<std::string> kAdaptiveFlawCases = kOrderCases;

// What a wrong integrator must show: `check` fails on each case of `on`, its detail naming
// `reason`; on the other cases its verdicts are recorded, not judged.
struct Flaw {
  std::string check;
  std::vector<std::string> on;
  std::string reason;
  // A library's defect whose size on each case is not known before it runs: the check must fail
  // on one case of `on` at least (each row's verdict recorded, none required alone).
  bool somewhere = false;
  // Whether the rules must catch it; a defect below what they resolve is recorded and counted as
  // missed (the calibration says so), not hidden.
  bool required = true;
};

// One integrator of the battery with the verdicts the rules must give it, held together: honest
// (every check passes), wrong (each of its flaws shows), or a finding (what the rules flag on an
// integrator not known to be at fault; its verdicts are recorded, judged by neither).
enum class Role { honest, wrong, finding };
struct Integrator {
  Solver solver;
  Role role = Role::honest;
  std::vector<Flaw> flaws;  // a wrong one's
  std::string finding;      // a finding's: what the rules found, and its cause
};

std::vector<Solver> honest_fixed_step_solvers();
std::vector<Solver> honest_adaptive_solvers();
// The battery's own wrong integrators, each with its flaws.
std::vector<Integrator> wrong_integrators();
// A library's integrator with what the rules found on it, not yet known to be the library's or
// the rules' (empty for an honest one): a finding is recorded in the battery, judged by neither.
struct Listed {
  Solver solver;
  std::string finding;
};
// Boost.Odeint's stepper set, each wrapped as a user would (odeint_steppers.cpp).
std::vector<Listed> odeint_stepper_solvers();

// Every integrator of the battery, in the table's order: the honest ones (the battery's own, the
// exact propagator, the libraries'), the wrong ones, the findings (by id).
std::vector<Integrator> battery_integrators();
// Registers every integrator of the battery in the catalogue, for gyrobench's commands run by
// gyro_battery (call before anything lists or solves).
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
