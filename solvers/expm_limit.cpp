// The exact propagator's limit (gyrobench/solvers/expm_limit.hpp).
#include "gyrobench/solvers/expm_limit.hpp"

#include "closed_form_step.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gyro {

ExpmLimit expm_limit(const Problem<4>& p) {
  if (!p.lti) throw std::logic_error("expm limit: the problem has no piecewise-LTI form");
  ExpmLimit w;
  w.lti = &*p.lti;
  w.outputs = p.times.size();
  const std::vector<double>& times = p.times;
  std::size_t next = 0;  // the first output not yet reached
  ClosedFormSegment cf;
  for (std::size_t i = 0; i < p.lti->size(); ++i) {
    const LtiSegment<4> s = p.lti->at(i);
    if (!closed_form(s, cf)) throw std::logic_error("expm limit: a segment is not two complex equations");
    w.first_step.push_back(w.step_h.size());
    const std::size_t first = w.step_h.size();
    auto add = [&](double h) {
      if (h <= 0) return;
      for (std::size_t k = first; k < w.step_h.size(); ++k)
        if (std::abs(w.step_h[k] - h) <= 1e-12 * std::max(h, 1.0)) return;
      w.step_h.push_back(h);
    };
    double t = std::max(s.t_begin, p.t0);
    while (next < times.size() && times[next] <= s.t_end) {
      if (times[next] > t) add(times[next] - t);
      t = std::max(t, times[next]);
      ++next;
    }
    add(s.t_end - t);
  }
  w.first_step.push_back(w.step_h.size());
  return w;
}

LimitSteps run_limit_steps(const ExpmLimit& w) {
  double sink = 0;
  ClosedFormSegment cf;
  Eigen::Matrix4d Phi;
  ClosedFormGamma Gamma;
  ClosedFormPsi Psi;
  PhiCache cache;  // as the solve keeps one: the fast path's own cost
  for (std::size_t i = 0; i + 1 < w.first_step.size(); ++i) {
    const LtiSegment<4> s = w.lti->at(i);
    closed_form(s, cf);
    for (std::size_t k = w.first_step[i]; k < w.first_step[i + 1]; ++k) {
      closed_form_step(cf, w.step_h[k], Phi, Gamma, Psi, cache);
      sink += Phi(0, 0) + Gamma(0, 0);
    }
  }
  return {sink, Phi, Gamma.col(0)};
}

}  // namespace gyro
