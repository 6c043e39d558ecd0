// Shared pieces of the Roitenberg cases: parameter lists and the (2.12) run in both forms.
#pragma once

#include "gyrobench/cases/roitenberg.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/problem_case.hpp"

#include "gyrobench/models/roitenberg_closed_forms.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>

namespace gyro::rcases {

using namespace roitenberg;
using constants::deg;

inline const std::vector<std::string> kStateNames = {"alpha", "beta", "gamma", "delta"};

inline std::vector<ParamSpec> gyro_params(double s = constants::roitenberg_s) {
  return {
      {"s", s, "1/s", "radial correction S/2H (2.13)", Domain::nonnegative},
      {"k", constants::roitenberg_k, "1/s", "pendulosity lP/2H (2.13)", Domain::positive},
      {"r", constants::roitenberg_r, "1/s", "spring stiffness over 2H (2.13)", Domain::positive},
      {"g", constants::roitenberg_g, "m/s^2", "gravity", Domain::positive},
  };
}

inline std::vector<ParamSpec> earth_params() {
  return {
      {"U", constants::roitenberg_U, "rad/s", "Earth rate", Domain::nonnegative},
      {"R", constants::roitenberg_R, "m", "Earth radius", Domain::positive},
      {"phi_deg", 45.0, "deg", "latitude", Domain::any},
      {"psi_deg", 30.0, "deg", "course (clockwise from north)", Domain::any},
  };
}

inline std::vector<ParamSpec> initial_params(double a, double b, double c, double d, const char* what = "initial") {
  const std::string w = what;
  return {
      {"alpha0", a, "rad", w + " alpha (pendulum, towards xi)", Domain::any},
      {"beta0", b, "rad", w + " beta (pendulum, towards eta)", Domain::any},
      {"gamma0", c, "rad", w + " gamma (gyro 3)", Domain::any},
      {"delta0", d, "rad", w + " delta (gyro 1)", Domain::any},
  };
}

inline std::vector<ParamSpec> time_params(double T, double n_out) {
  return {
      {"T", T, "s", "end time", Domain::positive},
      {"n_out", n_out, "", "number of output intervals on [0, T]", Domain::count},
  };
}

template <class... Lists>
inline std::vector<ParamSpec> join(Lists&&... lists) {
  std::vector<ParamSpec> all;
  (all.insert(all.end(), lists.begin(), lists.end()), ...);
  return all;
}

inline VerticalParams vertical(const ParamMap& v, bool with_earth) {
  VerticalParams p;
  p.s = v.at("s");
  p.k = v.at("k");
  p.r = v.at("r");
  p.g = v.at("g");
  if (with_earth) {
    p.U = v.at("U");
    p.R = v.at("R");
    p.phi = v.at("phi_deg") * deg;
  } else {  // §5: "the effect of the Earth's rotation and of the ship's own speed is dropped"
    p.U = 0;
    p.R = std::numeric_limits<double>::infinity();
  }
  return p;
}

inline State4 initial(const ParamMap& v) { return {v.at("alpha0"), v.at("beta0"), v.at("gamma0"), v.at("delta0")}; }

inline std::vector<double> grid(const ParamMap& v) {
  return uniform_times(0.0, v.at("T"), static_cast<int>(v.at("n_out")));
}

// The case's run: (2.12) for the segment manoeuvre, in both forms, with a closed-form reference.
inline std::unique_ptr<CaseRun> vertical_run(const VerticalParams& p, std::shared_ptr<const SegmentManoeuvre> m,
                                             const State4& x0, std::vector<double> times,
                                             std::function<State4(double)> reference, double rate,
                                             ProblemCaseRun<4>::BatchReference batch = {}) {
  Problem<4> real = make_problem(p, m, x0, times, Form::real);
  // The complex form when a run asks for it (verify's forms check; a sweep's samples never do).
  ProblemCaseRun<4>::ComplexBuilder cplx = [p, m, x0, times] { return make_problem(p, m, x0, times, Form::complex); };
  auto run =
      std::make_unique<ProblemCaseRun<4>>(kStateNames, std::move(real), std::move(cplx), std::move(reference), rate);
  if (batch) run->set_batch_reference(std::move(batch));
  return run;
}

// A manoeuvre of one unbounded segment from t = 0 with speed v0 and course psi0.
inline std::shared_ptr<const SegmentManoeuvre> single_segment(const ManoeuvreSegment& seg, double v0, double psi0) {
  return std::make_shared<const SegmentManoeuvre>(0.0, v0, psi0, std::vector<ManoeuvreSegment>{seg});
}

inline double base_rate(const VerticalParams& p) { return std::sqrt(p.k * p.r) + p.s; }

inline std::unique_ptr<CaseRun> straight(const ParamMap& v, double speed) {
  const VerticalParams p = vertical(v, true);
  const double psi = v.at("psi_deg") * deg;
  auto m = single_segment(ManoeuvreSegment{}, speed, psi);
  const State4 x0 = initial(v);
  return vertical_run(
      p, m, x0, grid(v), [p, psi, speed, x0](double t) { return fixed_base_solution(p, psi, speed, x0, t); },
      base_rate(p));
}

}  // namespace gyro::rcases

namespace gyro::rcases {

// Residual of (2.12) along a trajectory x(t) at t: max_i |x_i' − f_i(x, t)| / max_i |x_i'|,
// x' by a 4th-order central difference (error ~ h^4 |x^(5)|: ~1e-10 relative at h = 1e-2 s for
// rates up to 1 1/s).  A formula that solves the model gives ~1e-10; a misprint gives O(1).
template <class F>
double model_residual(const PrecessionModel& model, F x, double t) {
  const double h = 1e-2;
  const State4 xm2 = x(t - 2 * h), xm1 = x(t - h), xp1 = x(t + h), xp2 = x(t + 2 * h);
  const State4 x0 = x(t);
  State4 f;
  model.rhs(x0, f, t);
  // Scale: the size of the terms of (2.12), ||A|| |x| — a steady state has x' = f = 0, so
  // neither can serve.
  const double a = system_matrix(model.params(), model.inputs(t).omega).cwiseAbs().rowwise().sum().maxCoeff();
  double d = 0, m = 0;
  for (int i = 0; i < 4; ++i) {
    const double dx = (xm2[i] - 8 * xm1[i] + 8 * xp1[i] - xp2[i]) / (12 * h);
    d = std::max(d, std::abs(dx - f[i]));
    m = std::max({m, std::abs(dx), std::abs(f[i]), a * std::abs(x0[i])});
  }
  return m > 0 ? d / m : d;
}

// A printed formula against its correction: each one's residual of (2.12) along it.
struct Erratum {
  std::string printed, corrected;  // the formula as printed and as corrected
  double residual_printed = 0, residual_fixed = 0;
  std::string what = {};  // what the residual measures, where it is not (2.12)'s
};

// A claim that a printed formula is a misprint (the text's truth is the model's residual).
inline ClaimRecord erratum_claim(ClaimText text, Erratum e) {
  if (text.truth.empty()) text.truth = "the residual of the model (2.12) along the formula";
  ClaimRecord c = claim_of(std::move(text));
  c.printed = std::move(e.printed);
  c.computed = e.corrected;
  c.expected_value = 0.0;
  c.computed_value = e.residual_printed;
  // The misprint is confirmed when the printed form fails the model by O(1) and the corrected
  // form satisfies it to the difference formula's accuracy.
  const bool misprint = e.residual_printed > 1e-3 && e.residual_fixed < 1e-8;
  c.verdict = claim_verdict(!misprint);
  c.rule = ClaimRule::erratum;
  c.status = misprint ? ClaimStatus::erratum : ClaimStatus::confirmed;
  c.detail = fmt::format("residual{}: as printed {:.2e}, corrected {:.2e}; corrected: ",
                         e.what.empty() ? std::string(" of (2.12)") : " (" + e.what + ")", e.residual_printed,
                         e.residual_fixed) +
             e.corrected;
  return c;
}

// §2 from its first equations (derivation.cpp), claims of r2-nutation: (2.5)–(2.10) and (2.3)
// step by step, and (2.1)'s substitution, inertias and (2.11) against a multibody model.
std::vector<ClaimRecord> section2_step_claims(const ParamMap& v);
std::vector<ClaimRecord> section2_model_claims(const ParamMap& v);

}  // namespace gyro::rcases
