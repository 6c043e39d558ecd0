#include "args.hpp"
#include "environment.hpp"
#include "output.hpp"

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/cases/equations.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/verify.hpp"
#include "gyrobench/verify/verify_run.hpp"

#include <fmt/format.h>
#include <fnmatch.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace gyro::cli {

namespace {

struct VerifySettings {
  std::string case_glob = "*", solver_glob = "*", json_path, case_file;
  CLI::Option *case_option = nullptr, *solver_option = nullptr;
};

bool matches(const std::string& pattern, const std::string& id) { return fnmatch(pattern.c_str(), id.c_str(), 0) == 0; }

int verify(const VerifySettings& set) {
  const std::string &case_glob = set.case_glob, &solver_glob = set.solver_glob, &json_path = set.json_path;
  std::vector<const Case*> cases;
  std::vector<const Solver*> solvers;
  LoadedCase loaded;
  if (!set.case_file.empty()) {
    // One case of the user's, with the solvers its file names (unless --solver says otherwise).
    if (set.case_option->count()) throw UsageError("verify: give --case or --case-file, not both");
    loaded = load_case_file(set.case_file);
    cases.push_back(loaded.c.get());
    if (!loaded.solvers.empty() && !set.solver_option->count()) {
      for (const auto& id : loaded.solvers) {
        const Solver* s = find_solver(id);
        if (!s) throw UsageError("verify: " + set.case_file + ": solvers: unknown solver '" + printable(id) + "'");
        solvers.push_back(s);
      }
    }
  } else {
    for (const auto& c : case_list())
      if (matches(case_glob, c->info().id)) cases.push_back(c.get());
  }
  if (solvers.empty())
    for (const auto& s : solver_list())
      if (matches(solver_glob, s.id)) solvers.push_back(&s);
  if (!json_path.empty()) {  // before the work
    check_output_file(json_path, "verify: --json");
    std::vector<std::string> inputs;
    for (const auto& in : loaded.inputs) inputs.push_back(in.file);
    check_not_an_input(json_path, "verify: --json", inputs);
  }
  if (cases.empty()) throw UsageError("verify: no case matches '" + case_glob + "'");
  if (solvers.empty()) throw UsageError("verify: no solver matches '" + solver_glob + "'");

  int passed = 0, failed = 0, na = 0, findings = 0, observations = 0;
  std::printf("%-17s %-24s %-10s %-15s %s\n", "case", "solver", "check", "verdict", "measured");
  const bool tty = isatty(fileno(stderr));
  // One line per solver check and per claim (a claim's id in the solver column, check "claim").
  auto line = [&](const std::string& case_id, const std::string& who, const std::string& check, Verdict v,
                  const std::string& detail) {
    if (v == Verdict::not_judged)  // a rule that set no verdict: gyrobench's own error, not a row
      throw InternalError("the check " + case_id + " / " + who + " / " + check + " was never judged");
    if (tty) std::fprintf(stderr, "\r\033[K");
    std::printf("%-17s %-24s %-10s %-15s %s\n", case_id.c_str(), who.c_str(), check.c_str(),
                std::string(verdict_name(v)).c_str(), detail.c_str());
    std::fflush(stdout);
    switch (v) {
      case Verdict::not_judged:  // refused above
      case Verdict::pass:
        ++passed;
        break;
      case Verdict::fail:
        ++failed;
        break;
      case Verdict::not_applicable:
        ++na;
        break;
      case Verdict::finding:
        ++findings;
        break;
    }
  };
  VerifyCallbacks cb;
  cb.on_check = [&](const VerifyRow& r) { line(r.case_id, r.solver, r.check, r.verdict, r.detail); };
  cb.on_claim = [&](const ClaimRecord& c) {
    line(c.case_id, c.claim, "claim", c.verdict, c.detail);
    // A claim with no source is the harness's own observation, not a paper's statement: its
    // finding is counted apart from the papers' (the report's tally does the same).
    if (c.verdict == Verdict::finding && c.source.empty()) --findings, ++observations;
  };
  if (tty)
    cb.on_progress = [&](const std::string& c, const std::string& s, std::size_t done, std::size_t total) {
      std::fprintf(stderr, "\r[%zu/%zu] %s × %s ...\033[K", done, total, c.c_str(), s.c_str());
    };
  // With --json, the cases' own figures and tables too: the file is all a report needs (--from).
  VerifyDocument doc = run_verification(cases, solvers, !json_path.empty(), cb);
  doc.environment = build_environment();  // what made these numbers, stored beside them
  if (tty) std::fprintf(stderr, "\r\033[K");
  // Every built-in case ran: every numbered equation of the papers must be accounted for, and
  // every cross-reference of their text judged.
  if (set.case_file.empty() && cases.size() == case_list().size()) {
    doc.equations = account_equations(doc.claims, doc.cases);
    int accounted = 0, numbered = 0, text = 0;
    for (const EquationRecord& e : doc.equations) {
      (e.text ? text : numbered) += 1;
      if (e.problem.empty())
        accounted += !e.text;
      else
        line(e.paper.substr(0, e.paper.find(' ')), e.equation, "equation", Verdict::fail, e.problem);
    }
    std::printf(
        "equations: %d of %d numbered equations accounted for, and %d statements of the text between them "
        "(the report's equations.csv)\n",
        accounted, numbered, text);
    doc.cross_references = account_cross_references();
    int wrong = 0;
    for (const CrossReferenceRecord& r : doc.cross_references) {
      wrong += r.verdict == "wrong";
      if (!r.problem.empty()) line(r.paper.substr(0, r.paper.find(' ')), r.id, "reference", Verdict::fail, r.problem);
    }
    std::printf("cross-references: %zu of both papers, %d wrong (the report's cross_references.csv)\n",
                doc.cross_references.size(), wrong);
  }
  if (!json_path.empty()) write_output_file(json_path, verify_document_json(doc));
  const std::string own = observations ? fmt::format(", {} observations (no paper's statement)", observations) : "";
  std::printf("verify: %d checks passed, %d failed, %d not applicable, %d findings%s\n", passed, failed, na, findings,
              own.c_str());
  return failed ? kExitFailed : kExitOk;
}

}  // namespace

Action add_verify(CLI::App& app) {
  auto* cmd = app.add_subcommand("verify");
  cmd->description(
      "run every case with every applicable solver against its reference\n\n"
      "Runs every case (default parameters) with every solver and checks it against the case's\n"
      "reference:\n"
      "  expm                      rel linf error <= 1e-12\n"
      "  adaptive solvers          rel linf error <= max(1e-8, 2 sqrt(N) 1e-10 steps) at rtol 1e-10\n"
      "                            (the sum of the local errors); the error falls as rtol falls\n"
      "                            over 1e-4..1e-12 (fitted slope; where too few rungs inform it,\n"
      "                            the work must grow: the same work is \"ignores its tolerance\");\n"
      "                            dense output checked at 100\n"
      "                            points for dense steppers\n"
      "  fixed-step solvers        observed order from step halving = declared order +- 0.15\n"
      "A solver that cannot treat a case is listed as \"not applicable\" with the reason.\n"
      "Asymptotic cases are judged by their claims instead: the printed approximation against the\n"
      "exact solution of the model on a ladder of the small parameter, the observed order beside the\n"
      "expected one, printed numbers beside computed ones.  A claim that does not hold as printed is\n"
      "a \"finding\" (reported with its numbers; it does not fail the run).");
  auto set = std::make_shared<VerifySettings>();
  set->case_option =
      cmd->add_option("--case", set->case_glob, "only cases whose id matches (shell pattern, e.g. 'r5-*')")
          ->type_name("GLOB")
          ->capture_default_str();
  set->solver_option = cmd->add_option("--solver", set->solver_glob, "only solvers whose id matches")
                           ->type_name("GLOB")
                           ->capture_default_str();
  cmd->add_option("--case-file", set->case_file,
                  "instead of the built-in cases: one case file of your own (TOML; docs/case-files.md), "
                  "with the solvers it names (default: every solver; --solver overrides)")
      ->type_name("FILE")
      ->check(path_name());
  cmd->add_option(
         "--json", set->json_path,
         "also write every check and claim, the cases' figures and tables and the environment to FILE "
         "in the results schema (gyrobench.verify, schema_version 1; docs/results-schema.md lists the fields): "
         "checked before the work (a folder, a missing parent folder or a file the command reads is refused), "
         "written whole "
         "through a temporary file renamed over FILE")
      ->type_name("FILE")
      ->check(path_name());
  cmd->footer("exit codes: 0 every check passed, 1 a check failed, 2 bad usage.");
  return [set] { return verify(*set); };
}

}  // namespace gyro::cli
