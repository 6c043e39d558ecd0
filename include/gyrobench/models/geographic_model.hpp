// Roitenberg (1943) (7.7): the vertical in geographic axes (east, north), an LTI system driven
// by the ship's velocity history.  State (Re w1, Im w1, Re θ1, Im θ1).
//
//   w1' + i r θ1        = −(V_E + i v_N)/R,       V_E = v_E + R U cos φ   (7.8)
//   θ1' + s θ1 + i k w1 = i (k/g)(v_E' + i v_N')
//
// The velocity history is a sequence of legs, each with its start velocity and a constant
// acceleration; a leg whose start velocity differs from where the previous one ended is an
// instantaneous velocity change (a course reversal), at which θ1 jumps by i(k/g)Δ(v_E + i v_N)
// and w1 is continuous.  Every solver applies the jump exactly (Problem::jumps).
#pragma once

#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/ode/problem.hpp"

#include <array>
#include <functional>
#include <vector>

namespace gyro::roitenberg {

struct Leg {
  double t_start = 0;
  double vE = 0, vN = 0;  // velocity at the start of the leg (after any jump), m/s
  double aE = 0, aN = 0;  // constant acceleration over the leg, m/s²
};

struct GeographicParams {
  double s, k, r, g, R, U, phi;
};

class VelocityHistory {
 public:
  explicit VelocityHistory(std::vector<Leg> legs);  // sorted by t_start, the first at t0
  cplx velocity(double t) const;                    // v_E + i v_N at t (after a jump at t)
  cplx acceleration(double t) const;                // f = v_E' + i v_N'
  // The jumps Δ(v_E + i v_N) and their instants.
  std::vector<std::pair<double, cplx>> jumps() const;
  const std::vector<Leg>& legs() const { return legs_; }

 private:
  std::size_t index(double t) const;
  std::vector<Leg> legs_;
};

// The Problem of (7.7) for the history, from the state x0 at legs.front().t_start.
Problem<4> make_geographic_problem(const GeographicParams& p, const VelocityHistory& h, const State<4>& x0,
                                   std::vector<double> times);

// (7.7) for a general input: `vf(t, mid)` returns (v_E + i v_N, v_E' + i v_N') at t, for an
// input with pieces that of the piece holding `mid` (NaN: the one holding t).  No lti form and
// no Jacobian (expm and rosenbrock4 say "not applicable"); `breakpoints` are the instants
// where f is not smooth.
using VelocityFunction = std::function<std::array<cplx, 2>(double t, double mid)>;
Problem<4> make_geographic_problem(const GeographicParams& p, VelocityFunction vf, const State<4>& x0,
                                   std::vector<double> times, std::vector<double> breakpoints = {});

// The state with no ballistic deviation (W = Θ = 0, (7.12)): w1 = w*, θ1 = θ* of (7.9), for
// the velocity v_E + i v_N.
State<4> no_deviation_state(const GeographicParams& p, cplx v);

// W and Θ of a state (7.12).
std::array<cplx, 2> ballistic_deviation(const GeographicParams& p, const State<4>& x, cplx v);

}  // namespace gyro::roitenberg
