#include "args.hpp"
#include "output.hpp"

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/metrics.hpp"
#include "gyrobench/verify/run_case.hpp"
#include "gyrobench/verify/verify.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace gyro::cli {

namespace {

struct RunSettings {
  std::string case_id, solver_id, case_file;
  std::vector<std::string> sets;
  SolverOptions opt;
  bool json = false, csv = false, complex_form = false;
  CLI::Option *atol = nullptr, *dt = nullptr;  // given or derived
};

// --set NAME=VALUE, repeatable, one name each.
ParamMap parse_sets(const std::vector<std::string>& given) {
  ParamMap sets;
  for (const std::string& kv : given) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set expects name=value, got '" + printable(kv) + "'");
    const std::string name = kv.substr(0, eq);
    if (sets.count(name)) throw UsageError("--set " + printable(name) + " is given twice");
    sets[name] = parse_number(std::string_view(kv).substr(eq + 1), "--set " + name);
  }
  return sets;
}

// What one run printed: the solve, its errors, what it ran with.
struct Printed {
  const RunSettings& r;
  const SolverInfo& s;
  const ParamMap& values;
  const CaseRun& run;
  const RunRequest& request;
  const CaseRunResult& result;
  const std::vector<std::string>& names;
  const RunOutput& out;
  const std::optional<ErrorMetrics>& err;
};

std::string json_text(const Printed& p) {
  return run_document_json(run_document(p.r.case_id, p.s, p.values, p.run, p.request, p.result));
}

std::string csv_text(const Printed& p) {
  const RunOutput& out = p.out;
  std::ostringstream o;
  o << 't';
  for (const auto& n : p.names) o << ',' << n;
  if (out.reference)
    for (const auto& n : p.names) o << ",ref_" << n;
  o << '\n';
  for (std::size_t i = 0; i < out.numeric.times.size(); ++i) {
    o << fmt::format("{:.17g}", out.numeric.times[i]);
    for (double x : out.numeric.states[i]) o << fmt::format(",{:.17g}", x);
    if (out.reference)
      for (double x : out.reference->states[i]) o << fmt::format(",{:.17g}", x);
    o << '\n';
  }
  return o.str();
}

std::string table_text(const Printed& p) {
  const RunOutput& out = p.out;
  const SolverOptions& opt = p.r.opt;
  const auto& names = p.names;
  std::ostringstream o;
  o << fmt::format("case {}, solver {} ({} form)", p.r.case_id.c_str(), p.s.id.c_str(),
                   p.r.complex_form ? "complex" : "real");
  if (p.s.kind == SolverKind::adaptive) o << fmt::format(", rtol {:.3g}, atol {:.3g}", opt.rtol, opt.atol);
  if (p.s.kind == SolverKind::fixed_step) o << fmt::format(", dt {:.6g} s", opt.dt);
  o << fmt::format("\n{:>12}", "t [s]");
  for (const auto& n : names) o << fmt::format(" {:>15}", n.c_str());
  if (out.reference)
    for (const auto& n : names) o << fmt::format(" {:>15}", ("ref " + n).c_str());
  if (out.reference) o << fmt::format(" {:>12}", "max |err|");
  o << '\n';
  for (std::size_t i = 0; i < out.numeric.times.size(); ++i) {
    o << fmt::format("{:12.6g}", out.numeric.times[i]);
    double e = 0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      o << fmt::format(" {:15.8e}", out.numeric.states[i][k]);
      if (out.reference) e = std::max(e, std::abs(out.numeric.states[i][k] - out.reference->states[i][k]));
    }
    if (out.reference)
      for (double x : out.reference->states[i]) o << fmt::format(" {:15.8e}", x);
    if (out.reference) o << fmt::format(" {:12.3e}", e);
    o << '\n';
  }
  if (const auto& err = p.err)
    o << fmt::format(
        "errors (abs, rel to {:.3e}): final {:.3e} / {:.3e}, linf {:.3e} / {:.3e}, l2 {:.3e} / {:.3e}, scd {:.2f}\n",
        err->scale, err->final_abs, err->final_rel, err->linf_abs, err->linf_rel, err->l2_abs, err->l2_rel, err->scd);
  o << fmt::format("work: {} rhs evals, {} jacobians, {} steps accepted, {} rejected, {} matrix exponentials\n",
                   out.counters.rhs_evals, out.counters.jacobian_evals, out.counters.steps_accepted,
                   out.counters.steps_rejected, out.counters.matrix_exponentials);
  return o.str();
}

int run_case(RunSettings& r) {
  // A built-in case by id, or a case file's.
  LoadedCase loaded;
  if (!r.case_file.empty()) {
    if (!r.case_id.empty()) throw UsageError("run: give a CASE or --case-file FILE, not both");
    loaded = load_case_file(r.case_file);
    r.case_id = loaded.c->info().id;
  } else if (r.case_id.empty()) {
    throw UsageError("run: which case? give a CASE (gyrobench list shows them) or --case-file FILE");
  }
  const std::string& case_id = r.case_id;
  const ParamMap sets = parse_sets(r.sets);
  const Case* c = loaded.c ? loaded.c.get() : find_case(case_id);
  if (!c) throw UsageError("unknown case '" + case_id + "' (gyrobench list shows them)");
  const Solver* s = find_solver(r.solver_id);
  if (!s) throw UsageError("unknown solver '" + r.solver_id + "' (gyrobench list shows them)");

  const ParamMap values = resolve_params(*c, sets);
  auto run = c->build(values);
  RunRequest request;
  request.rtol = r.opt.rtol;
  if (r.atol->count() > 0) request.atol = r.opt.atol;
  if (r.dt->count() > 0) request.dt = r.opt.dt;
  request.complex_form = r.complex_form;
  const CaseRunResult result = run_case(case_id, *run, *s, request);
  r.opt = result.options;
  const RunOutput& out = result.out;
  if (out.status == SolveStatus::failed) {
    std::cerr << "gyrobench: solver " << s->id << " failed on " << case_id << ": " << out.message << '\n';
    return kExitFailed;
  }
  // The whole output is made first and written at once: a document is complete or absent.
  const Printed p{r, *s, values, *run, request, result, run->state_names(), out, result.errors};
  write_stdout(r.json ? json_text(p) : r.csv ? csv_text(p) : table_text(p));
  return kExitOk;
}

}  // namespace

Action add_run(CLI::App& app) {
  auto* cmd = app.add_subcommand("run");
  cmd->description(
      "run one case with one solver: trajectory, reference, errors, work counters\n\n"
      "Runs one case with one solver and prints the trajectory at the case's output times, the\n"
      "reference beside it, the error norms and the work counters.");
  auto r = std::make_shared<RunSettings>();
  cmd->add_option("case", r->case_id, "the case, one of the ids of 'gyrobench list'")->type_name("CASE");
  cmd->add_option("--case-file", r->case_file,
                  "instead of CASE: a case file of your own instrument and manoeuvre (TOML; docs/case-files.md); its "
                  "reference is the exact propagator")
      ->type_name("FILE")
      ->check(path_name());
  cmd->add_option("--solver", r->solver_id, "one of the ids of 'gyrobench list'")->required()->type_name("ID");
  cmd->add_option("--set", r->sets,
                  "name=value: set a parameter or initial value of the case (SI units; angles *_deg in degrees); "
                  "repeatable, one name each; 'gyrobench list --json' lists every case's parameters")
      ->type_name("NAME=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--rtol", r->opt.rtol, "adaptive solvers: relative tolerance, in [1e-15, 1)")
      ->check(finite_number())
      ->capture_default_str();
  r->atol = cmd->add_option("--atol", r->opt.atol,
                            "adaptive solvers: absolute tolerance, rad (default rtol times the case's state magnitude)")
                ->check(finite_number());
  r->dt =
      cmd->add_option("--dt", r->opt.dt, "fixed-step solvers: step size, s (default 0.025 / the case's fastest rate)")
          ->check(finite_number());
  cmd->add_flag("--complex", r->complex_form, "integrate the complex form (6.3)/(7.1) instead of the real form (2.12)");
  auto* json = cmd->add_flag("--json", r->json,
                             "JSON in the results schema (gyrobench.run): case, solver, "
                             "state_names, times, states, reference, errors, counters");
  auto* csv = cmd->add_flag("--csv", r->csv, "CSV: t, the states, the reference states");
  json->excludes(csv);
  cmd->footer(
      "exit codes: 0 ok, 1 the solver failed (step limit, non-finite state), 2 bad usage or input\n"
      "(unknown case, solver or parameter, a value that is not a number or is non-physical, a\n"
      "solver not applicable to the case).");
  return [r] { return run_case(*r); };
}

}  // namespace gyro::cli
