// The small problem with a known answer that the solver-interface tests share.
#pragma once

#include "gyrobench/solvers/solvers.hpp"

#include <utility>
#include <vector>

namespace gyro::test {

// x' = A x with A = [[0, 1], [-1, 0]] (harmonic oscillator), x(0) = (1, 0): x = (cos t, −sin t).
inline Problem<2> oscillator(std::vector<double> times) {
  Problem<2> p;
  p.rhs = [](const State<2>& x, State<2>& dx, double) { dx = {x[1], -x[0]}; };
  p.jacobian = [](const State<2>&, Jacobian<2>& J, double, State<2>& dfdt) {
    J << 0, 1, -1, 0;
    dfdt = {0, 0};
  };
  PiecewiseLti<2> lti;
  LtiSegment<2> s;
  s.t_begin = 0;
  s.t_end = times.back();
  s.A << 0, 1, -1, 0;
  s.G = Eigen::MatrixXd::Zero(2, 1);
  s.F = Eigen::MatrixXd::Zero(1, 1);
  s.z0 = Eigen::VectorXd::Ones(1);
  s.scale_group = {0};
  lti.segments.push_back(s);
  p.lti = lti;
  p.x0 = {1, 0};
  p.times = std::move(times);
  return p;
}

inline SolverOptions tight() {
  SolverOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.dt = 1e-3;
  return o;
}

}  // namespace gyro::test
