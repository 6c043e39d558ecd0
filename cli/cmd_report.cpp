// gyrobench report: stored results (verify --json, the benchmarks' JSON) rendered into a report
// folder by the report library (include/gyrobench/report).  This command owns what concerns the
// folder: it is replaced only if it is ours, built in a temporary folder next to it and moved
// into place at the end, so an error or an interrupted run leaves the previous report as it was.
#include "args.hpp"
#include "environment.hpp"
#include "output.hpp"

#include "gyrobench/cases/equations.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/report/report.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/verify_run.hpp"

#include <cstdio>
#include <iostream>
#include <optional>

namespace gyro::cli {

namespace {

struct ReportSettings {
  std::string out_dir, bench_file, from_file, battery_file, scores_file;
  std::vector<std::string> sweep_files;
};

int report_folder(const ReportSettings& set) {
  const std::string &out_dir = set.out_dir, &bench_file = set.bench_file, &from_file = set.from_file;
  report::GnuplotRenderer gnuplot;
  const std::string gnuplot_version = gnuplot.version();
  if (gnuplot_version.empty()) throw FailureError("gnuplot is not installed (Debian: apt-get install gnuplot-nox)");
  // Read first: a bad input file is an error before any work, and leaves DIR untouched.
  std::optional<BenchDocument> bench;
  std::optional<VerifyDocument> stored;
  try {
    if (!bench_file.empty()) bench = read_google_benchmark(bench_file);
  } catch (const ResultsError& e) {
    throw UsageError(std::string("report: --bench ") + e.what());
  }
  try {
    if (!from_file.empty()) stored = read_verify_document(from_file);
  } catch (const ResultsError& e) {
    throw UsageError(std::string("report: --from ") + e.what());
  }
  if (stored && stored->cases.empty()) throw UsageError("report: --from " + from_file + ": no cases in it");
  std::optional<BatteryDocument> battery;
  try {
    if (!set.battery_file.empty()) battery = read_battery_document(set.battery_file);
  } catch (const ResultsError& e) {
    throw UsageError(std::string("report: --battery ") + e.what());
  }
  std::optional<ScoresDocument> scores;
  try {
    if (!set.scores_file.empty()) scores = read_scores_document(set.scores_file);
  } catch (const ResultsError& e) {
    throw UsageError(std::string("report: --scores ") + e.what());
  }
  std::vector<SweepDocument> designs;
  for (const std::string& file : set.sweep_files) {
    try {
      designs.push_back(read_sweep_document(file));
    } catch (const ResultsError& e) {
      throw UsageError(std::string("report: --sweep ") + e.what());
    }
    if (designs.back().sweep != "case")
      throw UsageError("report: --sweep " + file + ": a '" + designs.back().sweep +
                       "' sweep; give the summary.json of 'gyrobench sweep case'");
  }
  std::vector<std::string> inputs = set.sweep_files;
  inputs.push_back(bench_file);
  inputs.push_back(from_file);
  inputs.push_back(set.battery_file);
  inputs.push_back(set.scores_file);
  check_not_an_input(out_dir, "report: --out", inputs, true);
  // Validates DIR (only an empty folder or a report of ours is replaced), cleans up after
  // killed runs, and arms the interrupt cleanup of the temporary folder.
  ReportTarget out(out_dir);

  VerifyDocument doc;
  if (stored) {
    doc = std::move(*stored);
  } else {
    std::vector<const Case*> cases;
    for (const auto& c : case_list()) cases.push_back(c.get());
    std::vector<const Solver*> solvers;
    for (const auto& s : solver_list()) solvers.push_back(&s);
    VerifyCallbacks cb;
    std::string last;
    cb.on_progress = [&](const std::string& c, const std::string&, std::size_t, std::size_t) {
      if (c != last) std::fprintf(stderr, "report: verifying %s\n", (last = c).c_str());
    };
    doc = run_verification(cases, solvers, true, cb);
    doc.equations = account_equations(doc.claims, doc.cases);
    doc.cross_references = account_cross_references();
    doc.environment = build_environment();
  }
  report::Report rep;
  try {
    rep = report::build_report(doc, bench ? &*bench : nullptr, gnuplot_version, designs, battery ? &*battery : nullptr,
                               scores ? &*scores : nullptr);
  } catch (const report::ReportInputError& e) {
    throw UsageError("report: " + (from_file.empty() ? std::string() : from_file + ": ") + e.what());
  }
  report::write_report(rep, out.tmp(), gnuplot, [](std::size_t i, std::size_t n, const std::string& stem) {
    std::fprintf(stderr, "report: [%zu/%zu] %s\n", i + 1, n, stem.c_str());
  });
  out.commit();
  std::fprintf(stderr, "report: written to %s\n", out.target().string().c_str());
  return kExitOk;
}

}  // namespace

Action add_report(CLI::App& app) {
  auto* cmd = app.add_subcommand("report");
  cmd->description(
      "write the report folder: tables, figures, the papers' audit\n\n"
      "Renders the results of a verification (every case with every applicable solver under the\n"
      "rules of 'gyrobench verify', and every claim) into DIR/: index.md and a self-contained\n"
      "index.html (figures beside it in DIR/figures, PNG and SVG, with their data and gnuplot\n"
      "scripts), results.json, accuracy.csv, ladders.csv, claims.csv, paper_audit.csv (every\n"
      "printed number and claim of the papers that the cases cover, beside what gyrobench\n"
      "computes), equations.csv (every numbered equation of the papers with the claims that\n"
      "check it or the reason it has none) and cross_references.csv (every reference of the\n"
      "papers' text to an equation, section, figure or table, with its verdict).  Needs gnuplot\n"
      "(Debian: gnuplot-nox).");
  auto set = std::make_shared<ReportSettings>();
  cmd->add_option("--out", set->out_dir, "the report folder DIR (see below)")
      ->required()
      ->type_name("DIR")
      ->check(path_name());
  cmd->add_option("--from", set->from_file,
                  "the stored results of 'gyrobench verify --json FILE' (the results schema): nothing is solved, "
                  "the report is drawn from them.  Without it the report runs the verification of every case and "
                  "solver itself first")
      ->type_name("FILE")
      ->check(path_name());
  cmd->add_option("--sweep", set->sweep_files,
                  "the summary.json of a design sweep (gyrobench sweep case --out DIR), once per sweep: adds "
                  "its section, the table of every grid point and the heat maps (one sweep per case)")
      ->type_name("FILE")
      ->check(path_name());
  cmd->add_option("--battery", set->battery_file,
                  "the rows of the rules' battery (gyro_battery table --json FILE, schema gyrobench.battery): adds "
                  "the section 'The rules' battery', battery.csv and battery.json")
      ->type_name("FILE")
      ->check(path_name());
  cmd->add_option("--scores", set->scores_file,
                  "integrators from outside scored under the rules (benchmarks/python/score_scipy.py --out FILE, "
                  "schema gyrobench.scores): adds their section (SciPy under the same rules: verdicts, work beside "
                  "gyrobench's solvers at equal error), scores_checks.csv, scores_work.csv and scores.json")
      ->type_name("FILE")
      ->check(path_name());
  cmd->add_option("--bench", set->bench_file,
                  "Google Benchmark's JSON (--benchmark_out) of the wp/ benchmarks of "
                  "build/benchmarks/gyro_benchmarks: adds error against CPU time per case, the time-to-accuracy "
                  "table (targets 1e-6 and 1e-10), gyrobench against CVODE on the LTI cases, work_time.csv, "
                  "time_to_accuracy.csv and benchmarks.json (the rows in the results schema, gyrobench.bench)")
      ->type_name("FILE")
      ->check(path_name());
  cmd->footer(
      "DIR is replaced only if it does not exist, is empty, or is a report of gyrobench's (its file\n"
      ".gyrobench-report lists the files it wrote, and DIR holds no other); a file, a device, a symbolic\n"
      "link or any other folder is refused before any work, and a file of yours inside a report\n"
      "(notes.txt, say) stops the run until you move it.  The report is built in a temporary folder\n"
      "beside DIR and moved into place at the end: an error or an interrupt (Ctrl-C, TERM, HUP)\n"
      "removes it and leaves the previous DIR intact; the folder a killed run (KILL) leaves is\n"
      "removed by the next report.\n\n"
      "exit codes: 0 written (whatever the verdicts: they are in the report), 1 an error while\n"
      "writing (disk full, ...), 2 bad usage or bad input (DIR not ours, a bad --from, --bench,\n"
      "--battery or --scores file), 128 + the signal when interrupted.");
  return [set] { return report_folder(*set); };
}

}  // namespace gyro::cli
