// Roitenberg (1943), the four-gyro vertical: the case families, each appending its cases to a
// list (cases/roitenberg/).  The registry (gyrobench/cases/registry.hpp) calls them in its order.
#pragma once

#include "gyrobench/verify/case.hpp"

namespace gyro {

void register_roitenberg_exact_cases(CaseList& out);             // §3-§5 closed forms (exact.cpp)
void register_roitenberg_ballistic_cases(CaseList& out);         // §7-§8 (ballistic.cpp)
void register_roitenberg_short_period_cases(CaseList& out);      // §9 (short_period.cpp)
void register_roitenberg_nutation_cases(CaseList& out);          // (2.11) against (2.12) (nutation.cpp)
void register_roitenberg_short_manoeuvre_cases(CaseList& out);   // §5a short acceleration (short_manoeuvres.cpp)
void register_roitenberg_fast_circulation_cases(CaseList& out);  // §5b fast circulation (fast_circulation.cpp)
void register_roitenberg_asymptotic_cases(CaseList& out);        // §4 fast rolling (asymptotic.cpp)
void register_roitenberg_schuler_cases(CaseList& out);           // §6 (schuler.cpp)
void register_roitenberg_one_gyro_cases(CaseList& out);          // Bulgakov's one-gyro pendulum (one_gyro.cpp)

// The systems Roitenberg's cases are of (CaseInfo::system).
inline constexpr const char* kSystemPrecession =
    "the four-gyro vertical: its precession equations (2.12), (6.3), (7.7)";
inline constexpr const char* kSystemFull =
    "the four-gyro vertical: its full equations (2.11) with nutation, derived from (2.1)-(2.10) and set against a "
    "multibody model";
inline constexpr const char* kSystemOneGyro =
    "Bulgakov's one-gyro gyropendulum, the paper's comparison (its equations derived here)";

}  // namespace gyro
