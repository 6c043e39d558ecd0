// Roitenberg (1943), the four-gyro vertical: the precession equations (2.12) in track axes.
//
// State x = (α, β, γ, δ): α, β the pendulum vertex (tilt towards ξ and towards η), γ the
// rotation of gyro 3, δ of gyro 1 (all rad, small).  With c = U cos φ:
//
//   δ' + sδ + kα + ωγ = −k v ω / g + k (ϑ/g) sin mt          (2.12), rolling term (4.1)
//   α' − rδ − ωβ      = −c cos ψ
//   γ' + sγ − kβ − ωδ = −k v' / g
//   β' + rγ + ωα      = −c sin ψ − v / R
//
// Complex form (6.2)–(6.3)/(7.1): w = α + iβ, θ = γ + iδ,
//   w' + iωw + irθ      = −c e^{iψ} − i v / R
//   θ' + iωθ + sθ + ikw = −(k/g)(v' + i v ω) + i k (ϑ/g) sin mt
// The two forms are written independently (one from the real equations, one from the complex
// ones) so that each checks the other; both pack the state as (α, β, γ, δ).
#pragma once

#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/manoeuvre.hpp"
#include "gyrobench/ode/problem.hpp"

#include <cmath>
#include <limits>
#include <memory>

namespace gyro::roitenberg {

using State4 = State<4>;
enum Index { ALPHA = 0, BETA = 1, GAMMA = 2, DELTA = 3 };

struct VerticalParams {
  double s = constants::roitenberg_s;  // radial correction S/2H, 1/s          (2.13)
  double k = constants::roitenberg_k;  // pendulosity lP/2H, 1/s                (2.13)
  double r = constants::roitenberg_r;  // spring stiffness over 2H, 1/s         (2.13)
  double U = constants::roitenberg_U;  // Earth rate, rad/s
  double phi = 0.0;                    // latitude, rad
  double g = constants::roitenberg_g;  // m/s²
  // Earth radius, m.  +∞ drops the v/R term, as §5 does ("the effect of the Earth's rotation
  // and of the ship's own speed is not considered").
  double R = constants::roitenberg_R;
};

// c = U cos φ of (2.12) at a voyage's own latitude (a segment's; NaN: the instrument's φ).
inline double earth_rate_term(const VerticalParams& p, double latitude) {
  return p.U * std::cos(std::isnan(latitude) ? p.phi : latitude);
}

enum class Form { real, complex };

// The system f(x, t) of (2.12) for a given input history, in either form.
class PrecessionModel {
 public:
  PrecessionModel(VerticalParams p, SmoothManoeuvre inputs, Form form = Form::real);
  PrecessionModel(VerticalParams p, std::shared_ptr<const SegmentManoeuvre> inputs, Form form = Form::real);

  // `mid`: a time inside the piece being integrated; segment manoeuvres take the segment that
  // holds it (a stage at a boundary must see the segment the piece belongs to).  NaN: the
  // segment that holds t.
  void rhs(const State4& x, State4& dxdt, double t, double mid = kWholeLine) const;
  // df/dx and ∂f/∂t (uses v'', ω' and the rolling derivative of the inputs).
  void jacobian(const State4& x, Jacobian<4>& J, double t, State4& dfdt, double mid = kWholeLine) const;
  const VerticalParams& params() const { return p_; }
  InputSample inputs(double t, double mid = kWholeLine) const;
  bool piecewise() const { return static_cast<bool>(seg_); }
  static constexpr double kWholeLine = std::numeric_limits<double>::quiet_NaN();

 private:
  VerticalParams p_;
  SmoothManoeuvre in_;
  std::shared_ptr<const SegmentManoeuvre> seg_;
  Form form_;
};

// The coefficient matrix of (2.12) at turn rate ω (real form, state order α, β, γ, δ).
Jacobian<4> system_matrix(const VerticalParams& p, double omega);

// Piecewise-constant-coefficient form of (2.12) for a segment manoeuvre: per segment, A(ω) and
// the generators (1, τ, cos ωτ, sin ωτ, cos mτ, sin mτ) of the inputs, built from the real or
// the complex equations.  `t_end` closes the last segment.
PiecewiseLti<4> lti_form(const VerticalParams& p, const SegmentManoeuvre& m, double t_end, Form form = Form::real);
// The same, each segment built when a solver reaches it (memory independent of their number).
PiecewiseLti<4> lti_form(const VerticalParams& p, std::shared_ptr<const SegmentManoeuvre> m, double t_end,
                         Form form = Form::real);

// A complete Problem for (2.12): rhs, Jacobian and (for segment manoeuvres) the lti form.
Problem<4> make_problem(const VerticalParams& p, std::shared_ptr<const SegmentManoeuvre> m, const State4& x0,
                        std::vector<double> times, Form form = Form::real);
Problem<4> make_problem(const VerticalParams& p, SmoothManoeuvre m, const State4& x0, std::vector<double> times,
                        Form form = Form::real);

}  // namespace gyro::roitenberg
