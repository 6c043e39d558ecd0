// Error norms of a numerical trajectory against its reference on the output grid.
#pragma once

#include "gyrobench/verification/case.hpp"

#include <vector>

namespace gyro {

struct ErrorMetrics {
  double scale = 0;      // max |reference| over grid and components (relative errors use it)
  double final_abs = 0;  // max over components at the last output time
  double linf_abs = 0;   // max over grid and components
  double l2_abs = 0;     // RMS over grid and components
  double final_rel = 0, linf_rel = 0, l2_rel = 0;  // the above over `scale`
  double scd = 0;        // significant correct digits: −log10(linf_rel), capped at 16
  std::vector<double> linf_by_component;  // absolute
};

// `scale` <= 0 means: take it from the reference.
ErrorMetrics error_metrics(const Trajectory& numeric, const Trajectory& reference, double scale = 0);

// Least-squares slope of log10(y) against log10(x).
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace gyro
