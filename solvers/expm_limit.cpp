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
  // The solve stops at the last output: no step past it, no segment after it built.
  const double t_last = times.empty() ? p.t0 : times.back();
  ClosedFormSegment cf;
  for (std::size_t i = 0; i < p.lti->size(); ++i) {
    const LtiSegment<4> s = p.lti->at(i);
    if (!closed_form(s, cf)) throw std::logic_error("expm limit: a segment is not two complex equations");
    w.first_step.push_back(w.step_h.size());
    const std::size_t first = w.step_h.size();
    std::size_t steps = 0;
    auto take = [&](double h) {
      if (h <= 0) return;
      ++steps;
      for (std::size_t k = first; k < w.step_h.size(); ++k)
        if (std::abs(w.step_h[k] - h) <= 1e-12 * std::max(h, 1.0)) return;
      w.step_h.push_back(h);
    };
    double t = std::max(s.t_begin, p.t0);
    const std::size_t reached = next;
    while (next < times.size() && times[next] <= s.t_end) {
      if (times[next] > t) take(times[next] - t);
      t = std::max(t, times[next]);
      ++next;
    }
    take(std::min(s.t_end, t_last) - t);
    w.outputs_in.push_back(next - reached);
    w.steps_in.push_back(steps);
    if (s.t_end >= t_last) break;
  }
  w.first_step.push_back(w.step_h.size());
  return w;
}

namespace {

using Z = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLtiGenerators, 1>;
using Out = std::array<double, 4>;

void put(Out& to, const Eigen::Vector4d& x) {
  for (int r = 0; r < 4; ++r) to[static_cast<std::size_t>(r)] = x[r];
}

// n steps x <- P x + c, the first `stored` states written to dst.  P and c are the caller's local
// copies: the stores cannot alias them (a matrix whose address was taken would be reloaded from
// memory at every step), as the solve's run of equal steps keeps its own.
void constant_steps(const Eigen::Matrix4d& P, const Eigen::Vector4d& c, Eigen::Vector4d& x, std::size_t n,
                    std::size_t stored, Out* dst) {
  Eigen::Vector4d y = x;
  std::size_t k = 0;
  for (; k < stored; ++k) {
    y = P * y + c;
    put(dst[k], y);
  }
  for (; k < n; ++k) y = P * y + c;
  x = y;
}

// n steps x <- P x + G z, z <- S z, the first `stored` states written to dst; two steps per turn,
// each writing the other pair of vectors (no copy of z per step), as the solve takes them.
void generator_steps(const Eigen::Matrix4d& P, const ClosedFormGamma& G, const ClosedFormPsi& S, Eigen::Vector4d& x,
                     Z& z, std::size_t n, std::size_t stored, Out* dst) {
  Eigen::Vector4d xa = x, xb;
  Z za = z, zb;
  auto step = [&P, &G, &S](const Eigen::Vector4d& xi, const Z& zi, Eigen::Vector4d& xn, Z& zn) {
    xn.noalias() = P * xi;
    xn.noalias() += G.lazyProduct(zi);
    zn.noalias() = S.lazyProduct(zi);
  };
  auto run = [&](std::size_t count, Out* d) {
    std::size_t m = 0;
    for (; m + 1 < count; m += 2) {
      step(xa, za, xb, zb);
      if (d) put(d[m], xb);
      step(xb, zb, xa, za);
      if (d) put(d[m + 1], xa);
    }
    if (m < count) {
      step(xa, za, xb, zb);
      if (d) put(d[m], xb);
      xa = xb;
      za = zb;
    }
  };
  run(stored, dst);
  run(n - stored, nullptr);
  x = xa;
  z = za;
}

}  // namespace

double run_expm_limit(const ExpmLimit& w, Out* out) {
  double sink = 0;
  ClosedFormSegment cf;
  Eigen::Matrix4d Phi;
  ClosedFormGamma Gamma;
  ClosedFormPsi Psi;
  PhiCache cache;  // as the solve keeps one: the fast path's own cost
  Eigen::Vector4d x = Eigen::Vector4d::Constant(1e-3);
  Z z;
  std::size_t o = 0;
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
    // The segment's steps, each one product by its last step matrices (the output spacing, as a
    // rule), storing the first outputs_in[i] states; an output at the start, with no step
    // before it, takes the state as it is.
    z = Z::Ones(cf.q);
    const std::size_t n = w.steps_in[i], n_out = w.outputs_in[i], stored = std::min(n, n_out);
    const Eigen::Matrix4d P = Phi;
    if (cf.constant_inputs) {
      const Eigen::Vector4d c = Gamma * z;
      constant_steps(P, c, x, n, stored, out + o);
    } else {
      const ClosedFormGamma G = Gamma;
      const ClosedFormPsi S = Psi;
      generator_steps(P, G, S, x, z, n, stored, out + o);
    }
    o += stored;
    for (std::size_t k = stored; k < n_out; ++k) put(out[o++], x);
  }
  return sink + x[0];
}

}  // namespace gyro
