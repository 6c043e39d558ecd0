// gyrobench study FILE --out DIR: a short report of one case file — its deviations against time,
// their largest values, Roitenberg §7's worst-case bound beside them, and the cheapest solver to
// each accuracy target (include/gyrobench/sweeps/study.hpp computes, the report library
// renders).  The folder is handled as `report` handles its own: replaced only if it is ours,
// built beside it and moved into place at the end.
#include "args.hpp"
#include "environment.hpp"
#include "output.hpp"

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/report/report.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/sweeps/study.hpp"

#include <fmt/format.h>
#include <fnmatch.h>

#include <cstdio>

namespace gyro::cli {

namespace {

struct StudySettings {
  std::string file, out_dir, solver_glob = "*";
  std::vector<double> targets;
  long repetitions = 5;
};

int study(const StudySettings& set) {
  report::GnuplotRenderer gnuplot;
  const std::string gnuplot_version = gnuplot.version();
  if (gnuplot_version.empty()) throw FailureError("gnuplot is not installed (Debian: apt-get install gnuplot-nox)");
  // The file first: a bad case file is an error before any work, and leaves DIR untouched.
  const CaseFileSpec spec = load_case_spec(set.file);
  StudyOptions opt;
  if (!set.targets.empty()) opt.targets = set.targets;
  for (double t : opt.targets)
    if (!(t > 0 && t < 1)) throw UsageError(fmt::format("study: --target {} must be in (0, 1)", t));
  opt.repetitions = static_cast<int>(set.repetitions);
  for (const auto& s : solver_list())
    if (fnmatch(set.solver_glob.c_str(), s.id.c_str(), 0) == 0) opt.solvers.push_back(&s);
  if (opt.solvers.empty()) throw UsageError("study: no solver matches '" + printable(set.solver_glob) + "'");
  std::vector<std::string> inputs;
  for (const auto& in : spec.inputs) inputs.push_back(in.file);
  check_not_an_input(set.out_dir, "study: --out", inputs, true);
  ReportTarget out(set.out_dir, "study");
  opt.progress = [](const std::string& what) { std::fprintf(stderr, "study: %s\n", what.c_str()); };
  StudyDocument doc = run_study(spec, opt);
  doc.environment = build_environment();
  const report::Report rep = report::build_study_report(doc, gnuplot_version);
  report::write_report(rep, out.tmp(), gnuplot);
  out.commit();
  std::fprintf(stderr, "study: written to %s\n", out.target().string().c_str());
  return kExitOk;
}

}  // namespace

Action add_study(CLI::App& app) {
  auto* cmd = app.add_subcommand("study");
  cmd->description(
      "a short report of one case file: deviations, the section 7 bound, the cheapest solver\n\n"
      "Solves the case file's instrument on its manoeuvre by the exact propagator and writes DIR/:\n"
      "index.md and index.html with the deviations against time (figure), their largest values in\n"
      "arc minutes, the ballistic deviation W (7.12) beside Bulgakov's worst-case bound W_m(inf)\n"
      "(7.37) for the track's velocities, and every solver's work against the error it reaches, with\n"
      "the cheapest solver (CPU time, RHS evaluations) to each --target; study.json (the results\n"
      "schema, gyrobench.study), deviations.csv, costs.csv, cheapest.csv.  Needs gnuplot.");
  auto set = std::make_shared<StudySettings>();
  cmd->add_option("FILE", set->file, "the case file (TOML; docs/case-files.md)")->required()->check(path_name());
  cmd->add_option("--out", set->out_dir, "the study folder DIR (replaced only if it is ours, as for 'report')")
      ->required()
      ->type_name("DIR")
      ->check(path_name());
  cmd->add_option("--solver", set->solver_glob, "only solvers whose id matches (shell pattern)")
      ->type_name("GLOB")
      ->capture_default_str();
  cmd->add_option("--target", set->targets,
                  "an accuracy target (relative linf error), repeatable (default: 1e-6 and 1e-10)")
      ->type_name("ERR")
      ->check(finite_number());
  cmd->add_option("--repetitions", set->repetitions, "timed batches per setting; the median is reported")
      ->type_name("N")
      ->check(whole_number(1, 101))
      ->capture_default_str();
  cmd->footer(
      "DIR is replaced only if it does not exist, is empty, or holds a report or study of gyrobench's\n"
      "(its .gyrobench-report lists the files it wrote, and it holds no other); it is built beside DIR and moved into\n"
      "place at the end, so an error or an interrupt leaves the previous DIR as it was.\n\n"
      "exit codes: 0 written, 1 an error while writing, 2 bad usage or a bad case file.");
  return [set] { return study(*set); };
}

}  // namespace gyro::cli
