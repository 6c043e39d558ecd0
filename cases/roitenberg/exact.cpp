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
#include "case_common.hpp"
#include "exact_claims.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <sstream>

namespace gyro {

using namespace rcases;

void register_roitenberg_exact_cases(CaseList& out) {
  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r3-fixed-base", "Gyro vertical on a fixed base: two decoupled damped oscillators", "Roitenberg (1943)",
               "§3", roitenberg_1943({cite::eqs(3, 2, 7)}), CaseKind::exact,
               "closed form (3.4)-(3.5) about the speed deviations (3.7); critically and "
               "over-damped forms of the same solution where kr <= s^2/4",
               kSystemPrecession},
      join(gyro_params(), earth_params(), initial_params(1e-3, -5e-4, 2e-4, 0.0), time_params(1200, 240)),
      [](const ParamMap& v) { return straight(v, 0.0); }, claims_fixed_base));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r3-straight-run", "Straight uniform run: the speed deviations (3.8)", "Roitenberg (1943)", "§3",
               roitenberg_1943({cite::eqs(3, 4, 5), cite::eq(3, 8)}), CaseKind::exact,
               "closed form (3.4)-(3.5) about the speed deviations (3.8)", kSystemPrecession},
      join(gyro_params(), earth_params(), initial_params(1e-3, -5e-4, 2e-4, 0.0),
           std::vector<ParamSpec>{{"v", 10.0, "m/s", "ship speed", Domain::any}}, time_params(1200, 240)),
      [](const ParamMap& v) { return straight(v, v.at("v")); }, claims_straight_run));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r4-rolling", "Rolling: forced oscillation by the orbital motion of the ship", "Roitenberg (1943)", "§4",
               roitenberg_1943({cite::eqs(4, 1, 3)}), CaseKind::exact,
               "(4.3) with the corrected cos mt coefficient of delta, plus the free motion (3.4) "
               "about (3.7)/(3.8)",
               kSystemPrecession},
      join(gyro_params(), earth_params(), initial_params(0, 0, 0, 0),
           std::vector<ParamSpec>{{"v", 0.0, "m/s", "ship speed", Domain::any},
                                  {"roll_period", constants::roitenberg_roll_period, "s",
                                   "orbital (rolling) period 2 pi/m", Domain::positive},
                                  {"roll_amp", constants::roitenberg_roll_amplitude, "rad",
                                   "theta/g, horizontal orbital acceleration over g", Domain::any}},
           time_params(300, 600)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = vertical(v, true);
        const double psi = v.at("psi_deg") * deg, speed = v.at("v");
        const double m = 2 * std::numbers::pi / v.at("roll_period"), amp = v.at("roll_amp");
        if (p.s == 0 && std::abs(m * m - p.k * p.r) <= 1e-12 * p.k * p.r)
          throw CaseInputError(
              "r4-rolling: rolling at the free frequency (m^2 = kr) with s = 0 is resonant; (4.3) does not exist");
        // Near the free frequency with little damping the particular part (4.3) and the free
        // motion nearly cancel: the reference's rounding error, measured against expm and dopri5
        // (which agree), is about 0.07 eps k^2 r^2/den with den = (m^2 - kr)^2 + m^2 s^2 (5e-9 at
        // a detuning of 1e-4 with s = 0).  Beyond k^2 r^2/den = 1e4 (an error near 1e-13) it is no
        // longer an exact reference for the 1e-12 check of expm, so the case refuses.
        {
          const double kr = p.k * p.r, den = (m * m - kr) * (m * m - kr) + m * m * p.s * p.s;
          if (!(kr * kr / den <= 1e4))
            throw CaseInputError(
                fmt::format("r4-rolling: rolling this close to the free frequency (m^2/kr - 1 = {:.3g}, s = {:g}) "
                            "leaves the closed form (4.3) + free motion with a rounding error near {:.1e} "
                            "(k^2 r^2/den = {:.3g} > 1e4): no exact reference",
                            m * m / kr - 1, p.s, 0.07 * 2.2e-16 * kr * kr / den, kr * kr / den));
        }
        ManoeuvreSegment seg;
        seg.roll_freq = m;
        seg.roll_amp = amp;
        auto man = single_segment(seg, speed, psi);
        const State4 x0 = initial(v);
        return vertical_run(
            p, man, x0, grid(v), [=](double t) { return rolling_solution(p, psi, speed, m, amp, x0, t); },
            base_rate(p) + m);
      },
      claims_rolling));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r5-acceleration", "Straight run with constant acceleration", "Roitenberg (1943)", "§5a",
               roitenberg_1943({cite::eqs(5, 1, 5)}), CaseKind::exact,
               "(5.5) about beta* = j/g plus the free motion (3.4) for a non-zero start; U and "
               "v/R dropped as in §5",
               kSystemPrecession},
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
        return vertical_run(
            p, man, x0, grid(v), [=](double t) { return acceleration_solution(p, j, x0, t); }, base_rate(p));
      },
      claims_acceleration));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r5-circulation", "Steady circulation (constant speed and turn rate)", "Roitenberg (1943)", "§5b",
               roitenberg_1943({cite::eq(5, 14), cite::eqs(5, 19, 20), cite::eq(5, 36)}), CaseKind::exact,
               "the steady solution (5.36) plus the free motion in the turning frame; equals "
               "(5.20) for s = 0 from rest; U and v/R dropped as in §5",
               kSystemPrecession},
      join(gyro_params(), initial_params(0, 0, 0, 0),
           std::vector<ParamSpec>{{"v", 10.0, "m/s", "ship speed", Domain::any},
                                  {"omega", 0.05, "rad/s", "turn rate", Domain::any}},
           time_params(1200, 480)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = vertical(v, false);
        const double speed = v.at("v"), w = v.at("omega");
        if (p.s == 0 && std::abs(w * w - p.k * p.r) <= 1e-12 * p.k * p.r)
          throw CaseInputError(
              "r5-circulation: omega^2 = kr with s = 0 is resonant (5.35): the response grows without bound and (5.20) "
              "does not hold");
        ManoeuvreSegment seg;
        seg.turn_rate = w;
        auto man = single_segment(seg, speed, 0.0);
        const State4 x0 = initial(v);
        return vertical_run(
            p, man, x0, grid(v), [=](double t) { return circulation_solution(p, speed, w, x0, t); },
            base_rate(p) + std::abs(w));
      },
      claims_circulation));

  out.push_back(std::make_unique<FunctionCase>(
      CaseInfo{"r5-resonance", "Circulation at the free frequency, omega^2 = kr, with s > 0", "Roitenberg (1943)",
               "§5b", roitenberg_1943({cite::eqs(5, 35, 37)}), CaseKind::exact,
               "(5.37), the finite value of (5.36) at resonance, plus the free motion of a start "
               "offset from it",
               kSystemPrecession},
      join(gyro_params(), initial_params(1e-4, 0, 0, 0, "offset from (5.37) of the initial"),
           std::vector<ParamSpec>{{"v", 10.0, "m/s", "ship speed", Domain::any},
                                  {"omega_sign", 1.0, "", "+1 or -1: omega = sign * sqrt(kr)", Domain::any}},
           time_params(2400, 480)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const VerticalParams p = vertical(v, false);
        if (!(p.s > 0))
          throw CaseInputError("r5-resonance: needs s > 0 ((5.37) is finite only with radial correction)");
        const double sign = v.at("omega_sign");
        if (sign != 1 && sign != -1) throw CaseInputError("r5-resonance: omega_sign must be +1 or -1");
        const double speed = v.at("v"), w = sign * std::sqrt(p.k * p.r);
        ManoeuvreSegment seg;
        seg.turn_rate = w;
        auto man = single_segment(seg, speed, 0.0);
        State4 x0 = circulation_resonance(p.s, p.k, p.r, speed, w, p.g);
        const State4 off = initial(v);
        for (int i = 0; i < 4; ++i) x0[i] += off[i];
        return vertical_run(
            p, man, x0, grid(v), [=](double t) { return circulation_solution(p, speed, w, x0, t); },
            base_rate(p) + std::abs(w));
      },
      claims_resonance));
}

}  // namespace gyro
