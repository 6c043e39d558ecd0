// The exact propagator's limit (gyrobench/solvers/expm_limit.hpp).
#include "gyrobench/solvers/expm_limit.hpp"

#include "closed_form_step.hpp"

#include <algorithm>
#include <array>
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
    const std::size_t reached = next;
    while (next < times.size() && times[next] <= s.t_end) {
      if (times[next] > t) add(times[next] - t);
      t = std::max(t, times[next]);
      ++next;
    }
    add(s.t_end - t);
    w.outputs_in.push_back(next - reached);
  }
  w.first_step.push_back(w.step_h.size());
  return w;
}

double run_expm_limit(const ExpmLimit& w, std::array<double, 4>* out) {
  double sink = 0;
  ClosedFormSegment cf;
  Eigen::Matrix4d Phi;
  ClosedFormGamma Gamma;
  ClosedFormPsi Psi;
  PhiCache cache;  // as the solve keeps one: the fast path's own cost
  using Z = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLtiGenerators, 1>;
  Eigen::Vector4d xa = Eigen::Vector4d::Constant(1e-3), xb;
  Z za, zb;
  std::size_t o = 0;
  auto store = [&](const Eigen::Vector4d& x) {
    for (int i = 0; i < 4; ++i) out[o][static_cast<std::size_t>(i)] = x[i];
    ++o;
  };
  for (std::size_t i = 0; i + 1 < w.first_step.size(); ++i) {
    const LtiSegment<4> s = w.lti->at(i);
    closed_form(s, cf);
    Phi.setIdentity();
    Gamma.setZero(4, cf.q);
    Psi.setIdentity(cf.q, cf.q);
    for (std::size_t k = w.first_step[i]; k < w.first_step[i + 1]; ++k) {
      closed_form_step(cf, w.step_h[k], Phi, Gamma, Psi, cache);
      sink += Phi(0, 0) + Gamma(0, 0);
    }
    // The segment's outputs, each one product by its last step (the output spacing, as a rule).
    za = Z::Ones(cf.q);
    const std::size_t n = w.outputs_in[i];
    if (cf.constant_inputs) {
      const Eigen::Vector4d c = Gamma * za;
      for (std::size_t k = 0; k < n; ++k) {
        xa = Phi * xa + c;
        store(xa);
      }
      continue;
    }
    // Two steps per turn, each writing the other pair of vectors: no copy of z per output.
    auto step = [&](const Eigen::Vector4d& x, const Z& z, Eigen::Vector4d& xn, Z& zn) {
      xn.noalias() = Phi * x;
      xn.noalias() += Gamma.lazyProduct(z);
      zn.noalias() = Psi.lazyProduct(z);
    };
    std::size_t k = 0;
    for (; k + 1 < n; k += 2) {
      step(xa, za, xb, zb);
      store(xb);
      step(xb, zb, xa, za);
      store(xa);
    }
    if (k < n) {
      step(xa, za, xb, zb);
      store(xb);
      xa = xb;
    }
  }
  return sink + xa[0];
}

}  // namespace gyro
