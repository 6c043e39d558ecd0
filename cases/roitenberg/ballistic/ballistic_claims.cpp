// Roitenberg (1943) §7–§8: the r7 claims on the model itself (see ballistic_claims.hpp).
#include "ballistic_claims.hpp"
#include "gyrobench/verify/random.hpp"

#include <fmt/format.h>
#include "cases/roitenberg/case_common.hpp"
#include "gyrobench/cases/roitenberg.hpp"
#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/models/geographic_model.hpp"
#include "gyrobench/models/roitenberg_table1.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include <algorithm>
#include <cstdio>
#include <random>
#include <string_view>

namespace gyro::ballistic_case {

using namespace rcases;

// ---- the bound: no admissible manoeuvre exceeds W_m(∞) ---------------------------------------
// max_t |W(t)| by the Duhamel sum (7.19) (verified against every solver in this case) at the
// legs' ends and on a grid between them.
namespace {

double max_deviation(const Setup& s, const VelocityHistory& h, double T) {
  double m = 0;
  std::vector<double> ts;
  for (const auto& l : h.legs()) ts.push_back(l.t_start);
  for (int i = 0; i <= 200; ++i) ts.push_back(T * i / 200);
  for (double t : ts) m = std::max(m, std::abs(duhamel(s, h, t)[0]));
  return m;
}

}  // namespace

ClaimRecord bound_claim(const Setup& s, unsigned seed) {
  std::mt19937 rng(seed);
  const double half = std::numbers::pi / s.wc.q, Wm = worst_case_deviation(s.bp, s.vm);
  const double T = 12 * half;
  double best = 0;
  std::string best_kind;
  auto consider = [&](const VelocityHistory& h, const char* kind) {
    const double r = max_deviation(s, h, T) / Wm;
    if (r > best) {
      best = r;
      best_kind = kind;
    }
  };
  PortableUniform u(0, 1);
  // Bang-bang: full speed, random switching instants and random directions (any direction is
  // admissible, not only a line).
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Leg> legs;
    double t = 0;
    while (t < T) {
      const cplx v = std::polar(s.vm, 2 * std::numbers::pi * u(rng));
      legs.push_back({t, v.real(), v.imag(), 0, 0});
      t += half * (0.2 + 1.6 * u(rng));
    }
    consider(VelocityHistory(legs), "random bang-bang");
  }
  // Smooth: speed and heading varying smoothly (sampled every 30 s, a fortieth of a free
  // period), |v| <= v_m.
  for (int trial = 0; trial < 20; ++trial) {
    const double w1 = (0.5 + u(rng)) / half, w2 = (0.5 + u(rng)) / half, p1 = 6 * u(rng), p2 = 6 * u(rng);
    std::vector<Leg> legs;
    for (double t = 0; t < T; t += 30) {
      const cplx v = std::polar(s.vm * (0.6 + 0.4 * std::sin(w2 * t + p2)), 3 * std::sin(w1 * t + p1));
      legs.push_back({t, v.real(), v.imag(), 0, 0});
    }
    consider(VelocityHistory(legs), "smooth random");
  }
  // A local optimiser over the switching instants of an 8-switch bang-bang on one line,
  // maximising |W(T)|, from random starts: it should approach W_m(∞) from below.
  const cplx dir = std::polar(1.0, s.chi);
  auto eval = [&](const std::vector<double>& sw) {
    std::vector<double> ts = sw;
    std::sort(ts.begin(), ts.end());
    std::vector<Leg> legs{{0.0, s.vm * dir.real(), s.vm * dir.imag(), 0, 0}};
    double sign = 1;
    for (double t : ts) {
      if (!(t > legs.back().t_start) || !(t < T)) continue;
      sign = -sign;
      legs.push_back({t, sign * s.vm * dir.real(), sign * s.vm * dir.imag(), 0, 0});
    }
    const VelocityHistory h(legs);
    return std::abs(duhamel(s, h, T)[0]);
  };
  double opt_best = 0;
  for (int start = 0; start < 4; ++start) {
    std::vector<double> sw(8);
    for (auto& x : sw) x = T * u(rng);
    double f = eval(sw), step = half;
    while (step > 1e-2) {
      bool improved = false;
      for (auto& x : sw)
        for (double d : {step, -step}) {
          const double old = x;
          x = std::clamp(old + d, 1e-6, T - 1e-6);
          const double g = eval(sw);
          if (g > f) {
            f = g;
            improved = true;
          } else
            x = old;
        }
      if (!improved) step *= 0.5;
    }
    opt_best = std::max(opt_best, f / Wm);
  }
  if (opt_best > best) {
    best = opt_best;
    best_kind = "optimised switching";
  }
  // The optimiser approaches the bound from below; above it by more than rounding is a finding.
  ClaimRecord c = check_claim(
      {.claim = "bound",
       .source = roitenberg_1943({cite::eqs(7, 27, 38)}),
       .statement = "no admissible manoeuvre (|v_E + i v_N| <= v_m) exceeds W_m(inf)",
       .truth = "max_t |W| by (7.19) over 60 random bang-bang, 20 smooth random and 4 optimised 8-switch manoeuvres"},
      {.printed = "|W| <= W_m(inf)",
       .measured = best,
       .bound = 1 + 1e-12,
       .computed = fmt::format("largest |W| / W_m(inf) = {:.6f}", best) + " (" + best_kind + ")" +
                   fmt::format("; the optimiser reached {:.6f}", opt_best)});
  c.detail = c.computed;
  return c;
}

// ---- (7.19) for smooth f, and (7.2)–(7.6): geographic against track axes -----------------------
// Composite 5-point Gauss–Legendre on [0, t]: ∫ kernel(t − τ) f(τ) dτ, 4000 panels (error far
// below the integrator's 1e-12).
namespace {

std::array<cplx, 2> duhamel_quadrature(const Ballistic& b, const std::function<cplx(double)>& f, double t) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  const int panels = 4000;
  const double h = t / panels;
  cplx W = 0, Th = 0;
  for (int i = 0; i < panels; ++i)
    for (int j = 0; j < 5; ++j) {
      const double tau = h * (i + 0.5 + 0.5 * x[j]);
      const cplx fv = f(tau);
      W += 0.5 * h * w[j] * kernel_W(b, t - tau) * fv;
      Th += 0.5 * h * w[j] * kernel_Theta(b, t - tau) * fv;
    }
  return {W, Th};
}

}  // namespace

ClaimRecord duhamel_smooth_claim(const Setup& s, unsigned seed) {
  std::mt19937 rng(seed);
  PortableUniform u(0, 1);
  const double period = 2 * std::numbers::pi / s.wc.q, T = 2 * period;
  double worst = 0;
  for (int trial = 0; trial < 4; ++trial) {
    // f = Σ c_j e^{i(w_j t + p_j)}: v = v0 + Σ c_j (e^{i(w_j t + p_j)} − e^{i p_j}) / (i w_j).
    std::array<double, 3> c, wj, pj;
    for (int j = 0; j < 3; ++j) {
      c[j] = 2e-3 * (0.5 + u(rng));
      wj[j] = (0.3 + 3 * u(rng)) * s.wc.q;
      pj[j] = 2 * std::numbers::pi * u(rng);
    }
    const cplx v0 = std::polar(s.vm, 2 * std::numbers::pi * u(rng));
    auto f = [=](double t) {
      cplx r = 0;
      for (int j = 0; j < 3; ++j) r += c[j] * std::exp(cplx{0, wj[j] * t + pj[j]});
      return r;
    };
    auto vel = [=](double t) {
      cplx r = v0;
      for (int j = 0; j < 3; ++j)
        r += c[j] * (std::exp(cplx{0, wj[j] * t + pj[j]}) - std::exp(cplx{0, pj[j]})) / cplx{0, wj[j]};
      return r;
    };
    const std::vector<double> times = uniform_times(0, T, 8);
    const Problem<4> pr = make_geographic_problem(
        s.gp,
        [=](double t, double) {
          return std::array<cplx, 2>{vel(t), f(t)};
        },
        no_deviation_state(s.gp, v0), times);
    SolverOptions o;
    o.rtol = 1e-12;
    o.atol = 1e-16;
    const auto r = solve_reference<4>(ReferenceKind::tight, pr, o);
    if (r.status != SolveStatus::ok) throw FailureError("r7-worst-case: " + r.message);
    double m = 0, e = 0;
    for (std::size_t k = 1; k < times.size(); ++k) {
      const auto num = ballistic_deviation(s.gp, r.states[k], vel(times[k]));
      const auto quad = duhamel_quadrature(s.bp, f, times[k]);
      m = std::max({m, std::abs(quad[0]), std::abs(quad[1])});
      e = std::max({e, std::abs(num[0] - quad[0]), std::abs(num[1] - quad[1])});
    }
    worst = std::max(worst, e / m);
  }
  // fehlberg78 at rtol 1e-12 over two free periods: a global error of ~1e-11; 1e-9 bounds it.
  return check_claim(
      {.claim = "duhamel-smooth",
       .source = roitenberg_1943({cite::eq(7, 19)}),
       .statement = "(7.19) solves (7.16) for arbitrary f(t)",
       .truth =
           "(7.7) by fehlberg78 at rtol 1e-12, 4 seeded smooth random f, against (7.19) by Gauss-Legendre quadrature"},
      {.printed = "(7.19)",
       .measured = worst,
       .bound = 1e-9,
       .computed = fmt::format("max |W, Theta difference| / max |W, Theta| = {:.1e}", worst)});
}

ClaimRecord track_geographic_claim(const Setup& s, unsigned seed) {
  std::mt19937 rng(seed);
  PortableUniform u(0, 1);
  VerticalParams p;
  p.s = s.bp.s;
  p.k = s.bp.k;
  p.r = s.bp.r;
  p.g = s.gp.g;
  p.R = s.gp.R;
  p.U = s.gp.U;
  p.phi = s.gp.phi;
  std::vector<ManoeuvreSegment> segs;
  double v = 5 + 10 * u(rng);
  for (int i = 0; i < 6; ++i) {
    ManoeuvreSegment sg;
    sg.duration = i < 5 ? 200 + 600 * u(rng) : INFINITY;
    sg.turn_rate = u(rng) < 0.3 ? 0.0 : 0.01 * (2 * u(rng) - 1);
    const double target = 2 + 16 * u(rng);
    sg.accel = std::isfinite(sg.duration) ? (target - v) / sg.duration : 0.0;
    if (std::isfinite(sg.duration)) v = target;
    segs.push_back(sg);
  }
  auto m = std::make_shared<const SegmentManoeuvre>(0.0, 5 + 10 * u(rng), 2 * std::numbers::pi * u(rng), segs);
  const double T = 4000;
  const std::vector<double> times = uniform_times(0, T, 80);
  const State4 x0{2e-4, -1e-4, 3e-4, 1e-4};
  const auto tr = solve_reference<4>(ReferenceKind::exact, make_problem(p, m, x0, times));
  // (7.2)–(7.6): w = w1 e^{iψ}, θ = θ1 e^{iψ}, i v = (v_E + i v_N) e^{iψ}.
  // The inputs of the piece being integrated, also at its end points (mid: inside the piece).
  auto vf = [m](double t, double mid) {
    const InputSample in = std::isnan(mid) ? m->at(t) : m->at(t, mid);
    const cplx e = std::exp(cplx{0, -in.psi});
    return std::array<cplx, 2>{cplx{0, 1} * in.v * e, cplx{0, 1} * (in.v_dot + cplx{0, 1} * in.v * in.omega) * e};
  };
  const cplx e0 = std::exp(cplx{0, -m->at(0).psi});
  const cplx w0 = cplx{x0[0], x0[1]} * e0, th0 = cplx{x0[2], x0[3]} * e0;
  SolverOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-16;
  Problem<4> gp =
      make_geographic_problem(s.gp, vf, {w0.real(), w0.imag(), th0.real(), th0.imag()}, times, m->boundaries());
  const auto geo = solve_reference<4>(ReferenceKind::tight, gp, o);
  if (tr.status != SolveStatus::ok || geo.status != SolveStatus::ok)
    throw FailureError("r7-worst-case: track/geographic solve failed");
  double e = 0, mx = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const cplx rot = std::exp(cplx{0, -m->at(times[k]).psi});
    const cplx w1 = cplx{tr.states[k][0], tr.states[k][1]} * rot, th1 = cplx{tr.states[k][2], tr.states[k][3]} * rot;
    e = std::max({e, std::abs(w1 - cplx{geo.states[k][0], geo.states[k][1]}),
                  std::abs(th1 - cplx{geo.states[k][2], geo.states[k][3]})});
    mx = std::max({mx, std::abs(w1), std::abs(th1)});
  }
  return check_claim(
      {.claim = "track-geographic",
       .source = roitenberg_1943({cite::eqs(7, 2, 8)}),
       .statement = "(7.7) in geographic axes is (7.1) in track axes rotated by psi",
       .truth = "a seeded random turning, accelerating manoeuvre: (2.12) by expm, (7.7) by fehlberg78 at rtol 1e-12"},
      {.printed = "w = w1 e^{i psi}, theta = theta1 e^{i psi}",
       .measured = e / mx,
       .bound = 1e-9,
       .computed = fmt::format("max difference / max |state| = {:.1e}", e / mx)});
}

// (7.15): with s = 0 and Schuler tuning kr = nu^2 (7.13) the speed deviations (7.9) become
// w* = 0, theta* = i (V_E + i v_N)/(rR), and the vertical stays there for any motion: (7.14)'s
// right sides vanish.  Measured on (7.7) itself (k = r = nu), from that state, along a seeded
// history of accelerating legs and instantaneous velocity changes (where theta1 jumps by
// i (k/g) dv = i dv/(rR) at kr = g/R, as theta* does), by expm.
ClaimRecord equilibrium_715_claim(const Setup& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Leg> legs;
  double t = 0;
  for (int i = 0; i < 8; ++i, t += 300 + 900 * u(rng))
    legs.push_back({t, 15 * (2 * u(rng) - 1), 15 * (2 * u(rng) - 1), 0.01 * (2 * u(rng) - 1), 0.01 * (2 * u(rng) - 1)});
  const VelocityHistory h(legs);
  const std::vector<double> times = uniform_times(0, t, 200);
  // The largest departure from (7.15)'s state over the history, over |theta*|, with k = r =
  // tuning * nu (tuning 1: Schuler); and how far (7.9) at s = 0 is from (7.15) as printed.
  auto departure = [&](double tuning, double* printed_gap) {
    GeographicParams p = s.gp;
    p.s = 0;
    p.k = p.r = tuning * std::sqrt(p.g / p.R);  // kr = tuning^2 nu^2 (7.13)
    const auto sol = solve_reference<4>(ReferenceKind::exact,
                                        make_geographic_problem(p, h, no_deviation_state(p, h.velocity(0)), times));
    if (sol.status != SolveStatus::ok) throw FailureError("r7-worst-case: (7.15)'s solve failed: " + sol.message);
    double dev = 0, scale = 0, gap = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const State<4> eq = no_deviation_state(p, h.velocity(times[k]));
      // (7.15) as printed: w* = 0, theta* = i (V_E + i v_N)/(rR), V_E = v_E + R U cos phi.
      const cplx th = cplx{0, 1} * (h.velocity(times[k]) + p.R * p.U * std::cos(p.phi)) / (p.r * p.R);
      gap = std::max({gap, std::abs(eq[0]), std::abs(eq[1]), std::abs(cplx{eq[2], eq[3]} - th)});
      for (int i = 0; i < 4; ++i) dev = std::max(dev, std::abs(sol.states[k][i] - eq[i]));
      scale = std::max(scale, std::abs(th));
    }
    if (printed_gap) *printed_gap = gap / scale;
    return dev / scale;
  };
  double gap = 0;
  const double dev = departure(1.0, &gap), detuned = departure(1.1, nullptr);
  // expm is exact to rounding on these pieces (1e-12 of the state, its own accuracy rule).
  ClaimRecord c = check_claim(
      {.claim = "equilibrium-7.15",
       .source = roitenberg_1943({cite::eq(7, 15)}),
       .statement = "with s = 0 and Schuler tuning, w* = 0 and theta* = i(V_E + iV_N)/(rR), kept for any motion",
       .truth = "(7.7) by expm from that state, 8 seeded legs with accelerations and velocity jumps"},
      {.printed = "w* = 0, theta* = i(V_E + iV_N)/(rR)",
       .measured = std::max(dev, gap),
       .bound = 1e-12,
       .computed = fmt::format("max |state - (7.15)| / |theta*| = {:.1e} over {:.0f} s; (7.9) at s = 0 against "
                               "(7.15): {:.1e}; control at kr = 1.21 nu^2: {:.1e}",
                               dev, t, gap, detuned)});
  c.detail = c.computed + fmt::format(" (bound {:.0e})", *c.bound);
  return c;
}

}  // namespace gyro::ballistic_case
