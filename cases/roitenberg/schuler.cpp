// Roitenberg (1943) §6: Schuler tuning kr = g/R, s = 0.  An invariant of the model, not an
// approximation: for ANY law of motion, started from (6.14), the pendulum stays on the true
// vertical (w ≡ 0, (6.13)) and the gyros follow the absolute velocity (6.14)–(6.16).
// (Within (2.12) the latitude is a constant, so the footnote's neglect of d(RU cos φ)/dt is
// exact here.)  Substituting w = 0 and θ of (6.14) into (6.3) with k/g = 1/(rR) gives zero
// residual for any v(t), ω(t) with v continuous — which is what the case measures.
//
//   r6-schuler   seeded random segment manoeuvre; reference (6.13)/(6.16)
#include "case_common.hpp"
#include "gyrobench/verify/random.hpp"
#include "gyrobench/verify/reference_solvers.hpp"
#include "schuler_forms.hpp"

#include "gyrobench/verify/claim_ladder.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <limits>
#include <random>

namespace gyro {

using namespace rcases;

namespace {

// Seeded random manoeuvre: segments of 200–2000 s, turn rates up to 0.02 rad/s (a third of
// them straight), speeds steered between 0 and 20 m/s by constant accelerations (v continuous,
// as (6.14) needs: a speed jump would need θ to jump).
SegmentManoeuvre random_manoeuvre(unsigned seed, int n, double T, double psi0) {
  LazyMt19937 rng(seed);  // std::mt19937's words, without twisting the 540 it never uses
  PortableUniform dur(200, 2000), turn(-0.02, 0.02), speed(0, 20), u(0, 1);
  std::vector<ManoeuvreSegment> segs;
  double v = speed(rng);
  const double v0 = v;
  for (int i = 0; i < n; ++i) {
    ManoeuvreSegment s;
    s.duration = i + 1 < n ? dur(rng) : INFINITY;
    s.turn_rate = u(rng) < 1.0 / 3 ? 0.0 : turn(rng);
    const double target = speed(rng);
    s.accel = std::isfinite(s.duration) ? (target - v) / s.duration : 0.0;
    if (std::isfinite(s.duration)) v = target;
    segs.push_back(s);
  }
  (void)T;
  return SegmentManoeuvre(0.0, v0, psi0, std::move(segs));
}

VerticalParams schuler_params(const ParamMap& v, double detune) {
  VerticalParams p;
  p.k = v.at("k");
  p.g = v.at("g");
  p.U = v.at("U");
  p.R = v.at("R");
  p.phi = v.at("phi_deg") * deg;
  p.s = 0;
  p.r = detune * p.g / (p.R * p.k);  // kr = detune * g/R; detune = 1 is Schuler tuning (6.6)
  return p;
}

// (6.16): γ = −(v + RU cos φ sin ψ)/(rR), δ = (U cos φ cos ψ)/r; pendulum α = β = 0 (6.13).
// `c` = U cos φ, given by a caller that evaluates the state at many instants.
// `sin_psi`, `cos_psi`: the course's, computed once for the outputs of a straight segment.
State4 schuler_state(const VerticalParams& p, double c, double v, double sin_psi, double cos_psi) {
  return {0.0, 0.0, -(v + p.R * c * sin_psi) / (p.r * p.R), c * cos_psi / p.r};
}
State4 schuler_state(const VerticalParams& p, double c, const InputSample& in) {
  return schuler_state(p, c, in.v, std::sin(in.psi), std::cos(in.psi));
}
State4 schuler_state(const VerticalParams& p, const InputSample& in) {
  return schuler_state(p, p.U * std::cos(p.phi), in);
}

struct Sweep {
  double max_pendulum = 0;  // max |w| over time and manoeuvres, rad
  double max_gyro_dev = 0;  // max |θ − (6.14)|, rad
};

Sweep sweep(const ParamMap& v, double detune, int manoeuvres) {
  Sweep out;
  const VerticalParams p = schuler_params(v, detune);
  const double T = v.at("T");
  for (int i = 0; i < manoeuvres; ++i) {
    auto m = std::make_shared<const SegmentManoeuvre>(
        random_manoeuvre(static_cast<unsigned>(v.at("seed")) + 1000u * static_cast<unsigned>(i),
                         static_cast<int>(v.at("segments")), T, v.at("psi_deg") * deg));
    const std::vector<double> times = uniform_times(0, T, 400);
    // The same start (6.14) for tuned and detuned runs: only the tuning differs.
    const State4 x0 = schuler_state(schuler_params(v, 1.0), m->at(0.0));
    const Problem<4> pr = make_problem(p, m, x0, times);
    const auto r = solve_reference<4>(ReferenceKind::exact, pr);
    if (r.status != SolveStatus::ok) throw FailureError("r6-schuler: expm failed: " + r.message);
    for (std::size_t k = 0; k < times.size(); ++k) {
      const State4 ref = schuler_state(p, m->at(times[k]));
      out.max_pendulum = std::max(out.max_pendulum, std::hypot(r.states[k][ALPHA], r.states[k][BETA]));
      out.max_gyro_dev =
          std::max(out.max_gyro_dev, std::hypot(r.states[k][GAMMA] - ref[GAMMA], r.states[k][DELTA] - ref[DELTA]));
    }
  }
  return out;
}

// A seeded smooth manoeuvre: speed and turn rate are sums of three sinusoids (periods 10–60
// min), the course their exact integral (6.4).  A general callable input: expm does not apply.
SmoothManoeuvre smooth_manoeuvre(unsigned seed, double psi0) {
  std::mt19937 rng(seed);
  PortableUniform per(600, 3600), ph(0, 2 * std::numbers::pi), amp(0.5, 1.0);
  struct Term {
    double a, w, c;
  };
  std::array<Term, 3> vt, wt;
  for (auto& t : vt) t = {2.0 * amp(rng), 2 * std::numbers::pi / per(rng), ph(rng)};
  for (auto& t : wt) t = {0.004 * amp(rng), 2 * std::numbers::pi / per(rng), ph(rng)};
  return [=](double t) {
    InputSample in;
    in.v = 10;
    in.psi = psi0;
    for (const auto& x : vt) {
      in.v += x.a * std::sin(x.w * t + x.c);
      in.v_dot += x.a * x.w * std::cos(x.w * t + x.c);
      in.v_ddot -= x.a * x.w * x.w * std::sin(x.w * t + x.c);
    }
    for (const auto& x : wt) {
      in.omega += x.a * std::sin(x.w * t + x.c);
      in.omega_dot += x.a * x.w * std::cos(x.w * t + x.c);
      // ψ = ψ0 − ∫0^t ω  (6.4)
      in.psi -= x.a / x.w * (std::cos(x.c) - std::cos(x.w * t + x.c));
    }
    return in;
  };
}

std::vector<ClaimRecord> schuler_claims(const ParamMap& v) {
  std::vector<ClaimRecord> out;
  const int n = 20;
  const Sweep tuned = sweep(v, 1.0, n);
  const Sweep detuned = sweep(v, 1.2, n);
  // Rounding of ~400 exact propagation steps on states of size ~3e-2 rad: 1e-12 rad.
  out.push_back(
      check_claim({.claim = "pendulum-on-vertical",
                   .source = roitenberg_1943({cite::eq(6, 13)}),
                   .statement = "(6.13): with kr = g/R, s = 0 the pendulum stays on the true vertical for any motion",
                   .truth = "expm (exact for segment manoeuvres), 20 seeded random manoeuvres from (6.14)"},
                  {.printed = "w = 0 for any law of motion",
                   .measured = tuned.max_pendulum,
                   .bound = 1e-12,
                   .computed = fmt::format("max |w| = {:.2e} rad over {} manoeuvres", tuned.max_pendulum, n)}));
  out.push_back(check_claim({.claim = "gyros-follow-velocity",
                             .source = roitenberg_1943({cite::eqs(6, 14, 16)}),
                             .statement = "(6.14)-(6.16): the gyros follow the absolute velocity",
                             .truth = "expm, the same 20 manoeuvres"},
                            {.printed = "theta = -(v - iRU cos phi e^{i psi})/(rR)",
                             .measured = tuned.max_gyro_dev,
                             .bound = 1e-12,
                             .computed = fmt::format("max |theta - (6.14)| = {:.2e} rad", tuned.max_gyro_dev)}));
  {
    // "Measurably": a million times the tuned bound; the invariant test can fail.
    ClaimRecord c =
        observation_claim({.claim = "detuned-control",
                           .statement = "control: detuned by 20% (kr = 1.2 g/R) the same manoeuvres move the pendulum",
                           .truth = "expm, the same 20 manoeuvres and starts"},
                          {.measured = detuned.max_pendulum,
                           .bound = 1e-6,
                           .computed = fmt::format("max |w| = {:.2e} rad = {:.2f} arcmin", detuned.max_pendulum,
                                                   detuned.max_pendulum / constants::arcmin),
                           .at_least = true});
    c.detail = c.computed;
    out.push_back(c);
  }
  {
    // The invariant along smooth manoeuvres, by every adaptive solver at rtol 1e-10.
    const VerticalParams p = schuler_params(v, 1.0);
    const std::vector<double> times = uniform_times(0, v.at("T"), 200);
    double worst = 0, scale = 0;
    std::string who;
    std::vector<ClaimSolverFailure> failures;
    for (int i = 0; i < 5; ++i) {
      const SmoothManoeuvre m =
          smooth_manoeuvre(static_cast<unsigned>(v.at("seed")) + 77u * static_cast<unsigned>(i), v.at("psi_deg") * deg);
      const State4 x0 = schuler_state(p, m(0.0));
      const Problem<4> pr = make_problem(p, m, x0, times);
      for (double t : times) scale = std::max(scale, std::abs(schuler_state(p, m(t))[GAMMA]));
      for (const Solver* solver : adaptive_panel()) {
        const Solver& info = *solver;
        SolverOptions o;
        o.rtol = 1e-10;
        o.atol = 1e-10 * scale;
        const auto r = solve<4>(info, pr, o);
        if (r.status != SolveStatus::ok) {
          failures.push_back({info.id, fmt::format("manoeuvre {}: {}", i + 1, r.message.c_str())});
          continue;
        }
        for (const auto& x : r.states) {
          const double w = std::hypot(x[ALPHA], x[BETA]);
          if (w > worst) {
            worst = w;
            who = info.id;
          }
        }
      }
    }
    // The adaptive rule of verify.hpp: 1e-8 relative to the state's scale.
    ClaimRecord c = check_claim(
        {.claim = "pendulum-on-vertical-smooth",
         .source = roitenberg_1943({cite::eq(6, 13)}),
         .statement = "(6.13) along smooth manoeuvres (speed and turn rate sums of sinusoids), every adaptive solver",
         .truth = "the adaptive solvers at rtol 1e-10, atol 1e-10 x the gyro scale, 5 seeded manoeuvres"},
        {.printed = "w = 0 for any law of motion (smooth manoeuvres)",
         .measured = worst / scale,
         .bound = 1e-8,
         .computed = fmt::format("max |w| = {:.1e} rad at rtol 1e-10", worst)});
    c.detail =
        fmt::format("max |w| = {:.2e} rad ({:.1e} of the gyro scale), worst solver ", worst, worst / scale) + who;
    c.solver_failures = std::move(failures);
    if (!c.solver_failures.empty())
      c.detail += fmt::format("; {} solves failed (not counted)", c.solver_failures.size());
    out.push_back(c);
  }
  {
    // Footnote to §6: v_N = 30 knots "i.e. 45 m/s" gives v_N U sin φ = 1e-4 g ↔ 0.3'.
    const double U = constants::roitenberg_U, g = constants::roitenberg_g;
    const double printed_ms = 45.0, knots_ms = 30 * constants::knot;
    const double acc_printed = printed_ms * U / g, acc_knots = knots_ms * U / g;
    // The printed 1e-4 g by rule (b) against the acceleration with the printed 45 m/s.
    ClaimRecord c = number_claim(
        {.claim = "footnote-30-knots",
         .source = roitenberg_1943({cite::sec(6, "footnote")}),
         .statement = "§6 footnote: v_N = 30 knots = 45 m/s gives 1e-4 g, a plumb deflection of 0.3'",
         .truth = "v_N U sin(phi)/g at sin(phi) = 1, U = 7.3e-5 1/s, with the printed 45 m/s"},
        {.printed = "1e-4",
         .computed = acc_printed,
         .unit = " g",
         .detail = fmt::format("with 45 m/s: {:.2e} g ({:.2f}')", acc_printed, acc_printed / constants::arcmin) +
                   fmt::format("; 30 knots is {:.2f} m/s", knots_ms) +
                   fmt::format(", giving {:.2e} g ({:.2f}'): the conversion, not the result, is wrong (15 m/s read "
                               "as 45?)",
                               acc_knots, acc_knots / constants::arcmin)});
    c.printed = "30 knots = 45 m/s; 1e-4 g, 0.3'";
    c.computed = fmt::format("30 knots = {:.2f} m/s; {:.2e} g", knots_ms, acc_knots) +
                 fmt::format(" ({:.2f}')", acc_knots / constants::arcmin);
    // The verdict is rule (b)'s; the status says what is wrong: the printed conversion.
    if (!claim_holds(c)) c.status = ClaimStatus::erratum;
    out.push_back(c);
  }
  {
    // §6: the Schuler period T = 2π sqrt(R/g) = 84.4 min with the paper's sqrt(gR) and g.
    const double T = 2 * std::numbers::pi * constants::roitenberg_R / constants::roitenberg_sqrt_gR / 60;
    out.push_back(number_claim({.claim = "schuler-period",
                                .source = roitenberg_1943({cite::sec(6)}),
                                .statement = "the Schuler period is T = 84.4 min",
                                .truth = "2 pi sqrt(R/g), sqrt(gR) = 7904.46 m/s, g = 9.81 m/s^2"},
                               {.printed = "84.4", .computed = T, .unit = " min"}));
  }
  for (auto& c : schuler_form_claims(static_cast<unsigned>(v.at("seed")), 50)) out.push_back(std::move(c));
  return out;
}

// The pendulum deviation |w|(t) along the case's manoeuvre, tuned and detuned by 20%.
std::vector<Figure> schuler_figures(const ParamMap& v) {
  Figure f;
  f.name = "invariant";
  f.title = "Schuler tuning: pendulum deviation along a random manoeuvre (expm)";
  f.xlabel = "t [s]";
  f.ylabel = "|w| = |alpha + i beta| [rad]";
  f.logy = true;
  auto m = std::make_shared<const SegmentManoeuvre>(random_manoeuvre(
      static_cast<unsigned>(v.at("seed")), static_cast<int>(v.at("segments")), v.at("T"), v.at("psi_deg") * deg));
  const std::vector<double> times = uniform_times(0, v.at("T"), 400);
  const State4 x0 = schuler_state(schuler_params(v, 1.0), m->at(0.0));
  for (double detune : {1.0, 1.2}) {
    const auto r = solve_reference<4>(ReferenceKind::exact, make_problem(schuler_params(v, detune), m, x0, times));
    if (r.status != SolveStatus::ok) throw FailureError("r6-schuler figure: " + r.message);
    Series s;
    s.label = detune == 1.0 ? "kr = g/R (tuned)" : "kr = 1.2 g/R (detuned)";
    for (std::size_t i = 1; i < times.size(); ++i) {
      s.x.push_back(times[i]);
      // |w| below 1e-18 rad is rounding of exact zeros: shown at the floor of the log axis.
      s.y.push_back(std::max(std::hypot(r.states[i][ALPHA], r.states[i][BETA]), 1e-18));
    }
    f.series.push_back(std::move(s));
  }
  return {f};
}

// What the paper states of r6-schuler and gyrobench does not measure, each with the
// reason: the audit lists them beside the measured claims (status "not measured").
std::vector<UnmeasuredStatement> r6_schuler_unmeasured() { return {}; }

}  // namespace

void register_roitenberg_schuler_cases(CaseList& out) {
  auto params = join(
      std::vector<ParamSpec>{
          {"k", constants::roitenberg_k, "1/s", "pendulosity lP/2H; r = g/(kR) (Schuler tuning)", Domain::positive},
          {"g", constants::roitenberg_g, "m/s^2", "gravity", Domain::positive}},
      earth_params(),
      std::vector<ParamSpec>{{"detune", 1.0, "", "kr = detune * g/R (1: Schuler tuning)", Domain::positive},
                             {"seed", 1.0, "", "seed of the random manoeuvre", Domain::count, 1e9},
                             {"segments", 10.0, "", "number of manoeuvre segments", Domain::count, 1000}},
      time_params(20000, 400));
  out.push_back(with_unmeasured(
      std::make_unique<FunctionCase>(
          CaseInfo{"r6-schuler", "Schuler tuning: the pendulum on the true vertical for any motion",
                   "Roitenberg (1943)", "§6", roitenberg_1943({cite::eq(6, 6), cite::eqs(6, 13, 16)}),
                   CaseKind::invariant,
                   "(6.13) alpha = beta = 0 and the gyros of (6.16), along a seeded random segment "
                   "manoeuvre started from (6.14); exact only for detune = 1",
                   kSystemPrecession},
          params,
          [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
            const double detune = v.at("detune");
            const VerticalParams p = schuler_params(v, detune);
            auto m = std::make_shared<const SegmentManoeuvre>(random_manoeuvre(static_cast<unsigned>(v.at("seed")),
                                                                               static_cast<int>(v.at("segments")),
                                                                               v.at("T"), v.at("psi_deg") * deg));
            const State4 x0 = schuler_state(schuler_params(v, 1.0), m->at(0.0));
            double wmax = 0;
            for (const auto& s : m->segments()) wmax = std::max(wmax, std::abs(s.turn_rate));
            const double c = p.U * std::cos(p.phi);
            // The reference at every output in one walk along the segments, the speed and the
            // course a chunk at a time on the stack, the course's sine and cosine once for the
            // outputs of a straight segment (its course is one number): the same bits as one
            // evaluation per output, at a Monte Carlo sample's share of the cost.
            auto batch = [p, m, c](const std::vector<double>& ts) {
              std::vector<State4> ref(ts.size());
              constexpr std::size_t kChunk = 64;
              std::array<double, kChunk> speed, course;
              double psi = std::numeric_limits<double>::quiet_NaN(), sin_psi = 0, cos_psi = 0;
              for (std::size_t k = 0; k < ts.size(); k += kChunk) {
                const std::size_t n = std::min(kChunk, ts.size() - k);
                m->speed_course_sorted(ts.data() + k, n, speed.data(), course.data());
                for (std::size_t i = 0; i < n; ++i) {
                  if (!(course[i] == psi)) {
                    psi = course[i];
                    sin_psi = std::sin(psi);
                    cos_psi = std::cos(psi);
                  }
                  ref[k + i] = schuler_state(p, c, speed[i], sin_psi, cos_psi);
                }
              }
              return ref;
            };
            return vertical_run(
                p, m, x0, grid(v), [p, m, c](double t) { return schuler_state(p, c, m->at(t)); },
                std::sqrt(p.k * p.r) + wmax, batch);
          },
          schuler_claims, schuler_figures),
      r6_schuler_unmeasured()));
}

}  // namespace gyro
