// The one-gyro gyropendulum (include/gyrobench/models/one_gyro_pendulum.hpp): its rolling problem
// with the closed form, and Bulgakov's worst-case ballistic deviation.
#include "gyrobench/models/one_gyro_pendulum.hpp"

#include "gyrobench/models/ballistic.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace gyro::one_gyro {

namespace {

using cplx = std::complex<double>;
constexpr cplx I{0, 1};

cplx steady(const Rolling& p) {  // the tilt the Earth's rate holds: z w = −U cos φ e^{iψ}
  return -p.U * std::cos(p.phi) * std::exp(I * p.psi) / cplx(p.s, p.k);
}

// The forced response to z (ϑ/g) sin mt: C+ e^{imt} + C− e^{−imt}.
cplx forced(const Rolling& p, double t) {
  const cplx z(p.s, p.k);
  const cplx cp = z * p.amp / (2.0 * I * (z + I * p.m)), cm = -z * p.amp / (2.0 * I * (z - I * p.m));
  return cp * std::exp(I * (p.m * t)) + cm * std::exp(-I * (p.m * t));
}

// ∫_0^∞ e^{−σx} |cos(κx + c)| dx, summed over the half-periods between the zeros of the cosine:
// after the first zero each half-period's integral is the last one's times e^{−σπ/κ}.
double decaying_abs_cos(double sigma, double kappa, double c) {
  if (kappa == 0) return std::abs(std::cos(c)) / sigma;
  const double pi = std::numbers::pi;
  const double c0 = c - pi * std::floor(c / pi);  // |cos| has period π
  auto primitive = [&](double x) {                // of e^{−σx} cos(κx + c0)
    return std::exp(-sigma * x) * (kappa * std::sin(kappa * x + c0) - sigma * std::cos(kappa * x + c0)) /
           (sigma * sigma + kappa * kappa);
  };
  double x1 = (pi / 2 - c0) / kappa;
  if (x1 < 0) x1 += pi / kappa;
  const double h = pi / kappa;
  const double first = std::abs(primitive(x1) - primitive(0));
  const double next = std::abs(primitive(x1 + h) - primitive(x1));
  return first + next / (1 - std::exp(-sigma * h));
}

}  // namespace

Problem<2> rolling_problem(const Rolling& p, const State<2>& x0, std::vector<double> times) {
  const double c = p.U * std::cos(p.phi), bx = -c * std::cos(p.psi), by = -c * std::sin(p.psi);
  Problem<2> pr;
  pr.rhs = [p, bx, by](const State<2>& x, State<2>& dx, double t) {
    const double a = p.amp * std::sin(p.m * t);
    dx[0] = -p.s * x[0] + p.k * x[1] + p.s * a + bx;
    dx[1] = -p.k * x[0] - p.s * x[1] + p.k * a + by;
  };
  pr.jacobian = [p](const State<2>&, Jacobian<2>& J, double t, State<2>& dfdt) {
    J << -p.s, p.k, -p.k, -p.s;
    const double da = p.amp * p.m * std::cos(p.m * t);
    dfdt = {p.s * da, p.k * da};
  };
  pr.piece = [rhs = pr.rhs, jac = pr.jacobian](double, double) { return PieceFunctions<2>{rhs, jac}; };
  pr.x0 = x0;
  pr.times = std::move(times);
  // One segment: x' = A x + G z with z = (1, sin mτ, cos mτ), τ = t (t0 = 0).
  LtiSegment<2> seg;
  seg.t_begin = 0;
  seg.t_end = pr.times.empty() ? 0.0 : pr.times.back();
  seg.A << -p.s, p.k, -p.k, -p.s;
  seg.G = Eigen::MatrixXd::Zero(2, 3);
  seg.G << bx, p.s * p.amp, 0, by, p.k * p.amp, 0;
  seg.F = Eigen::MatrixXd::Zero(3, 3);
  seg.F(1, 2) = p.m;   // (sin mτ)' = m cos mτ
  seg.F(2, 1) = -p.m;  // (cos mτ)' = −m sin mτ
  seg.z0 = Eigen::Vector3d(1, 0, 1);
  seg.scale_group = {0, 1, 1};  // the sin/cos pair keeps one scale
  PiecewiseLti<2> lti;
  lti.segments.push_back(seg);
  pr.lti = std::move(lti);
  return pr;
}

State<2> rolling_solution(const Rolling& p, const State<2>& x0, double t) {
  const cplx z(p.s, p.k), ws = steady(p);
  const cplx w0(x0[0], x0[1]);
  const cplx w = ws + forced(p, t) + std::exp(-z * t) * (w0 - ws - forced(p, 0));
  return {w.real(), w.imag()};
}

double rolling_amplitude(const Rolling& p) {
  const cplx z(p.s, p.k);
  return std::abs(z * p.amp / (2.0 * (z + I * p.m))) + std::abs(z * p.amp / (2.0 * (z - I * p.m)));
}

double worst_case_factor(double s_nu, double k_nu) {
  const cplx z(s_nu, k_nu);
  const double a = std::arg(z), r = std::abs(z);
  auto along = [&](double phi) { return std::abs(std::cos(phi)) + r * decaying_abs_cos(s_nu, k_nu, phi - a); };
  // The direction of W that the worst manoeuvre serves: a grid over [0, π) (the bracket is
  // periodic with π), then Brent's method in the best cell.
  const int n = 720;
  int best = 0;
  double top = -1;
  for (int i = 0; i < n; ++i) {
    const double v = along(std::numbers::pi * i / n);
    if (v > top) top = v, best = i;
  }
  const double cell = std::numbers::pi / n;
  const double phi = roitenberg::brent_min([&](double x) { return -along(x); }, cell * (best - 1), cell * (best + 1));
  return std::abs(z + 1.0 / z) * std::max(top, along(phi));
}

double best_k(double s_nu) {
  const int n = 400;
  const double hi = 4.0;
  int best = 0;
  double low = worst_case_factor(s_nu, 0);
  for (int i = 1; i <= n; ++i) {
    const double f = worst_case_factor(s_nu, hi * i / n);
    if (f < low) low = f, best = i;
  }
  if (best == 0) return 0;
  const double step = hi / n;
  const double k =
      roitenberg::brent_min([&](double x) { return worst_case_factor(s_nu, x); }, step * (best - 1), step * (best + 1));
  return worst_case_factor(s_nu, k) < worst_case_factor(s_nu, 0) ? k : 0.0;
}

double aperiodic_threshold() {
  // F(s, h) − F(s, 0) ~ c2(s) h²: its sign is the curvature's; h = 1e-3 leaves the k⁴ term
  // ~1e-6 of it, which moves the root by ~1e-6.  Bisection on [1.5, 3]: c2 < 0 below the root.
  const double h = 1e-3;
  auto curvature = [&](double s) { return worst_case_factor(s, h) - worst_case_factor(s, 0); };
  double lo = 1.5, hi = 3.0;
  while (hi - lo > 1e-7) {
    const double mid = 0.5 * (lo + hi);
    (curvature(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace gyro::one_gyro
