#include "gyrobench/verify/metrics.hpp"
#include "gyrobench/ode/error.hpp"

#include <cmath>
#include <stdexcept>

namespace gyro {

ErrorMetrics error_metrics(const Trajectory& num, const Trajectory& ref, double scale) {
  if (num.states.size() != ref.states.size() || num.states.empty())
    throw InternalError("error_metrics: trajectories differ in length or are empty");
  ErrorMetrics m;
  const std::size_t nc = ref.states.front().size();
  m.linf_by_component.assign(nc, 0.0);
  double ref_max = 0, sum2 = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < ref.states.size(); ++i) {
    double row_max = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      const double e = std::abs(num.states[i][c] - ref.states[i][c]);
      if (!std::isfinite(e)) throw InternalError("error_metrics: non-finite error");
      ref_max = std::max(ref_max, std::abs(ref.states[i][c]));
      m.linf_by_component[c] = std::max(m.linf_by_component[c], e);
      row_max = std::max(row_max, e);
      ++count;
    }
    m.linf_abs = std::max(m.linf_abs, row_max);
    if (i + 1 == ref.states.size()) m.final_abs = row_max;
  }
  // Scaled by the largest error, so that the squares cannot overflow (l2 <= linf always).
  if (m.linf_abs > 0)
    for (std::size_t i = 0; i < ref.states.size(); ++i)
      for (std::size_t c = 0; c < nc; ++c) {
        const double e = std::abs(num.states[i][c] - ref.states[i][c]) / m.linf_abs;
        sum2 += e * e;
      }
  m.l2_abs = m.linf_abs * std::sqrt(sum2 / static_cast<double>(count));
  m.scale = scale > 0 ? scale : ref_max;
  // A reference that is identically zero: relative errors are the absolute ones.
  const double sc = m.scale > 0 ? m.scale : 1.0;
  m.final_rel = m.final_abs / sc;
  m.linf_rel = m.linf_abs / sc;
  m.l2_rel = m.l2_abs / sc;
  m.scd = m.linf_rel > 0 ? std::min(16.0, -std::log10(m.linf_rel)) : 16.0;
  return m;
}

double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw InternalError("loglog_slope: need >= 2 points");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0)) throw InternalError("loglog_slope: values must be > 0");
    const double lx = std::log10(x[i]), ly = std::log10(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace gyro
