// The benchmarks' work against time in the report: the wp/ rows of a BenchDocument turned into
// error-against-time figures, a time-to-accuracy table per case, the CVODE comparison on the LTI
// cases, work_time.csv, time_to_accuracy.csv and benchmarks.json (the rows in the schema).
#pragma once

#include "gyrobench/report/report.hpp"

#include <set>
#include <string>
#include <vector>

namespace gyro::report {

// The target errors of the time-to-accuracy tables (the benchmarks' and the scores').
inline constexpr double kAccuracyTargets[] = {1e-6, 1e-10};

// The cheapest rung (least median CPU time) among `rows` reaching `target`, or nullptr.
const BenchRow* cheapest(const std::vector<const BenchRow*>& rows, double target);

// `lti_cases`: the cases the exact propagator solves (for the CVODE comparison); `exact` and
// `cvode`: the solvers of those kinds, from the results' solver records.
void add_bench_section(Report& out, const BenchDocument& b, const std::vector<std::string>& lti_cases,
                       const std::set<std::string>& exact, const std::set<std::string>& cvode);

}  // namespace gyro::report
