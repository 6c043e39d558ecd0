#include "gyrobench/models/geographic_model.hpp"
#include "gyrobench/ode/error.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace gyro::roitenberg {

namespace {
constexpr cplx I{0.0, 1.0};

cplx V_abs(const GeographicParams& p, cplx v) {  // V_E + i v_N (7.8)
  return v + p.R * p.U * std::cos(p.phi);
}
}  // namespace

VelocityHistory::VelocityHistory(std::vector<Leg> legs) : legs_(std::move(legs)) {
  if (legs_.empty()) throw InputError("a velocity history needs at least one leg");
  for (std::size_t i = 1; i < legs_.size(); ++i)
    if (!(legs_[i].t_start > legs_[i - 1].t_start)) throw InputError("velocity legs must start at increasing times");
}

std::size_t VelocityHistory::index(double t) const {
  auto it = std::upper_bound(legs_.begin(), legs_.end(), t, [](double x, const Leg& l) { return x < l.t_start; });
  return it == legs_.begin() ? 0 : static_cast<std::size_t>(it - legs_.begin()) - 1;
}

cplx VelocityHistory::velocity(double t) const {
  const Leg& l = legs_[index(t)];
  const double tau = t - l.t_start;
  return {l.vE + l.aE * tau, l.vN + l.aN * tau};
}

cplx VelocityHistory::acceleration(double t) const {
  const Leg& l = legs_[index(t)];
  return {l.aE, l.aN};
}

std::vector<std::pair<double, cplx>> VelocityHistory::jumps() const {
  std::vector<std::pair<double, cplx>> j;
  for (std::size_t i = 1; i < legs_.size(); ++i) {
    const Leg& a = legs_[i - 1];
    const Leg& b = legs_[i];
    const double d = b.t_start - a.t_start;
    const cplx end{a.vE + a.aE * d, a.vN + a.aN * d};
    const cplx delta = cplx{b.vE, b.vN} - end;
    if (delta != 0.0) j.emplace_back(b.t_start, delta);
  }
  return j;
}

State<4> no_deviation_state(const GeographicParams& p, cplx v) {
  const cplx V = V_abs(p, v);
  const cplx w = -(p.s / (p.k * p.r)) * V / p.R;  // (7.9)
  const cplx th = I * V / (p.R * p.r);            // (7.9)
  return {w.real(), w.imag(), th.real(), th.imag()};
}

std::array<cplx, 2> ballistic_deviation(const GeographicParams& p, const State<4>& x, cplx v) {
  const State<4> star = no_deviation_state(p, v);
  return {cplx{x[0] - star[0], x[1] - star[1]}, cplx{x[2] - star[2], x[3] - star[3]}};  // (7.12)
}

Problem<4> make_geographic_problem(const GeographicParams& p, const VelocityHistory& h, const State<4>& x0,
                                   std::vector<double> times) {
  auto hist = std::make_shared<const VelocityHistory>(h);
  // Inside a leg the velocity and acceleration are those of the leg that contains the piece
  // (a stage at a jump instant must not see the next leg): the leg that holds `u`, a time
  // inside the piece (the whole-line functions take u = t).
  auto leg_at = [hist](double u) -> const Leg& {
    const auto& legs = hist->legs();
    auto it = std::upper_bound(legs.begin(), legs.end(), u, [](double x, const Leg& l) { return x < l.t_start; });
    return it == legs.begin() ? legs.front() : *(it - 1);
  };
  Problem<4> pr;
  auto rhs = [p, leg_at](const State<4>& x, State<4>& dx, double t, double u) {
    const Leg& l = leg_at(u);
    const double tau = t - l.t_start;
    const cplx v{l.vE + l.aE * tau, l.vN + l.aN * tau}, f{l.aE, l.aN};
    const cplx w{x[0], x[1]}, th{x[2], x[3]};
    // Roitenberg (7.7)
    const cplx dw = -I * p.r * th - V_abs(p, v) / p.R;
    const cplx dth = -p.s * th - I * p.k * w + I * (p.k / p.g) * f;
    dx = {dw.real(), dw.imag(), dth.real(), dth.imag()};
  };
  Jacobian<4> A;
  // Realified [[0, −ir], [−ik, −s]] on (w, θ).
  A << 0, 0, 0, p.r,    //
      0, 0, -p.r, 0,    //
      0, p.k, -p.s, 0,  //
      -p.k, 0, 0, -p.s;
  auto jac = [A, p, leg_at](const State<4>&, Jacobian<4>& J, double, State<4>& dfdt, double u) {
    J = A;
    const Leg& l = leg_at(u);
    dfdt = {-l.aE / p.R, -l.aN / p.R, 0, 0};  // d/dt of −(V_E + i v_N)/R
  };
  pr.rhs = [rhs](const State<4>& x, State<4>& dx, double t) { rhs(x, dx, t, t); };
  pr.jacobian = [jac](const State<4>& x, Jacobian<4>& J, double t, State<4>& dfdt) { jac(x, J, t, dfdt, t); };
  pr.piece = pieces_by_midpoint<4>(rhs, jac);
  pr.t0 = h.legs().front().t_start;
  pr.x0 = x0;
  pr.times = std::move(times);
  for (const auto& [t, d] : h.jumps()) {
    const cplx dth = I * (p.k / p.g) * d;  // the jump of θ1 at a velocity change (7.7)
    pr.jumps.push_back({t, {0, 0, dth.real(), dth.imag()}});
  }
  for (std::size_t i = 1; i < h.legs().size(); ++i) pr.breakpoints.push_back(h.legs()[i].t_start);
  // lti form: per leg, constant A; generators 1 and τ.
  const double t_end = pr.times.empty() ? pr.t0 : pr.times.back();
  PiecewiseLti<4> lti;
  const auto& legs = h.legs();
  lti.segments.reserve(legs.size());  // 1.7 KB a segment: grown by doubling, each is moved again
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const double tb = legs[i].t_start;
    if (tb >= t_end && i > 0) break;
    const double te = i + 1 < legs.size() ? std::min(legs[i + 1].t_start, t_end) : t_end;
    LtiSegment<4> s;
    s.t_begin = tb;
    s.t_end = te;
    s.A = A;
    s.F = Eigen::MatrixXd::Zero(2, 2);
    s.F(1, 0) = 1;  // dτ/dt = 1
    s.z0 = Eigen::VectorXd::Zero(2);
    s.z0[0] = 1;
    s.scale_group = {0, 1};
    s.G = Eigen::MatrixXd::Zero(4, 2);
    const cplx V0 = V_abs(p, cplx{legs[i].vE, legs[i].vN}), f{legs[i].aE, legs[i].aN};
    const cplx bw0 = -V0 / p.R, bw1 = -f / p.R, bth0 = I * (p.k / p.g) * f;
    s.G(0, 0) = bw0.real();
    s.G(1, 0) = bw0.imag();
    s.G(0, 1) = bw1.real();
    s.G(1, 1) = bw1.imag();
    s.G(2, 0) = bth0.real();
    s.G(3, 0) = bth0.imag();
    // (7.7) is two complex equations, realified in the pairing (w, θ): its generators 1 and τ.
    ComplexLtiSegment cs = paired(s);
    set_ramp(cs, 1, 0, 1.0);
    s.complex = cs;
    lti.segments.push_back(std::move(s));
  }
  pr.lti = std::move(lti);
  return pr;
}

Problem<4> make_geographic_problem(const GeographicParams& p, VelocityFunction vf, const State<4>& x0,
                                   std::vector<double> times, std::vector<double> breakpoints) {
  Problem<4> pr;
  auto rhs = [p, vf](const State<4>& x, State<4>& dx, double t, double mid) {
    const auto [v, f] = vf(t, mid);
    const cplx w{x[0], x[1]}, th{x[2], x[3]};
    const cplx dw = -I * p.r * th - V_abs(p, v) / p.R;               // (7.7)
    const cplx dth = -p.s * th - I * p.k * w + I * (p.k / p.g) * f;  // (7.7)
    dx = {dw.real(), dw.imag(), dth.real(), dth.imag()};
  };
  pr.rhs = [rhs](const State<4>& x, State<4>& dx, double t) {
    rhs(x, dx, t, std::numeric_limits<double>::quiet_NaN());
  };
  pr.piece = pieces_by_midpoint<4>(rhs, nullptr);
  pr.lti_absent_reason = "the velocity history is a general function, not constant-coefficient legs";
  pr.x0 = x0;
  pr.times = std::move(times);
  pr.t0 = 0;
  pr.breakpoints = std::move(breakpoints);
  return pr;
}

}  // namespace gyro::roitenberg
