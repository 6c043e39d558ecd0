#include "tracks.hpp"

#include "gyrobench/verify/random.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/verify/problem_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace gyro::merkin_tracks {

using constants::deg;

namespace {
const std::vector<std::string> kNames = {"phi", "lambda"};
}  // namespace

Track random_track(unsigned seed, int n, double phi0, bool to_high_latitude, const Ellipsoid& E) {
  Track tr;
  tr.E = E;
  tr.phi0 = phi0;
  tr.lam0 = 0.3;
  std::mt19937 rng(seed);
  PortableUniform u(0, 1);
  double t = 0;
  for (int i = 0; i < n; ++i) {
    RhumbLeg l;
    l.t0 = t;
    l.duration = 1800 + 3600 * u(rng);
    if (to_high_latitude) {
      l.chi = 0.15 * (2 * u(rng) - 1);  // nearly north
      l.v0 = 15 + 10 * u(rng);
    } else if (i == 1) {
      l.chi = 90 * deg;  // one leg due east: a parallel
      l.v0 = 5 + 10 * u(rng);
    } else {
      do l.chi = 2 * std::numbers::pi * u(rng);
      while (std::abs(std::cos(l.chi)) < 0.05);
      l.v0 = 3 + 12 * u(rng);
    }
    l.a = (u(rng) - 0.5) * 2 * l.v0 / l.duration * 0.8;  // keeps the speed positive
    tr.legs.push_back(l);
    t += l.duration;
  }
  tr.legs.back().duration = INFINITY;
  tr.finish();
  return tr;
}

Track meridian_transit(double vN) {
  Track tr;
  tr.E = merkin_ellipsoid();
  tr.phi0 = 0;
  tr.lam0 = 0;
  tr.legs.push_back({0.0, INFINITY, 0.0, vN, 0.0});
  tr.finish();
  return tr;
}

Problem<2> kinematics_problem(std::shared_ptr<const Track> tr, std::vector<double> times) {
  Problem<2> pr;
  // On the leg that holds u: a time inside the piece being integrated (the whole-line
  // functions take u = t), so a stage at a leg's end sees that leg.
  auto rhs = [tr](const State<2>& x, State<2>& dx, double t, double u) {
    const RhumbLeg& l = tr->leg_at(u);
    const double v = l.v0 + l.a * (t - l.t0);
    dx[0] = v * std::cos(l.chi) / R2(tr->E, x[0]);                     // Merkin (2.6)
    dx[1] = v * std::sin(l.chi) / (R1(tr->E, x[0]) * std::cos(x[0]));  // Merkin (2.6)
  };
  auto jac = [tr](const State<2>& x, Jacobian<2>& J, double t, State<2>& dfdt, double u) {
    const RhumbLeg& l = tr->leg_at(u);
    const double v = l.v0 + l.a * (t - l.t0), r2 = R2(tr->E, x[0]), rc = R1(tr->E, x[0]) * std::cos(x[0]);
    J << -v * std::cos(l.chi) * dR2_dphi(tr->E, x[0]) / (r2 * r2), 0,
        -v * std::sin(l.chi) * dR1cos_dphi(tr->E, x[0]) / (rc * rc), 0;
    dfdt = {l.a * std::cos(l.chi) / r2, l.a * std::sin(l.chi) / rc};
  };
  pr.rhs = [rhs](const State<2>& x, State<2>& dx, double t) { rhs(x, dx, t, t); };
  pr.jacobian = [jac](const State<2>& x, Jacobian<2>& J, double t, State<2>& dfdt) { jac(x, J, t, dfdt, t); };
  pr.piece = pieces_by_midpoint<2>(rhs, jac);
  pr.lti_absent_reason = "(2.6) is nonlinear in the latitude";
  pr.x0 = {tr->phi0, tr->lam0};
  pr.times = std::move(times);
  for (std::size_t i = 1; i < tr->legs.size(); ++i) pr.breakpoints.push_back(tr->legs[i].t0);
  return pr;
}

std::unique_ptr<CaseRun> track_run(std::shared_ptr<const Track> tr, double T, int n_out) {
  Problem<2> pr = kinematics_problem(tr, uniform_times(0, T, n_out));
  // The rate at which the right-hand side of (2.6) changes along the motion: the relative
  // change of 1/(R1 cos φ) (tan φ φ') and of the speed (a/v).  It sets the step ladder.
  double rate = 0;
  for (int i = 0; i <= 200; ++i) {
    const Motion m = tr->motion(T * i / 200);
    const double v = std::hypot(m.vE, m.vN), a = std::hypot(m.vE_dot, m.vN_dot);
    rate = std::max(rate, std::abs(std::tan(m.phi)) * std::abs(m.vN) / R2(tr->E, m.phi) + a / std::max(v, 1e-3));
  }
  return std::make_unique<ProblemCaseRun<2>>(
      kNames, std::move(pr), std::nullopt,
      [tr](double t) {
        const auto e = tr->exact(t);
        return State<2>{e[0], e[1]};
      },
      rate);
}

std::unique_ptr<CaseRun> meridian_run(const ParamMap& v) {
  auto tr = std::make_shared<const Track>(meridian_transit(v.at("vN")));
  const double T = meridian_arc(tr->E, 85 * deg) / v.at("vN");
  return track_run(tr, std::min(v.at("T") > 0 ? v.at("T") : T, T), static_cast<int>(v.at("n_out")));
}

std::vector<ParamSpec> meridian_params(double vN) {
  return {{"vN", vN, "m/s", "northward speed of the meridian transit", Domain::positive},
          {"T", 0.0, "s", "end time (0: the transit to 85 deg)", Domain::nonnegative},
          {"n_out", 200.0, "", "number of output intervals", Domain::count}};
}

}  // namespace gyro::merkin_tracks
