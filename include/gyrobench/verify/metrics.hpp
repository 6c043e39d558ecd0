// Error norms of a numerical trajectory against its reference on the output grid.
#pragma once

#include "gyrobench/results/records.hpp"
#include "gyrobench/verify/case.hpp"

#include <vector>

namespace gyro {

// ErrorMetrics is the results schema's (results/records.hpp).

// `scale` <= 0 means: take it from the reference.
ErrorMetrics error_metrics(const Trajectory& numeric, const Trajectory& reference, double scale = 0);

// Least-squares slope of log10(y) against log10(x).
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace gyro
