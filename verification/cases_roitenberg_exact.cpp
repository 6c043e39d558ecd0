// Roitenberg (1943) §3–§5: the cases whose reference is an exact closed form of the model
// (2.12).  Every case is (2.12) itself — real form and, independently, complex form — run as a
// segment manoeuvre, so every solver including the exact propagator applies.
//
//   r3-fixed-base     v = ω = 0:                 (3.4)–(3.7) (+ critical/over-damped forms)
//   r3-straight-run   v = const, ω = 0:          (3.4)–(3.5) about (3.8)
//   r4-rolling        rolling k(ϑ/g) sin mt:      (4.3) corrected + (3.4) + (3.7)/(3.8)
//   r5-acceleration   v = v0 + jt, U = v/R = 0:   (5.5) (general start: (5.5) + (3.4))
//   r5-circulation    v, ω const, U = v/R = 0:    (5.36) + free motion; (5.20) when s = 0
//   r5-resonance      ω² = kr, s > 0:             (5.37) + free motion
#include "case_registry.hpp"
#include "problem_case.hpp"

#include "../reference/roitenberg_closed_forms.hpp"

#include <cmath>
#include <functional>
#include <sstream>

namespace gyro {

namespace {

using namespace roitenberg;
using constants::deg;

const std::vector<std::string> kStateNames = {"alpha", "beta", "gamma", "delta"};

std::vector<ParamSpec> gyro_params(double s = constants::roitenberg_s) {
  return {
      {"s", s, "1/s", "radial correction S/2H (2.13)", Domain::nonnegative},
      {"k", constants::roitenberg_k, "1/s", "pendulosity lP/2H (2.13)", Domain::positive},
      {"r", constants::roitenberg_r, "1/s", "spring stiffness over 2H (2.13)", Domain::positive},
      {"g", constants::roitenberg_g, "m/s^2", "gravity", Domain::positive},
  };
}

std::vector<ParamSpec> earth_params() {
  return {
      {"U", constants::roitenberg_U, "rad/s", "Earth rate", Domain::nonnegative},
      {"R", constants::roitenberg_R, "m", "Earth radius", Domain::positive},
      {"phi_deg", 45.0, "deg", "latitude", Domain::any},
      {"psi_deg", 30.0, "deg", "course (clockwise from north)", Domain::any},
  };
}

std::vector<ParamSpec> initial_params(double a, double b, double c, double d,
                                      const char* what = "initial") {
  const std::string w = what;
  return {
      {"alpha0", a, "rad", w + " alpha (pendulum, towards xi)", Domain::any},
      {"beta0", b, "rad", w + " beta (pendulum, towards eta)", Domain::any},
      {"gamma0", c, "rad", w + " gamma (gyro 3)", Domain::any},
      {"delta0", d, "rad", w + " delta (gyro 1)", Domain::any},
  };
}

std::vector<ParamSpec> time_params(double T, double n_out) {
  return {
      {"T", T, "s", "end time", Domain::positive},
      {"n_out", n_out, "", "number of output intervals on [0, T]", Domain::count},
  };
}

template <class... Lists>
std::vector<ParamSpec> join(Lists&&... lists) {
  std::vector<ParamSpec> all;
  (all.insert(all.end(), lists.begin(), lists.end()), ...);
  return all;
}

VerticalParams vertical(const ParamMap& v, bool with_earth) {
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

State4 initial(const ParamMap& v) {
  return {v.at("alpha0"), v.at("beta0"), v.at("gamma0"), v.at("delta0")};
}

std::vector<double> grid(const ParamMap& v) {
  return uniform_times(0.0, v.at("T"), static_cast<int>(v.at("n_out")));
}

// The case's run: (2.12) for the segment manoeuvre, in both forms, with a closed-form reference.
std::unique_ptr<CaseRun> vertical_run(const VerticalParams& p,
                                      std::shared_ptr<const SegmentManoeuvre> m, const State4& x0,
                                      std::vector<double> times,
                                      std::function<State4(double)> reference, double rate) {
  Problem<4> real = make_problem(p, m, x0, times, Form::real);
  Problem<4> cplx = make_problem(p, m, x0, times, Form::complex);
  return std::make_unique<ProblemCaseRun<4>>(kStateNames, std::move(real), std::move(cplx),
                                             std::move(reference), rate);
}

// A manoeuvre of one unbounded segment from t = 0 with speed v0 and course psi0.
std::shared_ptr<const SegmentManoeuvre> single_segment(const ManoeuvreSegment& seg, double v0, double psi0) {
  return std::make_shared<const SegmentManoeuvre>(0.0, v0, psi0, std::vector<ManoeuvreSegment>{seg});
}

double base_rate(const VerticalParams& p) { return std::sqrt(p.k * p.r) + p.s; }

class FunctionCase : public Case {
 public:
  using Builder = std::function<std::unique_ptr<CaseRun>(const ParamMap&)>;
  FunctionCase(CaseInfo info, std::vector<ParamSpec> params, Builder build)
      : info_(std::move(info)), params_(std::move(params)), build_(std::move(build)) {}
  CaseInfo info() const override { return info_; }
  std::vector<ParamSpec> params() const override { return params_; }
  std::unique_ptr<CaseRun> build(const ParamMap& v) const override { return build_(v); }

 private:
  CaseInfo info_;
  std::vector<ParamSpec> params_;
  Builder build_;
};

std::unique_ptr<CaseRun> straight(const ParamMap& v, double speed) {
  const VerticalParams p = vertical(v, true);
  const double psi = v.at("psi_deg") * deg;
  auto m = single_segment(ManoeuvreSegment{}, speed, psi);
  const State4 x0 = initial(v);
  return vertical_run(p, m, x0, grid(v),
                      [p, psi, speed, x0](double t) { return fixed_base_solution(p, psi, speed, x0, t); },
                      base_rate(p));
}

}  // namespace

void register_roitenberg_exact_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r3-fixed-base", "Gyro vertical on a fixed base: two decoupled damped oscillators",
               "Roitenberg (1943)", "§3", "(3.2)-(3.7)", CaseKind::exact,
               "closed form (3.4)-(3.5) about the speed deviations (3.7); critically and "
               "over-damped forms of the same solution where kr <= s^2/4"},
      join(gyro_params(), earth_params(), initial_params(1e-3, -5e-4, 2e-4, 0.0), time_params(1200, 240)),
      [](const ParamMap& v) { return straight(v, 0.0); }));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r3-straight-run", "Straight uniform run: the speed deviations (3.8)",
               "Roitenberg (1943)", "§3", "(3.4)-(3.5), (3.8)", CaseKind::exact,
               "closed form (3.4)-(3.5) about the speed deviations (3.8)"},
      join(gyro_params(), earth_params(), initial_params(1e-3, -5e-4, 2e-4, 0.0),
           std::vector<ParamSpec>{{"v", 10.0, "m/s", "ship speed", Domain::any}},
           time_params(1200, 240)),
      [](const ParamMap& v) { return straight(v, v.at("v")); }));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r4-rolling", "Rolling: forced oscillation by the orbital motion of the ship",
               "Roitenberg (1943)", "§4", "(4.1)-(4.3)", CaseKind::exact,
               "(4.3) with the corrected cos mt coefficient of delta, plus the free motion (3.4) "
               "about (3.7)/(3.8)"},
      join(gyro_params(), earth_params(), initial_params(0, 0, 0, 0),
           std::vector<ParamSpec>{
               {"v", 0.0, "m/s", "ship speed", Domain::any},
               {"roll_period", constants::roitenberg_roll_period, "s", "orbital (rolling) period 2 pi/m", Domain::positive},
               {"roll_amp", constants::roitenberg_roll_amplitude, "rad", "theta/g, horizontal orbital acceleration over g", Domain::any}},
           time_params(300, 600)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = vertical(v, true);
        const double psi = v.at("psi_deg") * deg, speed = v.at("v");
        const double m = 2 * std::numbers::pi / v.at("roll_period"), amp = v.at("roll_amp");
        if (p.s == 0 && std::abs(m * m - p.k * p.r) <= 1e-12 * p.k * p.r)
          throw CaseInputError("r4-rolling: rolling at the free frequency (m^2 = kr) with s = 0 is resonant; (4.3) does not exist");
        ManoeuvreSegment seg;
        seg.roll_freq = m;
        seg.roll_amp = amp;
        auto man = single_segment(seg, speed, psi);
        const State4 x0 = initial(v);
        return vertical_run(p, man, x0, grid(v),
                            [=](double t) { return rolling_solution(p, psi, speed, m, amp, x0, t); },
                            base_rate(p) + m);
      }));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r5-acceleration", "Straight run with constant acceleration",
               "Roitenberg (1943)", "§5a", "(5.1)-(5.5)", CaseKind::exact,
               "(5.5) about beta* = j/g plus the free motion (3.4) for a non-zero start; U and "
               "v/R dropped as in §5"},
      join(gyro_params(), initial_params(0, 0, 0, 0),
           std::vector<ParamSpec>{{"j", 0.05, "m/s^2", "acceleration dv/dt", Domain::any},
                                  {"v0", 0.0, "m/s", "speed at t = 0", Domain::any}},
           time_params(1200, 240)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = vertical(v, false);
        const double j = v.at("j");
        ManoeuvreSegment seg;
        seg.accel = j;
        auto man = single_segment(seg, v.at("v0"), 0.0);
        const State4 x0 = initial(v);
        return vertical_run(p, man, x0, grid(v),
                            [=](double t) { return acceleration_solution(p, j, x0, t); }, base_rate(p));
      }));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r5-circulation", "Steady circulation (constant speed and turn rate)",
               "Roitenberg (1943)", "§5b", "(5.14), (5.19)-(5.20), (5.36)", CaseKind::exact,
               "the steady solution (5.36) plus the free motion in the turning frame; equals "
               "(5.20) for s = 0 from rest; U and v/R dropped as in §5"},
      join(gyro_params(), initial_params(0, 0, 0, 0),
           std::vector<ParamSpec>{{"v", 10.0, "m/s", "ship speed", Domain::any},
                                  {"omega", 0.05, "rad/s", "turn rate", Domain::any}},
           time_params(1200, 480)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = vertical(v, false);
        const double speed = v.at("v"), w = v.at("omega");
        if (p.s == 0 && std::abs(w * w - p.k * p.r) <= 1e-12 * p.k * p.r)
          throw CaseInputError("r5-circulation: omega^2 = kr with s = 0 is resonant (5.35): the response grows without bound and (5.20) does not hold");
        ManoeuvreSegment seg;
        seg.turn_rate = w;
        auto man = single_segment(seg, speed, 0.0);
        const State4 x0 = initial(v);
        return vertical_run(p, man, x0, grid(v),
                            [=](double t) { return circulation_solution(p, speed, w, x0, t); },
                            base_rate(p) + std::abs(w));
      }));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r5-resonance", "Circulation at the free frequency, omega^2 = kr, with s > 0",
               "Roitenberg (1943)", "§5b", "(5.35)-(5.37)", CaseKind::exact,
               "(5.37), the finite value of (5.36) at resonance, plus the free motion of a start "
               "offset from it"},
      join(gyro_params(), initial_params(1e-4, 0, 0, 0, "offset from (5.37) of the initial"),
           std::vector<ParamSpec>{{"v", 10.0, "m/s", "ship speed", Domain::any},
                                  {"omega_sign", 1.0, "", "+1 or -1: omega = sign * sqrt(kr)", Domain::any}},
           time_params(2400, 480)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = vertical(v, false);
        if (!(p.s > 0)) throw CaseInputError("r5-resonance: needs s > 0 ((5.37) is finite only with radial correction)");
        const double sign = v.at("omega_sign");
        if (sign != 1 && sign != -1) throw CaseInputError("r5-resonance: omega_sign must be +1 or -1");
        const double speed = v.at("v"), w = sign * std::sqrt(p.k * p.r);
        ManoeuvreSegment seg;
        seg.turn_rate = w;
        auto man = single_segment(seg, speed, 0.0);
        State4 x0 = circulation_resonance(p.s, p.k, p.r, speed, w, p.g);
        const State4 off = initial(v);
        for (int i = 0; i < 4; ++i) x0[i] += off[i];
        return vertical_run(p, man, x0, grid(v),
                            [=](double t) { return circulation_solution(p, speed, w, x0, t); },
                            base_rate(p) + std::abs(w));
      }));
}

}  // namespace gyro
