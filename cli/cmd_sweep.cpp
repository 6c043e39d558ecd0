// gyrobench sweep: embarrassingly parallel sweeps on a pool of std::threads.  Work is handed
// out by index from an atomic counter; each result is stored at its index and reduced in index
// order afterwards, so the numbers do not depend on the thread count.
#include "args.hpp"
#include "output.hpp"

#include "gyrobench/results/json.hpp"
#include "gyrobench/verification/ballistic_sim.hpp"
#include "gyrobench/verification/case.hpp"
#include "gyrobench/verification/metrics.hpp"
#include "gyrobench/verification/monte_carlo.hpp"
#include "gyrobench/verification/parallel.hpp"
#include "gyrobench/verification/verify.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

namespace gyro::cli {

namespace {

int default_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

struct SweepSettings {
  long points = 10000;
  long samples = 10000;
  int threads = default_threads();
  std::string json;
  std::string case_id, solver;  // solver: default the first registered exact solver
};

int ballistic_grid(const SweepSettings& set) {
  const long points = set.points;
  const int threads = set.threads;
  const std::string& json = set.json;
  if (!json.empty()) check_output_file(json, "sweep: --json");
  const int ns = std::max(2, static_cast<int>(std::lround(std::sqrt(static_cast<double>(points)))));
  const int nk = static_cast<int>((points + ns - 1) / ns);
  struct Pt {
    double s, kr;
    WorstCasePoint w;
  };
  std::vector<Pt> pts(static_cast<std::size_t>(ns) * static_cast<std::size_t>(nk));
  const int N = 8;
  parallel_for(pts.size(), threads, "ballistic-grid", [&](std::size_t i) {
    const int is = static_cast<int>(i) / nk, ik = static_cast<int>(i) % nk;
    const double s = 0.3 + 2.7 * is / (ns - 1);
    const double lo = std::max(1.0, 0.25 * s * s) * 1.01, kr = lo + (6.0 - lo) * (ik + 1) / nk;
    pts[i] = {s, kr, worst_case_point(s, kr, 15.0, N)};
  });
  // Reduced in index order: the result does not depend on the thread count.
  double worst = 0;
  std::vector<std::pair<double, double>> minB(static_cast<std::size_t>(ns), {INFINITY, 0});
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    // After N reversals the simulated deviation is exactly (1 − D^N) W_m(∞) (7.35).
    worst = std::max(worst, std::abs(p.w.Wm_simulated / (1 - std::pow(p.w.D, N)) - p.w.Wm_formula) / p.w.Wm_formula);
    auto& m = minB[i / static_cast<std::size_t>(nk)];
    if (p.w.B < m.first) m = {p.w.B, p.kr};
  }
  std::printf("ballistic-grid: %zu points (%d s x %d kr), %d threads\n", pts.size(), ns, nk, threads);
  std::printf("max |simulated/(1-D^%d) - W_m(inf)| / W_m(inf) = %.3e\n", N, worst);
  std::printf("%8s %12s %10s\n", "s/nu", "argmin kr/nu2", "B min");
  for (int is = 0; is < ns; is += std::max(1, ns / 10))
    std::printf("%8.4f %12.4f %10.6f\n", 0.3 + 2.7 * is / (ns - 1), minB[static_cast<std::size_t>(is)].second,
                minB[static_cast<std::size_t>(is)].first);
  if (!json.empty()) {
    SweepDocument d;
    d.sweep = "ballistic-grid";
    d.threads = threads;
    d.summary = {{"points", static_cast<double>(pts.size())}, {"max_rel_deviation", worst}};
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& p = pts[i];
      SweepSample x;
      x.index = static_cast<long>(i);
      x.inputs = {{"s_nu", p.s}, {"kr_nu2", p.kr}};
      x.outputs = {{"B", p.w.B}, {"D", p.w.D}, {"Wm_formula", p.w.Wm_formula}, {"Wm_simulated", p.w.Wm_simulated}};
      d.samples.push_back(std::move(x));
    }
    write_output_file(json, sweep_document_json(d));
  }
  return worst <= 1e-10 ? kExitOk : kExitFailed;
}

int monte_carlo(const SweepSettings& set) {
  const std::string& case_id = set.case_id;
  std::string solver = set.solver;
  const std::string& json = set.json;
  const long samples = set.samples;
  const int threads = set.threads;
  if (solver.empty())
    for (const auto& si : solver_list())
      if (si.kind == SolverKind::exact) {
        solver = si.id;
        break;
      }
  const Case* c = find_case(case_id);
  if (!c) throw UsageError("sweep monte-carlo: unknown case '" + printable(case_id) + "'");
  if (!json.empty()) check_output_file(json, "sweep: --json");
  bool has_seed = false;
  for (const auto& p : c->params()) has_seed |= p.name == "seed";
  if (!has_seed) throw UsageError("sweep monte-carlo: case " + case_id + " has no 'seed' parameter");
  const SolverInfo* s = find_solver(solver);
  if (!s) throw UsageError("sweep monte-carlo: unknown solver '" + solver + "'");
  auto sample = [&](std::size_t i) {
    ErrorRun r = monte_carlo_sample(*c, *s, static_cast<long>(i));
    if (r.status == SolveStatus::not_applicable)
      throw UsageError("sweep monte-carlo: solver " + s->id + " is not applicable to case " + case_id + ": " +
                       r.message);
    return r;
  };
  // Sample 1 on this thread first: a solver that does not apply is bad input, found before any
  // other work (applicability depends on the case, not on the seed).
  std::vector<ErrorRun> res(static_cast<std::size_t>(samples));
  res[0] = sample(0);
  parallel_for(res.size() - 1, threads, "monte-carlo", [&](std::size_t i) { res[i + 1] = sample(i + 1); });
  // The first failed sample by index, whatever the thread count.
  for (std::size_t i = 0; i < res.size(); ++i)
    if (res[i].status != SolveStatus::ok) {
      std::fprintf(stderr, "gyrobench: sweep monte-carlo: sample %zu (seed %zu) failed: %s\n", i + 1, i + 1,
                   res[i].message.c_str());
      return kExitFailed;
    }
  std::vector<double> e;
  double evals = 0;
  for (const auto& r : res) {
    e.push_back(r.rel_linf);
    evals += static_cast<double>(r.counters.rhs_evals + r.counters.matrix_exponentials);
  }
  std::sort(e.begin(), e.end());
  std::printf("monte-carlo: %s with %s, %ld samples, %d threads\n", case_id.c_str(), s->id.c_str(), samples, threads);
  std::printf("rel linf error: median %.3e, 99%% %.3e, max %.3e; mean work %.1f evaluations\n", e[e.size() / 2],
              e[std::min(e.size() - 1, e.size() * 99 / 100)], e.back(), evals / static_cast<double>(samples));
  if (!json.empty()) {
    SweepDocument d;
    d.sweep = "monte-carlo";
    d.case_id = case_id;
    d.solver = s->id;
    d.threads = threads;
    d.summary = {{"samples", static_cast<double>(samples)},
                 {"median_rel_linf", e[e.size() / 2]},
                 {"p99_rel_linf", e[std::min(e.size() - 1, e.size() * 99 / 100)]},
                 {"max_rel_linf", e.back()}};
    for (std::size_t i = 0; i < res.size(); ++i) {
      SweepSample x;
      x.index = static_cast<long>(i);
      x.inputs = {{"seed", static_cast<double>(i + 1)}};
      x.outputs = {{"rel_linf", res[i].rel_linf}};
      x.counters = res[i].counters;
      d.samples.push_back(std::move(x));
    }
    write_output_file(json, sweep_document_json(d));
  }
  return kExitOk;
}

}  // namespace

Action add_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep");
  cmd->description(
      "parallel sweeps: the ballistic grid, a Monte Carlo over a case's seeds\n\n"
      "Embarrassingly parallel sweeps on a pool of threads; the numbers do not depend on the thread\n"
      "count.  A failed sample is reported by its index (the first by index, whatever the thread count).");
  cmd->require_subcommand(1);
  auto set = std::make_shared<SweepSettings>();
  auto common = [&](CLI::App* sub) {
    sub->add_option("--threads", set->threads, "worker threads (default: the number of cores)")
        ->check(whole_number(1, 256));
    sub->add_option("--json", set->json,
                    "every point or sample, and the summary, in the results schema (gyrobench.sweep), written "
                    "whole; a folder is refused before the work")
        ->type_name("FILE");
    sub->footer("exit codes: 0 ok, 1 a run failed or a write failed, 2 bad usage.");
  };
  auto* grid = cmd->add_subcommand(
      "ballistic-grid",
      "the worst-case deviation (7.37) against expm on (7.7) over the s, kr plane\n\n"
      "The Table 1 / Fig. 9 plane: a grid of about N points over s/nu in [0.3, 3] and kr/nu^2 in\n"
      "(max(1, s^2/4), 6]; at each the worst-case deviation (7.37) and the same by expm on (7.7)\n"
      "after 8 reversals; prints the largest |simulated / (1 - D^8) - formula| / formula and, per s,\n"
      "the kr minimising B.");
  grid->add_option("--points", set->points, "grid points")->check(whole_number(4, 10'000'000))->capture_default_str();
  common(grid);
  auto* mc =
      cmd->add_subcommand("monte-carlo",
                          "N seeded runs of one case with one solver: the distribution of the error and the work\n\n"
                          "N runs of a case that has a 'seed' parameter, seed = 1..N, with one solver (default: the\n"
                          "exact propagator, expm; adaptive solvers at rtol 1e-10); prints the distribution of the\n"
                          "rel linf error against the case's reference and of the work.  A solver that does not apply\n"
                          "to the case is refused before any sample runs.");
  mc->add_option("--case", set->case_id, "a case with a 'seed' parameter")->required()->type_name("ID");
  mc->add_option("--samples", set->samples, "runs")->check(whole_number(1, 10'000'000))->capture_default_str();
  mc->add_option("--solver", set->solver, "one of the ids of 'gyrobench list' (default: the exact propagator)")
      ->type_name("ID");
  common(mc);
  return [set, grid] { return grid->parsed() ? ballistic_grid(*set) : monte_carlo(*set); };
}

}  // namespace gyro::cli
