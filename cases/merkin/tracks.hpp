// Merkin (1963) §2: a ship's track on the ellipsoid as rhumb-line legs, its exact solution, and
// (2.6) as the problem a solver integrates along it.  Shared by the m1–m4 cases.
#pragma once

#include "gyrobench/verify/case.hpp"

#include "gyrobench/models/ellipsoid.hpp"

#include <array>
#include <memory>
#include <vector>

namespace gyro::merkin_tracks {

using namespace merkin;

// A leg of constant course χ (clockwise from north) with speed v0 + a τ.
struct RhumbLeg {
  double t0, duration, chi, v0, a;
};

struct Track {
  Ellipsoid E;
  double phi0, lam0;
  std::vector<RhumbLeg> legs;
  std::vector<double> start_phi, start_lam;  // at each leg start (exact)

  // The leg that holds u (a time inside the piece a solver integrates, or t itself).
  const RhumbLeg& leg_at(double u) const {
    std::size_t i = 0;
    while (i + 1 < legs.size() && legs[i + 1].t0 <= u) ++i;
    return legs[i];
  }
  std::size_t index(double t) const {
    std::size_t i = 0;
    while (i + 1 < legs.size() && legs[i + 1].t0 <= t) ++i;
    return i;
  }
  // The exact rhumb line from the leg start (the closed-form solution of (2.6)).
  std::array<double, 2> exact_in_leg(std::size_t i, double phis, double lams, double tau) const {
    const RhumbLeg& l = legs[i];
    return rhumb_line(E, phis, lams, l.chi, l.v0 * tau + 0.5 * l.a * tau * tau);
  }
  void finish() {
    start_phi = {phi0};
    start_lam = {lam0};
    for (std::size_t i = 0; i + 1 < legs.size(); ++i) {
      const auto e = exact_in_leg(i, start_phi[i], start_lam[i], legs[i].duration);
      start_phi.push_back(e[0]);
      start_lam.push_back(e[1]);
    }
  }
  std::array<double, 2> exact(double t) const {
    const std::size_t i = index(t);
    return exact_in_leg(i, start_phi[i], start_lam[i], t - legs[i].t0);
  }
  Motion motion(double t) const {
    const std::size_t i = index(t);
    const RhumbLeg& l = legs[i];
    const double tau = t - l.t0, v = l.v0 + l.a * tau;
    return {exact(t)[0], v * std::sin(l.chi), v * std::cos(l.chi), l.a * std::sin(l.chi), l.a * std::cos(l.chi)};
  }
};

// n legs from (phi0, 0.3) with random courses, speeds and accelerations (seeded); one leg due
// east; to_high_latitude: nearly north at higher speeds.
Track random_track(unsigned seed, int n, double phi0, bool to_high_latitude, const Ellipsoid& E);
// Due north at vN from the equator (Merkin's ellipsoid): the motion of §4.
Track meridian_transit(double vN);
// (2.6) as a Problem on (φ, λ), with its Jacobian.
Problem<2> kinematics_problem(std::shared_ptr<const Track> tr, std::vector<double> times);
// The case's run along the track: (2.6) with the exact rhumb line as reference.
std::unique_ptr<CaseRun> track_run(std::shared_ptr<const Track> tr, double T, int n_out);

// The meridian transit as a case's run: from the equator to 85 deg at v_N (the parameter vN),
// to T or the transit's end, n_out outputs; and those three parameters.
std::unique_ptr<CaseRun> meridian_run(const ParamMap& v);
std::vector<ParamSpec> meridian_params(double vN = 10.0);

}  // namespace gyro::merkin_tracks
