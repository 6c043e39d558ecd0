// Where case files register themselves: one function per file, called once by case_list().
#pragma once

#include "gyrobench/verification/case.hpp"

namespace gyro {

using CaseList = std::vector<std::unique_ptr<Case>>;

void register_roitenberg_exact_cases(CaseList& out);
void register_roitenberg_asymptotic_cases(CaseList& out);
void register_roitenberg_schuler_cases(CaseList& out);
void register_roitenberg_short_manoeuvre_cases(CaseList& out);
void register_roitenberg_nutation_cases(CaseList& out);
void register_roitenberg_ballistic_cases(CaseList& out);
void register_roitenberg_short_period_cases(CaseList& out);
void register_merkin_cases(CaseList& out);
void register_merkin_gyroframe_cases(CaseList& out);

}  // namespace gyro
