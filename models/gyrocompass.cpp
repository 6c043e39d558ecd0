// The pendulous gyrocompass on a fixed base (include/gyrobench/models/gyrocompass.hpp).
#include "gyrobench/models/gyrocompass.hpp"

#include <cmath>

namespace gyro::gyrocompass {

namespace {

double gain(const Params& p) { return p.lP_over_H + p.U * std::cos(p.phi); }  // K

}  // namespace

double schuler_pendulosity(double U, double phi, double g, double R1, bool approximate) {
  const double c = U * std::cos(phi), w2 = g / R1;
  return approximate ? w2 / c : w2 / c - c;
}

State<2> equilibrium(const Params& p) { return {0.0, p.U * std::sin(p.phi) / gain(p)}; }

double frequency(const Params& p) { return std::sqrt(gain(p) * p.U * std::cos(p.phi)); }

Problem<2> problem(const Params& p, const State<2>& x0, std::vector<double> times) {
  const double K = gain(p), c = p.U * std::cos(p.phi), b = p.U * std::sin(p.phi);
  Problem<2> pr;
  pr.rhs = [K, c, b](const State<2>& x, State<2>& dx, double) {
    dx[0] = b - K * x[1];
    dx[1] = c * x[0];
  };
  pr.jacobian = [K, c](const State<2>&, Jacobian<2>& J, double, State<2>& dfdt) {
    J << 0, -K, c, 0;
    dfdt = {0, 0};
  };
  pr.piece = [rhs = pr.rhs, jac = pr.jacobian](double, double) { return PieceFunctions<2>{rhs, jac}; };
  pr.x0 = x0;
  pr.times = std::move(times);
  LtiSegment<2> seg;
  seg.t_end = pr.times.empty() ? 0.0 : pr.times.back();
  seg.A << 0, -K, c, 0;
  seg.G = Eigen::MatrixXd::Zero(2, 1);
  seg.G(0, 0) = b;  // generator 1
  seg.F = Eigen::MatrixXd::Zero(1, 1);
  seg.z0 = Eigen::VectorXd::Ones(1);
  PiecewiseLti<2> lti;
  lti.segments.push_back(seg);
  pr.lti = std::move(lti);
  return pr;
}

State<2> solution(const Params& p, const State<2>& x0, double t) {
  // e = (α, β − β*): e' = [[0, −K], [c, 0]] e, a rotation scaled by sqrt(K/c).
  const double K = gain(p), c = p.U * std::cos(p.phi), w = std::sqrt(K * c);
  const State<2> eq = equilibrium(p);
  const double a0 = x0[0], b0 = x0[1] - eq[1], cs = std::cos(w * t), sn = std::sin(w * t);
  return {a0 * cs - K / w * b0 * sn, eq[1] + c / w * a0 * sn + b0 * cs};
}

}  // namespace gyro::gyrocompass
