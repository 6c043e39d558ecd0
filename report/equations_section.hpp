// The papers' numbered equations in the report: a section with their account by section of each
// paper, every problem listed, and equations.csv (one row an equation).
#pragma once

#include "gyrobench/report/report.hpp"

namespace gyro::report {

// Nothing when the results carry no equations (verify ran a part of the cases).
void add_equations_section(Report& out, const VerifyDocument& results);
// The systems the papers name, each with its cases (CaseRecord::system) and their claims.
void add_systems_section(Report& out, const VerifyDocument& results);
// The papers' cross-references, each with its use and verdict (results.cross_references).
void add_cross_references_section(Report& out, const VerifyDocument& results);

}  // namespace gyro::report
