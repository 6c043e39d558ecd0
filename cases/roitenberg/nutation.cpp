// Roitenberg (1943) (2.11) → (2.12): the precession equations as the limit of the full
// equations when the nutation frequency (~ 2H/sqrt(A C1) = 1/μ) is far above the precession
// frequency sqrt(kr).  Small parameter ε = μ sqrt(kr), with μ = A/2H = B/2H = C1/2H = C2/2H.
//
//   r2-nutation   fixed base with the Earth rate; reference: the precession solution (3.4)–(3.7)
//                 (velocities from (2.12)); truth: the full 8-state system by expm (exact)
#include "case_common.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include "gyrobench/models/full_model.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace gyro {

using namespace rcases;

namespace {

const std::vector<std::string> kFullNames = {"alpha",     "beta",     "gamma",     "delta",
                                             "alpha_dot", "beta_dot", "gamma_dot", "delta_dot"};

struct Setup {
  VerticalParams p;
  double psi;
  State4 x0;
  std::shared_ptr<const SegmentManoeuvre> man;
};

Setup setup(const ParamMap& v) {
  Setup s;
  s.p = vertical(v, true);
  s.psi = v.at("psi_deg") * deg;
  s.x0 = initial(v);
  s.man = single_segment(ManoeuvreSegment{}, 0.0, s.psi);
  return s;
}

// The precession solution with its (2.12) velocities: the reference of the case.
State8 precession8(const Setup& s, double t) {
  const State4 x = fixed_base_solution(s.p, s.psi, 0.0, s.x0, t);
  State4 u;
  PrecessionModel(s.p, s.man).rhs(x, u, t);
  State8 y;
  for (int i = 0; i < 4; ++i) {
    y[i] = x[i];
    y[4 + i] = u[i];
  }
  return y;
}

Inertia inertia(double mu, double gamma_spring = 1.0) { return {mu, mu, mu, mu, gamma_spring}; }

std::vector<State<8>> truth(const Setup& s, double mu, const std::vector<double>& times, Start start,
                            double gamma_spring = 1.0) {
  const Problem<8> pr = make_full_problem(s.p, inertia(mu, gamma_spring), s.man, s.x0, times, start);
  const auto r = solve_reference<8>(ReferenceKind::exact, pr);
  if (r.status != SolveStatus::ok) throw FailureError("r2-nutation: expm failed: " + r.message);
  return r.states;
}

// max over the grid of the position error of the precession solution in components [i0, i0+2),
// over the largest |truth| there.
// The part's largest error over the run, and its scale: the part's own largest coordinate
// over the run in the full equations (the quantity the limit describes).
LadderRung position_error(const Setup& s, double mu, const std::vector<double>& times, int i0, Start start,
                          double gamma_spring = 1.0) {
  const auto tr = truth(s, mu, times, start, gamma_spring);
  double e = 0, m = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const State8 ap = precession8(s, times[k]);
    for (int i = i0; i < i0 + 2; ++i) {
      e = std::max(e, std::abs(ap[i] - tr[k][i]));
      m = std::max(m, std::abs(tr[k][i]));
    }
  }
  return {e, m};
}

std::vector<ClaimRecord> nutation_claims(const ParamMap& v) {
  const Setup s = setup(v);
  const double n = std::sqrt(s.p.k * s.p.r), mu0 = v.at("mu");
  const std::vector<double> times = grid(v);
  std::vector<double> eps;
  for (double mu : halving(mu0)) eps.push_back(mu * n);
  const std::string truth_text = "the full equations (2.11), 8 states, by expm (exact for constant coefficients)";
  std::vector<ClaimRecord> out;
  // Singular perturbation: x' = u, μ u' = F(x, u) with F = 0 the precession equations.  The
  // slow manifold is u = f_prec(x) + O(μ); the slow motion differs from (2.12) by O(μ) per unit
  // of slow time, and the start on the precession velocities leaves an O(μ) nutation: order 1.
  const char* names[2] = {"pendulum", "gyros"};
  for (Start start : {Start::precession_velocity, Start::slow_manifold})
    for (int part : {0, 1}) {
      const int i0 = part == 0 ? ALPHA : GAMMA;  // (α, β) and (γ, δ) are adjacent in the state
      const bool slow = start == Start::slow_manifold;
      out.push_back(
          ladder_claim({.claim = std::string(names[part]) + (slow ? "-limit-slow-start" : "-limit"),
                        .source = roitenberg_1943({cite::eqs(2, 11, 12)}),
                        .statement = std::string("(2.12) is the limit of (2.11) for fast nutation: ") + names[part] +
                                     (slow ? ", started on the slow manifold" : ", started with the (2.12) velocities"),
                        .truth = truth_text},
                       {.quantity = names[part],
                        .interval = "the case's output grid",
                        .parameter = "mu sqrt(kr)",
                        .expected_order = 1.0,
                        .rungs = eps,
                        .rung = [&, i0, start](double e) { return position_error(s, e / n, times, i0, start); }}));
    }
  // (2.13): R1/2H = R2/H = r.  Dividing (2.11) by 2H gives the gamma equation the spring R2/2H,
  // which the printed R2/H = r makes r/2: then (2.11)'s limit is not (2.12) (whose beta equation
  // has r gamma), and the error of (2.12) against it stays O(1) as mu -> 0 — where with R2/2H = r
  // it falls at order 1 (gyros-limit-slow-start).  Ladder (a) on the gyros, as printed.
  out.push_back(ladder_claim(
      {.claim = "springs-2.13",
       .source = roitenberg_1943({cite::eq(2, 13)}),
       .statement = "(2.13): R1/2H = R2/H = r, with which (2.12) is the limit of (2.11)",
       .truth = truth_text + ", with the gamma equation's spring R2/2H = r/2 (R2/H = r as printed)"},
      {.quantity = "gyros",
       .interval = "the case's output grid",
       .parameter = "mu sqrt(kr)",
       .expected_order = 1.0,
       .rungs = eps,
       .rung = [&](double e) { return position_error(s, e / n, times, GAMMA, Start::slow_manifold, 0.5); }}));
  out.back().detail += "; with R2/2H = r (the division by 2H) the limit holds: gyros-limit-slow-start";
  {
    // Work on the stiff problem at the case's μ, started on the slow manifold (no nutation in
    // the solution, so a stiff solver may step over it): each solver at rtol 1e-8 against expm.
    const auto tr = truth(s, mu0, times, Start::slow_manifold);
    double scale = 0;
    for (const auto& y : tr)
      for (int i = 0; i < 4; ++i) scale = std::max(scale, std::abs(y[i]));
    const Problem<8> pr = make_full_problem(s.p, inertia(mu0), s.man, s.x0, times, Start::slow_manifold);
    std::string detail;
    long ros_steps = 0, min_explicit = 0;
    bool ros_ok = false;
    for (const Solver* solver : adaptive_panel()) {
      const Solver& info = *solver;
      SolverOptions o;
      o.rtol = 1e-8;
      o.atol = 1e-8 * scale;
      const auto r = solve<8>(info, pr, o);
      std::string buf;
      if (r.status != SolveStatus::ok) {
        buf = fmt::format("{}: {}; ", info.id.c_str(), r.message.c_str());
      } else {
        double e = 0;
        for (std::size_t k = 0; k < times.size(); ++k)
          for (int i = 0; i < 4; ++i) e = std::max(e, std::abs(r.states[k][i] - tr[k][i]));
        buf = fmt::format("{} {} steps, {} f-evals, rel err {:.1e}; ", info.id.c_str(), r.counters.steps_accepted,
                          r.counters.rhs_evals, e / scale);
        if (solver == &reference_solver(ReferenceKind::stiff)) {
          ros_steps = r.counters.steps_accepted;
          ros_ok = e / scale <= 1e-5;  // 1000× rtol: the global error of a damped stiff solve
        } else if (!info.stiff) {
          min_explicit =
              min_explicit == 0 ? r.counters.steps_accepted : std::min(min_explicit, r.counters.steps_accepted);
        }
      }
      detail += buf;
    }
    const double ratio =
        min_explicit > 0 && ros_steps > 0 ? static_cast<double>(min_explicit) / static_cast<double>(ros_steps) : 0.0;
    // More steps for the explicit solvers than for rosenbrock4 (the ratio above 1), with rosenbrock4
    // accurate; an inaccurate rosenbrock4 counts as no ratio.
    ClaimRecord c = observation_claim(
        {.claim = "stiff-work",
         .statement = "the full equations are stiff (nutation 1/mu >> sqrt(kr)): started on the slow manifold, "
                      "rosenbrock4 takes fewer steps than the explicit solvers (CVODE BDF, when built, is listed "
                      "beside them)",
         .truth = truth_text},
        {.measured = ros_ok ? ratio : 0.0,
         .bound = 1.0,
         .computed = fmt::format("fewest explicit steps / rosenbrock4 steps = {:.4f}", ratio),
         .at_least = true});
    c.detail = detail + c.computed;
    out.push_back(c);
  }
  for (auto part : {section2_step_claims, section2_model_claims})
    for (ClaimRecord& c : part(v)) out.push_back(std::move(c));
  return out;
}

}  // namespace

void register_roitenberg_nutation_cases(CaseList& out) {
  auto c = std::make_unique<FunctionCase>(
      CaseInfo{"r2-nutation", "Full equations with nutation (2.11): the precession limit", "Roitenberg (1943)", "§2",
               roitenberg_1943({cite::eqs(2, 11, 13)}), CaseKind::asymptotic,
               "the precession solution (3.4)-(3.7) with its (2.12) velocities; truth: (2.11) "
               "by expm",
               kSystemFull},
      join(gyro_params(), earth_params(), initial_params(1e-3, -5e-4, 2e-4, 0.0),
           std::vector<ParamSpec>{
               {"mu", 0.5, "s", "A/2H = B/2H = C1/2H = C2/2H (nutation period ~ 2 pi mu)", Domain::positive},
               {"slow_start", 0, "",
                "1: start on the slow manifold (no nutation excited: the stiff "
                "setting); 0: with the (2.12) velocities",
                Domain::flag}},
           time_params(1200, 240)),
      [](const ParamMap& v) -> std::unique_ptr<CaseRun> {
        const Setup s = setup(v);
        const double mu = v.at("mu");
        const Start start = v.at("slow_start") == 1 ? Start::slow_manifold : Start::precession_velocity;
        Problem<8> pr = make_full_problem(s.p, inertia(mu), s.man, s.x0, grid(v), start);
        return std::make_unique<ProblemCaseRun<8>>(
            kFullNames, std::move(pr), std::nullopt, [s](double t) { return precession8(s, t); },
            1.0 / mu + base_rate(s.p));
      },
      nutation_claims);
  // The stiff case of the work–precision study: started on the slow manifold the solution holds
  // no nutation, so a stiff solver may step over the fast mode; the case's reference is an
  // approximation, so the truth is expm's.
  c->with_work_precision(WorkPrecisionSetup{{{"slow_start", 1.0}}, true});
  out.push_back(std::move(c));
}

}  // namespace gyro
