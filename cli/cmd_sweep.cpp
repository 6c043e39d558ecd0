// gyrobench sweep: embarrassingly parallel sweeps over ranks (MPI, under mpirun) × threads, on the
// sweep engine (include/gyrobench/sweeps/sweep.hpp): samples keyed by index, their
// distributions combined exactly, so the summary is the same bytes at any scale; with --out, every
// sample as JSON Lines in per-rank shards, and --resume after a kill.
#include "args.hpp"
#include "environment.hpp"
#include "output.hpp"
#include "sweep_comm.hpp"
#include "sweep_run.hpp"

#include "gyrobench/cases/registry.hpp"
#include "gyrobench/cases/roitenberg/ballistic_sim.hpp"
#include "gyrobench/report/report.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/sweeps/design_sweep.hpp"
#include "gyrobench/sweeps/monte_carlo.hpp"
#include "gyrobench/sweeps/sweep.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/reference_solvers.hpp"
#include "gyrobench/verify/verify.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <thread>

namespace gyro::cli {

namespace {

using namespace sweep_run;

int ballistic_grid(const SweepSettings& set) {
  const int ns = std::max(2, static_cast<int>(std::lround(std::sqrt(static_cast<double>(set.points)))));
  const int nk = static_cast<int>((set.points + ns - 1) / ns);
  const int N = 8;
  auto s_of = [ns](long is) { return 0.3 + 2.7 * static_cast<double>(is) / (ns - 1); };
  auto kr_of = [&](long is, long ik) {
    const double s = s_of(is), lo = std::max(1.0, 0.25 * s * s) * 1.01;
    return lo + (6.0 - lo) * static_cast<double>(ik + 1) / nk;
  };
  SweepPlan plan;
  plan.kind = "ballistic-grid";
  plan.settings = {{"sweep", plan.kind}, {"points", set.points}};
  SweepJob& job = plan.job;
  job.samples = static_cast<long>(ns) * nk;
  job.block_size = block_of(set, job.samples);
  job.outputs = {"B", "D", "Wm_formula", "Wm_simulated", "rel_deviation"};
  job.group_of = [nk](long i) { return i / nk; };  // one group per s: its row of kr
  job.group_inputs = [&](long is) { return std::vector<std::pair<std::string, double>>{{"s_nu", s_of(is)}}; };
  job.sample = [&](long i) {
    const long is = i / nk, ik = i % nk;
    const double s = s_of(is), kr = kr_of(is, ik);
    const WorstCasePoint w = worst_case_point(s, kr, 15.0, N);
    SweepSample x;
    x.inputs = {{"s_nu", s}, {"kr_nu2", kr}};
    // After N reversals the simulated deviation is exactly (1 − D^N) W_m(∞) (7.35).
    const double dev = std::abs(w.Wm_simulated / (1 - std::pow(w.D, N)) - w.Wm_formula) / w.Wm_formula;
    x.outputs = {
        {"B", w.B}, {"D", w.D}, {"Wm_formula", w.Wm_formula}, {"Wm_simulated", w.Wm_simulated}, {"rel_deviation", dev}};
    return x;
  };
  auto doc = execute(plan, set);
  if (!doc) return kExitOk;
  double worst = 0;
  for (const auto& g : doc->groups) worst = std::max(worst, stat(g, "rel_deviation").max);
  doc->summary = {{"points", static_cast<double>(job.samples)}, {"max_rel_deviation", worst}};
  store(*doc, set);
  std::printf("ballistic-grid: %ld points (%d s x %d kr)\n", job.samples, ns, nk);
  std::printf("max |simulated/(1-D^%d) - W_m(inf)| / W_m(inf) = %.3e\n", N, worst);
  std::printf("%8s %12s %10s\n", "s/nu", "argmin kr/nu2", "B min");
  for (int is = 0; is < ns; is += std::max(1, ns / 10)) {
    const SweepStat& b = stat(doc->groups[static_cast<std::size_t>(is)], "B");
    std::printf("%8.4f %12.4f %10.6f\n", s_of(is), kr_of(is, b.argmin % nk), b.min);
  }
  if (const int rc = report_failures(*doc); rc != kExitOk) return rc;
  return worst <= 1e-10 ? kExitOk : kExitFailed;
}

int monte_carlo(const SweepSettings& set) {
  std::string solver = set.solver;
  if (solver.empty())
    for (const auto& si : solver_list())
      if (si.kind == SolverKind::exact) {
        solver = si.id;
        break;
      }
  const Case* c = find_case(set.case_id);
  if (!c) throw UsageError("sweep monte-carlo: unknown case '" + printable(set.case_id) + "'");
  bool has_seed = false;
  for (const auto& p : c->params()) has_seed |= p.name == "seed";
  if (!has_seed) throw UsageError("sweep monte-carlo: case " + set.case_id + " has no 'seed' parameter");
  const Solver* s = find_solver(solver);
  if (!s) throw UsageError("sweep monte-carlo: unknown solver '" + printable(solver) + "'");
  // Sample 0 first, on every rank alike: a solver that does not apply is bad input, found before
  // any other work (applicability depends on the case, not on the seed).
  if (const ErrorRun r = monte_carlo_sample(*c, *s, 0); r.status == SolveStatus::not_applicable)
    throw UsageError("sweep monte-carlo: solver " + s->id + " is not applicable to case " + set.case_id + ": " +
                     r.message);
  SweepPlan plan;
  plan.kind = "monte-carlo";
  plan.case_id = c->info().id;
  plan.solver = s->id;
  plan.settings = {{"sweep", plan.kind}, {"case", plan.case_id}, {"solver", plan.solver}};
  SweepJob& job = plan.job;
  job.samples = set.samples;
  job.block_size = block_of(set, job.samples);
  job.outputs = {"rel_linf"};
  job.sample = [&](long i) {
    const ErrorRun r = monte_carlo_sample(*c, *s, i);
    SweepSample x;
    x.inputs = {{"seed", static_cast<double>(i + 1)}};
    x.counters = r.counters;
    if (r.status == SolveStatus::ok)
      x.outputs = {{"rel_linf", r.rel_linf}};
    else
      x.failure = r.message.empty() ? std::string("the solve failed") : r.message;
    return x;
  };
  auto doc = execute(plan, set);
  if (!doc) return kExitOk;
  const SweepGroup& g = doc->groups.at(0);
  const SweepStat& e = stat(g, "rel_linf");
  const double work =
      static_cast<double>(g.work.rhs_evals + g.work.matrix_exponentials) / static_cast<double>(g.samples);
  doc->summary = {{"samples", static_cast<double>(g.samples)},
                  {"failed", static_cast<double>(g.failed)},
                  {"mean_work_evaluations", work}};
  if (e.count > 0) {
    doc->summary.emplace_back("median_rel_linf_at_most", sweep_quantile_bound(e, 0.5));
    doc->summary.emplace_back("p99_rel_linf_at_most", sweep_quantile_bound(e, 0.99));
    doc->summary.emplace_back("max_rel_linf", e.max);
  }
  store(*doc, set);
  std::printf("monte-carlo: %s with %s, %ld samples\n", plan.case_id.c_str(), plan.solver.c_str(), job.samples);
  if (e.count > 0)
    std::printf(
        "rel linf error: median <= %.3e, 99%% <= %.3e (bins of 1/50 decade), max %.3e (seed %ld); "
        "mean work %.1f evaluations\n",
        sweep_quantile_bound(e, 0.5), sweep_quantile_bound(e, 0.99), e.max, e.argmax + 1, work);
  return report_failures(*doc);
}

// --vary KEY=LO:HI:N: N values from LO to HI (N = 1: LO, with HI = LO).
DesignAxis parse_design_axis(const std::string& text) {
  const auto eq = text.find('=');
  const std::string rest = eq == std::string::npos ? std::string() : text.substr(eq + 1);
  const auto c1 = rest.find(':'), c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
  if (eq == std::string::npos || eq == 0 || c2 == std::string::npos || rest.find(':', c2 + 1) != std::string::npos)
    throw UsageError("--vary '" + printable(text) + "': give KEY=LO:HI:N (e.g. s=0.005:0.02:16)");
  DesignAxis a;
  a.key = text.substr(0, eq);
  const std::string what = "--vary " + printable(a.key);
  a.lo = parse_number(rest.substr(0, c1), what);
  a.hi = parse_number(rest.substr(c1 + 1, c2 - c1 - 1), what);
  a.n = static_cast<int>(parse_integer(rest.substr(c2 + 1), what + " N", 1, 10000));
  if (a.n == 1 && a.hi != a.lo)
    throw UsageError(fmt::format("{}: N = 1 takes one value (LO = HI), not {} to {}", what, a.lo, a.hi));
  if (a.n > 1 && !(a.hi > a.lo)) throw UsageError(what + ": HI must be above LO");
  return a;
}

// The first grid point first, on every rank alike: a solver that does not apply is bad input.
void check_first_point(const DesignSweep& ds) {
  if (const SweepSample first = design_sample(ds, 0); !first.failure.empty()) {
    const LoadedCase lc = make_file_case(design_sample_spec(ds, 0));
    const auto run = build_case(*lc.c);
    if (run->run(*ds.solver, sample_options(*run, *ds.solver), false).status == SolveStatus::not_applicable)
      throw UsageError("sweep case: solver " + ds.solver->id + " is not applicable to " + ds.case_id + ": " +
                       first.failure);
  }
}

// The engine's plan of a design sweep; its job reads `ds`, which must outlive it.
void design_plan(const DesignSweep& ds, const SweepSettings& set, SweepPlan& plan) {
  plan.kind = "case";
  plan.case_id = ds.case_id;
  plan.solver = ds.solver->id;
  // The identity of the sweep names every file it reads by its digest: a resume after a track
  // was edited is another sweep, refused, not a summary of two tracks.
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (const auto& in : ds.inputs)
    inputs.push_back({{"file", std::filesystem::absolute(in.file).lexically_normal().string()}, {"digest", in.digest}});
  plan.settings = {{"sweep", plan.kind}, {"inputs", inputs}, {"solver", plan.solver}, {"vary", set.vary}};
  if (ds.random) plan.settings["manoeuvres_per_point"] = ds.samples_per_point;
  for (const auto& in : ds.inputs) plan.inputs.push_back(in.file);
  SweepJob& job = plan.job;
  job.samples = ds.samples();
  // On the file's own manoeuvre a point is one whole solve of a long track: blocks of one.
  job.block_size = ds.random ? block_of(set, job.samples) : (set.block > 0 ? set.block : 1);
  job.outputs = design_outputs();
  job.group_of = [&ds](long i) { return i / ds.samples_per_point; };
  job.group_inputs = [&ds](long g) { return design_point_inputs(ds, g); };
  job.sample = [&ds](long i) { return design_sample(ds, i); };
}

// The summary's figures (points, the largest tilt and |W| / W_m(inf)); the point of the least
// largest tilt, or none.
const SweepGroup* summarize(SweepDocument& doc) {
  double worst_tilt = 0, worst_ratio = 0;
  const SweepGroup* best = nullptr;
  for (const auto& g : doc.groups) {
    for (const auto& st : g.outputs) {
      if (st.count == 0) continue;
      if (st.name == "max_tilt_arcmin") {
        worst_tilt = std::max(worst_tilt, st.max);
        if (!best || st.max < stat(*best, "max_tilt_arcmin").max) best = &g;
      }
      if (st.name == "max_W_over_W_m_inf") worst_ratio = std::max(worst_ratio, st.max);
    }
  }
  doc.summary = {{"points", static_cast<double>(doc.groups.size())}, {"largest_tilt_arcmin", worst_tilt}};
  if (worst_ratio > 0) doc.summary.emplace_back("largest_W_over_W_m_inf", worst_ratio);
  if (best) doc.summary.emplace_back("least_largest_tilt_arcmin", stat(*best, "max_tilt_arcmin").max);
  return best;
}

// At most 24 of the points on stdout, and the best one.
void print_points(const DesignSweep& ds, const std::vector<DesignAxis>& axes, const SweepDocument& doc,
                  const SweepGroup* best) {
  std::printf(
      "sweep case: %s with %s over %zu grid points, %s\n", ds.case_id.c_str(), ds.solver->id.c_str(), doc.groups.size(),
      ds.random ? fmt::format("{} drawn manoeuvres each (the largest over them below)", ds.samples_per_point).c_str()
                : "the file's manoeuvre");
  std::printf("%-18s %-18s %14s %12s %12s\n", axes[0].key.c_str(), axes.size() == 2 ? axes[1].key.c_str() : "",
              "max tilt [']", "max |W| [']", "W_m(inf) [']");
  const std::size_t step = std::max<std::size_t>(1, doc.groups.size() / 24);
  for (std::size_t k = 0; k < doc.groups.size(); k += step) {
    const SweepGroup& g = doc.groups[k];
    auto val = [&](const char* name) {
      for (const auto& st : g.outputs)
        if (st.name == name && st.count > 0) return fmt::format("{:.4g}", st.max);
      return std::string("-");
    };
    std::printf("%-18.6g %-18s %14s %12s %12s\n", g.inputs[0].second,
                g.inputs.size() == 2 ? fmt::format("{:.6g}", g.inputs[1].second).c_str() : "",
                val("max_tilt_arcmin").c_str(), val("max_W_arcmin").c_str(), val("W_m_inf_arcmin").c_str());
  }
  if (best) {
    std::string at;
    for (const auto& [k, x] : best->inputs) at += fmt::format("{}{} = {:.6g}", at.empty() ? "" : ", ", k, x);
    std::printf("least largest tilt: %.4g arcmin at %s\n", stat(*best, "max_tilt_arcmin").max, at.c_str());
  }
}

int design(const SweepSettings& set) {
  std::vector<DesignAxis> axes;
  for (const auto& v : set.vary) axes.push_back(parse_design_axis(v));
  const Solver* solver = set.solver.empty() ? &reference_solver(ReferenceKind::exact) : find_solver(set.solver);
  if (!solver) throw UsageError("sweep case: unknown solver '" + printable(set.solver) + "' (gyrobench list solvers)");
  const DesignSweep ds = make_design_sweep(set.case_file, axes, *solver, set.manoeuvres);
  check_first_point(ds);
  report::GnuplotRenderer gnuplot;
  const std::string gnuplot_version = set.out.empty() ? std::string() : gnuplot.version();
  if (!set.out.empty() && gnuplot_version.empty())
    throw FailureError("gnuplot is not installed (Debian: apt-get install gnuplot-nox), for the heat map");
  SweepPlan plan;
  design_plan(ds, set, plan);
  auto doc = execute(plan, set);
  if (!doc) return kExitOk;
  const SweepGroup* best = summarize(*doc);
  store(*doc, set);
  print_points(ds, axes, *doc, best);
  if (!set.out.empty()) {
    const report::Report rep = report::build_sweep_report(*doc, report::design_sweep_views(*doc), gnuplot_version);
    ReportTarget target((std::filesystem::path(set.out) / "report").string(), "sweep case");
    report::write_report(rep, target.tmp(), gnuplot);
    target.commit();
    std::fprintf(stderr, "sweep case: the table and heat maps in %s\n", target.target().string().c_str());
  }
  return report_failures(*doc);
}

}  // namespace

Action add_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep");
  cmd->description(
      "parallel sweeps: the ballistic grid, a Monte Carlo over a case's seeds\n\n"
      "Embarrassingly parallel sweeps over threads and, under mpirun (a gyrobench built with MPI),\n"
      "over ranks.  Samples are keyed by index and their distributions combined exactly, so the\n"
      "summary is the same bytes for any number of ranks and threads.  A failed sample is a failed\n"
      "record (the first by index is reported, exit 1); the others still run.");
  cmd->require_subcommand(1);
  auto set = std::make_shared<SweepSettings>();
  auto common = [&](CLI::App* sub) {
    sub->add_option("--threads", set->threads, "worker threads per rank (default: this node's cores over its ranks)")
        ->check(whole_number(1, 256));
    sub->add_option("--json", set->json,
                    "the summary (the results schema's gyrobench.sweep: every group's distributions), written "
                    "whole; a folder, a file the sweep reads or a file inside --out is refused before the work")
        ->type_name("FILE")
        ->check(path_name());
    sub->add_option("--out", set->out,
                    "a sweep folder: sweep.json (the settings), every sample as JSON Lines in samples-R.jsonl "
                    "and the done blocks in blocks-R.jsonl (one pair per rank R), summary.json at the end, "
                    "sweep.lock and ranks.lock (one run at a time: a second is refused, naming the first); "
                    "a new or empty folder, or this sweep's with --resume")
        ->type_name("DIR")
        ->check(path_name());
    sub->add_flag("--resume", set->resume,
                  "continue the sweep in --out after a kill: its done blocks (each record checked against its shard) "
                  "are kept, the rest run (with any "
                  "number of ranks); its settings must be this command's");
    sub->add_option("--block", set->block,
                    "samples per block, the unit of resume and of the ranks' shares (default: samples/64, "
                    "between 1 and 1000; 1 for sweep case on the file's own manoeuvre); the summary does "
                    "not depend on it")
        ->check(whole_number(1, 1'000'000));
    sub->footer(
        "exit codes: 0 ok, 1 a sample failed or a write failed, 2 bad usage.\n"
        "MPI: mpirun -np N gyrobench sweep ... (ranks x --threads); built with " +
        (mpi_library_version().empty() ? std::string("no MPI (GYRO_WITH_MPI=OFF)") : mpi_library_version()) + ".");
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
                          "rel linf error against the case's reference (quantiles as bounds, to a bin of 1/50\n"
                          "decade) and the mean work.  A solver that does not apply to the case is refused before\n"
                          "any sample runs.");
  mc->add_option("--case", set->case_id, "a case with a 'seed' parameter")->required()->type_name("ID");
  mc->add_option("--samples", set->samples, "runs")->check(whole_number(1, 2'000'000'000))->capture_default_str();
  mc->add_option("--solver", set->solver, "one of the ids of 'gyrobench list' (default: the exact propagator)")
      ->type_name("ID");
  common(mc);
  auto* cs = cmd->add_subcommand(
      "case",
      "a design sweep: a case file's instrument over a grid of its parameters\n\n"
      "The case file's Roitenberg vertical with one or two of its [instrument] parameters varied over\n"
      "a grid (--vary KEY=LO:HI:N, KEY one of s, damping_time_min, k, r, free_period_min; a value\n"
      "replaces the file's way of giving the same quantity), each point solved on the file's\n"
      "manoeuvre, or with --samples M on M manoeuvres drawn from its [random_manoeuvre] (the same M\n"
      "at every point); a settled start is settled for each point's instrument and manoeuvre.  Per\n"
      "point, the largest over its manoeuvres of: the tilt |alpha + i beta|, |alpha|, |beta| and\n"
      "section 7's ballistic deviation |W| beside Bulgakov's W_m(inf) (7.37), in arc minutes.  With\n"
      "--out, the folder also holds report/: the table (grid.csv) and the heat maps of the plane.");
  cs->add_option("--case-file", set->case_file, "a case file of Roitenberg's vertical (docs/case-files.md)")
      ->required()
      ->type_name("FILE")
      ->check(path_name());
  cs->add_option("--vary", set->vary, "KEY=LO:HI:N, once or twice (a line or a plane)")
      ->required()
      ->type_name("KEY=LO:HI:N");
  cs->add_option("--samples", set->manoeuvres,
                 "manoeuvres per grid point, draws 0..M-1 of the case file's [random_manoeuvre] (default: the "
                 "file's own [manoeuvre], one per point)")
      ->check(whole_number(1, 100'000'000))
      ->type_name("M");
  cs->add_option("--solver", set->solver, "the solver of every point (default: expm, the exact propagator)")
      ->type_name("ID");
  common(cs);
  return [set, grid, mc] {
    if (set->resume && set->out.empty()) throw UsageError("sweep: --resume needs --out DIR");
    if (grid->parsed()) return ballistic_grid(*set);
    return mc->parsed() ? monte_carlo(*set) : design(*set);
  };
}

}  // namespace gyro::cli
