// gyrobench study: one case file's deviations, the §7 bound beside them, and every solver's work
// against the error it reaches (see study.hpp).
#include "gyrobench/sweeps/study.hpp"
#include "gyrobench/sweeps/timing.hpp"

#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/geographic_model.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/metrics.hpp"
#include "gyrobench/verify/reference_solvers.hpp"
#include "gyrobench/verify/verify.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <ctime>
#include <stdexcept>

namespace gyro {

namespace {

using cplx = std::complex<double>;
using constants::arcmin;

struct Circle {
  double x = 0, y = 0, r = -1;
  bool holds(const std::array<double, 2>& p) const {
    return r >= 0 && std::hypot(p[0] - x, p[1] - y) <= r * (1 + 1e-12) + 1e-300;
  }
};

Circle circle_of(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * std::hypot(a[0] - b[0], a[1] - b[1])};
}

Circle circle_of(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
  const double bx = b[0] - a[0], by = b[1] - a[1], cx = c[0] - a[0], cy = c[1] - a[1];
  const double d = 2 * (bx * cy - by * cx);
  if (std::abs(d) < 1e-300) {  // collinear: the circle on the farthest pair
    Circle best = circle_of(a, b);
    for (const Circle& k : {circle_of(a, c), circle_of(b, c)})
      if (k.r > best.r) best = k;
    return best;
  }
  const double ux = (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / d;
  const double uy = (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / d;
  return {a[0] + ux, a[1] + uy, std::hypot(ux, uy)};
}

// Median CPU time of one solve (time_calls, at the study's batches and repetitions).
Timing time_solves(const CaseRun& run, const Solver& solver, const SolverOptions& o, const StudyOptions& opt) {
  return time_calls([&] { run.solve_only(solver, o, nullptr); }, opt.repetitions, opt.min_batch_seconds);
}

// The velocity v_E + i v_N of Roitenberg's track inputs: i v e^{−iψ} (7.2)–(7.6).
cplx velocity(const InputSample& in) { return cplx{0, 1} * in.v * std::exp(cplx{0, -in.psi}); }

// The track's velocities, every segment sampled at 33 points (speed and course are linear in a
// segment, so the velocity traces an arc between its samples, not a chord), up to t_end.
std::vector<std::array<double, 2>> track_velocities(const SegmentManoeuvre& m, double t_end) {
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < m.segments().size(); ++i) {
    const double a = m.segment_start(i);
    if (a >= t_end) break;
    const double b = std::min(t_end, a + m.segments()[i].duration), mid = 0.5 * (a + b);
    for (int k = 0; k <= 32; ++k) {
      const cplx v = velocity(m.at(a + (b - a) * k / 32.0, mid));
      out.push_back({v.real(), v.imag()});
    }
  }
  return out;
}

void add(StudyDocument& d, const std::string& name, double value) { d.summary.emplace_back(name, value); }

// The convex hull's vertices (Andrew's monotone chain, O(n log n)); collinear points dropped.
std::vector<std::array<double, 2>> convex_hull(std::vector<std::array<double, 2>> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

double enclosing_circle_radius(const std::vector<std::array<double, 2>>& points) {
  if (points.empty()) return 0;
  // Welzl's incremental algorithm; expected linear time for points in random order.  The order is
  // shuffled by a fixed 64-bit LCG (not std::shuffle, whose algorithm the standard leaves open):
  // the circle is unique, the work the same on every standard library.
  std::vector<std::array<double, 2>> p = points;
  std::uint64_t state = 0x9e3779b97f4a7c15ULL;
  for (std::size_t i = p.size() - 1; i > 0; --i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    std::swap(p[i], p[static_cast<std::size_t>((state >> 33) % (i + 1))]);
  }
  Circle c{p[0][0], p[0][1], 0};
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (c.holds(p[i])) continue;
    c = {p[i][0], p[i][1], 0};
    for (std::size_t j = 0; j < i; ++j) {
      if (c.holds(p[j])) continue;
      c = circle_of(p[i], p[j]);
      for (std::size_t k = 0; k < j; ++k)
        if (!c.holds(p[k])) c = circle_of(p[i], p[j], p[k]);
    }
  }
  return c.r;
}

Deviations deviations_of(const CaseFileSpec& spec, const Trajectory& x, bool series) {
  if (spec.gyroframe) throw CaseInputError(spec.info.section + ": the deviations are Roitenberg's vertical's");
  const SegmentManoeuvre& m = *spec.manoeuvre;
  const roitenberg::VerticalParams& p = spec.instrument;
  Deviations d;
  d.alpha = Series{"alpha", {}, {}, false};
  d.beta = Series{"beta", {}, {}, false};
  d.W = Series{"|W| (7.12)", {}, {}, false};
  const std::size_t n = x.times.size();
  d.t_tilt = x.times.front();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = x.states[i];
    if (series) {
      d.alpha.x.push_back(x.times[i]);
      d.alpha.y.push_back(s[0] / arcmin);
      d.beta.x.push_back(x.times[i]);
      d.beta.y.push_back(s[1] / arcmin);
    }
    d.max_alpha = std::max(d.max_alpha, std::abs(s[0]));
    d.max_beta = std::max(d.max_beta, std::abs(s[1]));
    d.max_gamma = std::max(d.max_gamma, std::abs(s[2]));
    d.max_delta = std::max(d.max_delta, std::abs(s[3]));
    if (std::hypot(s[0], s[1]) > d.max_tilt) {
      d.max_tilt = std::hypot(s[0], s[1]);
      d.t_tilt = x.times[i];
    }
  }
  // §7: the velocities' circle and Bulgakov's bound over it.
  const std::vector<std::array<double, 2>> vel = track_velocities(m, x.times.back());
  for (const auto& a : vel) d.max_speed = std::max(d.max_speed, std::hypot(a[0], a[1]));
  // The largest change is between two vertices of the velocities' convex hull: pairs over the
  // hull, not over all 33 points per segment (a 10^6-sample track would be 10^15 pairs).
  const std::vector<std::array<double, 2>> hull = convex_hull(vel);
  for (const auto& a : hull)
    for (const auto& b : hull)
      d.largest_velocity_change = std::max(d.largest_velocity_change, std::hypot(a[0] - b[0], a[1] - b[1]));
  d.v_m = enclosing_circle_radius(vel);
  if (!std::isfinite(p.R)) {
    d.no_bound = "the case drops the speed term (R infinite): §7's nu^2 = g/R is 0";
    return d;
  }
  const roitenberg::Ballistic bp{p.s, p.k, p.r, p.g, std::sqrt(p.g / p.R)};
  try {
    d.W_m_inf = roitenberg::worst_case_deviation(bp, d.v_m);  // (7.37)
    d.B = roitenberg::worst_case(bp).B;
  } catch (const roitenberg::ClosedFormDomainError& e) {
    d.no_bound = std::string("the instrument is over-damped (kr < s^2/4), outside (7.20)-(7.38): ") + e.what();
    return d;
  }
  const roitenberg::GeographicParams gp{p.s, p.k, p.r, p.g, p.R, p.U, p.phi};
  d.t_W = x.times.front();
  for (std::size_t i = 0; i < n; ++i) {
    const InputSample in = m.at(x.times[i]);
    const cplx rot = std::exp(cplx{0, -in.psi});  // (7.2): w1 = w e^{−iψ}, θ1 = θ e^{−iψ}
    const cplx w1 = cplx{x.states[i][0], x.states[i][1]} * rot, th1 = cplx{x.states[i][2], x.states[i][3]} * rot;
    const auto WT = roitenberg::ballistic_deviation(gp, {w1.real(), w1.imag(), th1.real(), th1.imag()}, velocity(in));
    if (series) {
      d.W.x.push_back(x.times[i]);
      d.W.y.push_back(std::abs(WT[0]) / arcmin);
    }
    if (i == 0) d.start_W = std::max(std::abs(WT[0]), std::abs(WT[1]));
    if (std::abs(WT[0]) > d.max_W) {
      d.max_W = std::abs(WT[0]);
      d.t_W = x.times[i];
    }
  }
  return d;
}

StudyDocument run_study(const CaseFileSpec& spec, const StudyOptions& opt) {
  if (spec.gyroframe)
    throw CaseInputError(spec.info.section +
                         ": study covers Roitenberg's vertical (its deviations, section 7's bound, the exact "
                         "reference); for the gyroframe use verify --case-file and run --case-file");
  const LoadedCase lc = make_file_case(spec);
  const std::unique_ptr<CaseRun> run = build_case(*lc.c);
  const roitenberg::VerticalParams& p = spec.instrument;
  StudyDocument doc;
  {
    const CaseInfo info = lc.c->info();
    doc.c.id = info.id;
    doc.c.title = info.title;
    doc.c.paper = info.paper;
    doc.c.section = info.section;
    doc.c.equations = info.equations;
    doc.c.kind = "exact";
    doc.c.reference = info.reference;
    doc.c.parameters = {{"s", p.s}, {"k", p.k}, {"r", p.r},
                        {"g", p.g}, {"U", p.U}, {"latitude_deg", p.phi / constants::deg}};
    if (std::isfinite(p.R)) doc.c.parameters.emplace_back("R", p.R);
  }
  doc.targets = opt.targets;
  // ---- the deviations, by the exact reference; §7's W and bound ------------------------------------
  const Solver& exact = reference_solver(ReferenceKind::exact);
  if (opt.progress) opt.progress("the exact solution (" + exact.id + ")");
  const RunOutput ref = run->run(exact, SolverOptions{}, false);
  if (ref.status != SolveStatus::ok)
    throw FailureError("study: the reference (" + exact.id + ") failed: " + ref.message);
  const Trajectory& x = ref.numeric;
  const Deviations dv = deviations_of(spec, x, true);
  add(doc, "max_abs_alpha_arcmin", dv.max_alpha / arcmin);
  add(doc, "max_abs_beta_arcmin", dv.max_beta / arcmin);
  add(doc, "max_tilt_arcmin", dv.max_tilt / arcmin);
  add(doc, "t_max_tilt_s", dv.t_tilt);
  add(doc, "max_abs_gamma_arcmin", dv.max_gamma / arcmin);
  add(doc, "max_abs_delta_arcmin", dv.max_delta / arcmin);
  doc.notes.push_back(
      "alpha, beta: the pendulum's tilt towards the track's xi and eta axes; gamma, delta: the gyros' rotations "
      "(Roitenberg (2.12)); tilt = |alpha + i beta|.  By the exact propagator at the case's output times.");
  add(doc, "max_speed_m_s", dv.max_speed);
  add(doc, "largest_velocity_change_m_s", dv.largest_velocity_change);
  add(doc, "v_m_m_s", dv.v_m);
  Figure fig;
  fig.name = "deviations";
  fig.title = "deviations against time (exact propagator)";
  fig.xlabel = "t, s";
  fig.ylabel = "arc minutes";
  fig.series = {dv.alpha, dv.beta};
  if (dv.W_m_inf) {
    add(doc, "max_W_arcmin", dv.max_W / arcmin);
    add(doc, "t_max_W_s", dv.t_W);
    add(doc, "W_m_inf_arcmin", *dv.W_m_inf / arcmin);
    // A manoeuvre without a velocity change (v_m = 0): W_m(inf) = 0 and no ratio to it.
    if (*dv.W_m_inf > 0) add(doc, "max_W_over_W_m_inf", dv.max_W / *dv.W_m_inf);
    add(doc, "start_W_Theta_arcmin", dv.start_W / arcmin);
    fig.series.push_back(dv.W);
    fig.series.push_back(Series{
        "W_m(inf) (7.37)", {x.times.front(), x.times.back()}, {*dv.W_m_inf / arcmin, *dv.W_m_inf / arcmin}, false});
    doc.notes.push_back(fmt::format(
        "W = w1 - w* (7.9), (7.12): the ballistic deviation, the part of the tilt the manoeuvre's accelerations "
        "cause (w* is the steady deviation of the current velocity).  Bulgakov's bound W_m(inf) = 2 B v_m / sqrt(gR) "
        "(7.37), B of (7.38) = {:.4f}, holds for every velocity history inside a circle of radius v_m from a settled "
        "start; v_m = {:.4g} m/s is the smallest circle holding the track's velocities (the largest velocity change is "
        "{:.4g} m/s, so v_m >= {:.4g}).",
        dv.B, dv.v_m, dv.largest_velocity_change, 0.5 * dv.largest_velocity_change));
    if (*dv.W_m_inf == 0)
      doc.notes.push_back(
          "The velocity never changes (v_m = 0): the bound W_m(inf) is 0, and a W other than 0 is the free motion "
          "of an unsettled start; no ratio W / W_m(inf) is formed.");
    else if (dv.start_W > 1e-6 * *dv.W_m_inf)
      doc.notes.push_back(fmt::format(
          "The start is not settled (|W|, |Theta| = {:.3g}' at t0): the free motion from it adds to W and the bound "
          "does not cover it; give [initial] settled = true.",
          dv.start_W / arcmin));
  } else {
    doc.notes.push_back("No W_m(inf): " + dv.no_bound + ".");
  }
  doc.c.figures.push_back(std::move(fig));
  add_track_to_study(spec, doc);
  // ---- every solver's work against its error -------------------------------------------------------
  const double scale = run->state_scale();
  const double target_min = *std::min_element(opt.targets.begin(), opt.targets.end());
  const std::vector<const Solver*>& solvers = opt.solvers;
  auto row_of = [&](const Solver& s, std::string rung, double parameter, double err, const Counters& c,
                    const SolverOptions& o) {
    BenchRow r;
    r.case_id = doc.c.id;
    r.solver = s.id;
    r.rung = std::move(rung);
    r.parameter = parameter;
    r.rel_error = err;
    r.counters = c;
    const Timing t = time_solves(*run, s, o, opt);
    r.cpu_time_us = t.us;
    r.cv = t.cv;
    r.repetitions = t.repetitions;
    doc.rows.push_back(std::move(r));
  };
  for (const Solver* s : solvers) {
    if (opt.progress) opt.progress(s->id);
    if (s->kind == SolverKind::exact) {
      // The reference itself: its error is its rounding, measured against the same propagator
      // built from the complex form (7.1) — an independent assembly of the exact solution.
      const RunOutput c = run->run(*s, SolverOptions{}, true);
      if (c.status != SolveStatus::ok) {
        doc.notes.push_back(s->id + ": " + c.message);
        continue;
      }
      row_of(*s, "exact", 0, error_metrics(c.numeric, x, scale).linf_rel, ref.counters, SolverOptions{});
      continue;
    }
    const bool adaptive = s->kind == SolverKind::adaptive;
    std::string stopped;
    double prev_err = INFINITY;
    int worse = 0;
    for (int j = 0;; ++j) {
      SolverOptions o;
      double parameter = 0;
      if (adaptive) {
        if (j > 20) break;
        parameter = std::pow(10.0, -3.0 - 0.5 * j);  // 1e-3 … 1e-13 by half decades
        o = adaptive_options(parameter, scale);
      } else {
        parameter = 0.2 / run->fastest_rate() / std::pow(2.0, j);
        if ((x.times.back() - x.times.front()) / parameter > 4e6) {
          stopped = "the next step size would take more than 4e6 steps";
          break;
        }
        o.dt = parameter;
      }
      const RunOutput out = run->run(*s, o, false);
      if (out.status == SolveStatus::not_applicable) {
        stopped = "not applicable: " + out.message;
        break;
      }
      if (out.status != SolveStatus::ok) {
        stopped = "failed at " + fmt::format("{} {:.3g}", adaptive ? "rtol" : "dt", parameter) + ": " + out.message;
        break;
      }
      const double err = error_metrics(out.numeric, x, scale).linf_rel;
      row_of(*s, fmt::format("{}={:.3g}", adaptive ? "rtol" : "dt", parameter), parameter, err, out.counters, o);
      if (err <= target_min) break;
      // A step-size ladder costs twice as much per rung: three halvings in a row without a gain
      // are its round-off floor.  (An rtol ladder is walked to its end: on a track the pieces
      // between samples can set the steps for several rungs, so a flat stretch is no floor.)
      if (!adaptive) {
        worse = err >= prev_err ? worse + 1 : 0;
        if (worse >= 3) {
          stopped = fmt::format("the error stopped falling at {:.2e} (round-off)", err);
          break;
        }
      }
      prev_err = err;
    }
    if (!stopped.empty()) doc.notes.push_back(s->id + ": " + stopped + ".");
  }
  doc.notes.push_back(
      "Work: each solver's rtol ladder (1e-3 to 1e-13 by half decades, atol = rtol x the state's scale) or step-size "
      "ladder (0.2/rate halving), stopped at the first rung within the smallest target; the error is the relative "
      "linf error at the output times against the exact propagator.  CPU time: the median over batches of solves "
      "on one thread (this machine's other load makes it noisy: compare ratios, not absolute times).");
  return doc;
}

}  // namespace gyro
