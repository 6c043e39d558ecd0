// Shared pieces of the Roitenberg cases: parameter lists, the (2.12) run in both forms, and a
// Case built from functions.
#pragma once

#include "case_registry.hpp"
#include "problem_case.hpp"

#include "../reference/roitenberg_closed_forms.hpp"

#include <cmath>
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

inline std::vector<ParamSpec> initial_params(double a, double b, double c, double d,
                                      const char* what = "initial") {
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

inline State4 initial(const ParamMap& v) {
  return {v.at("alpha0"), v.at("beta0"), v.at("gamma0"), v.at("delta0")};
}

inline std::vector<double> grid(const ParamMap& v) {
  return uniform_times(0.0, v.at("T"), static_cast<int>(v.at("n_out")));
}

// The case's run: (2.12) for the segment manoeuvre, in both forms, with a closed-form reference.
inline std::unique_ptr<CaseRun> vertical_run(const VerticalParams& p,
                                      std::shared_ptr<const SegmentManoeuvre> m, const State4& x0,
                                      std::vector<double> times,
                                      std::function<State4(double)> reference, double rate) {
  Problem<4> real = make_problem(p, m, x0, times, Form::real);
  Problem<4> cplx = make_problem(p, m, x0, times, Form::complex);
  return std::make_unique<ProblemCaseRun<4>>(kStateNames, std::move(real), std::move(cplx),
                                             std::move(reference), rate);
}

// A manoeuvre of one unbounded segment from t = 0 with speed v0 and course psi0.
inline std::shared_ptr<const SegmentManoeuvre> single_segment(const ManoeuvreSegment& seg, double v0, double psi0) {
  return std::make_shared<const SegmentManoeuvre>(0.0, v0, psi0, std::vector<ManoeuvreSegment>{seg});
}

inline double base_rate(const VerticalParams& p) { return std::sqrt(p.k * p.r) + p.s; }

class FunctionCase : public Case {
 public:
  using Builder = std::function<std::unique_ptr<CaseRun>(const ParamMap&)>;
  using Claims = std::function<std::vector<ClaimResult>(const ParamMap&)>;
  FunctionCase(CaseInfo info, std::vector<ParamSpec> params, Builder build, Claims claims = {})
      : info_(std::move(info)), params_(std::move(params)), build_(std::move(build)), claims_(std::move(claims)) {}
  CaseInfo info() const override { return info_; }
  std::vector<ParamSpec> params() const override { return params_; }
  std::unique_ptr<CaseRun> build(const ParamMap& v) const override { return build_(v); }
  std::vector<ClaimResult> claims(const ParamMap& v) const override {
    return claims_ ? claims_(v) : std::vector<ClaimResult>{};
  }

 private:
  CaseInfo info_;
  std::vector<ParamSpec> params_;
  Builder build_;
  Claims claims_;
};

inline std::unique_ptr<CaseRun> straight(const ParamMap& v, double speed) {
  const VerticalParams p = vertical(v, true);
  const double psi = v.at("psi_deg") * deg;
  auto m = single_segment(ManoeuvreSegment{}, speed, psi);
  const State4 x0 = initial(v);
  return vertical_run(p, m, x0, grid(v),
                      [p, psi, speed, x0](double t) { return fixed_base_solution(p, psi, speed, x0, t); },
                      base_rate(p));
}

}  // namespace gyro::rcases
