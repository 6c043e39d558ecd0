#include "args.hpp"
#include "output.hpp"

#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verification/case.hpp"
#include "gyrobench/verification/json_writer.hpp"
#include "gyrobench/verification/verify.hpp"

#include <fnmatch.h>
#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <iostream>

namespace gyro::cli {

namespace {

const char* kHelp = R"(usage: gyrobench verify [--case GLOB] [--solver GLOB] [--json FILE]

Runs every case (default parameters) with every solver and checks it against the case's
reference:
  expm                      rel linf error <= 1e-12
  adaptive solvers          rel linf error <= max(1e-8, 2 sqrt(N) 1e-10 steps) at rtol 1e-10
                            (the sum of the local errors); the error falls as rtol falls
                            over 1e-4..1e-12 (fitted slope); dense output checked at 100
                            points for dense steppers
  fixed-step solvers        observed order from step halving = declared order +- 0.15
A solver that cannot treat a case is listed as "not applicable" with the reason.
Asymptotic cases are judged by their claims instead: the printed approximation against the
exact solution of the model on a ladder of the small parameter, the observed order beside the
expected one, printed numbers beside computed ones.  A claim that does not hold as printed is
a "finding" (reported with its numbers; it does not fail the run).

  --case GLOB     only cases whose id matches (shell pattern, e.g. 'r5-*')
  --solver GLOB   only solvers whose id matches
  --json FILE     also write every row, with its error norms and ladders, to FILE (checked
                  before the work: a folder or a missing parent folder is refused; written
                  whole, through a temporary file renamed over FILE)

exit codes: 0 every check passed, 1 a check failed, 2 bad usage.
)";

bool matches(const std::string& pattern, const std::string& id) {
  return fnmatch(pattern.c_str(), id.c_str(), 0) == 0;
}

void write_json(const std::string& path, const std::vector<VerifyRow>& rows) {
  // The whole document first (JsonWriter refuses a non-finite number before anything is
  // written), then one atomic write.
  std::ostringstream os;
  {
    JsonWriter w(os);
    w.begin_object().key("rows").begin_array();
    for (const auto& r : rows) {
      w.begin_object()
          .field("case", r.case_id)
          .field("solver", r.solver)
          .field("check", r.check)
          .field("verdict", verdict_name(r.verdict))
          .field("rule", r.rule)
          .field("detail", r.detail);
      if (r.observed) w.field("observed", *r.observed);
      if (r.expected) w.field("expected", *r.expected);
      if (r.errors) {
        w.key("errors").begin_object()
            .field("scale", r.errors->scale)
            .field("final_rel", r.errors->final_rel)
            .field("linf_rel", r.errors->linf_rel)
            .field("l2_rel", r.errors->l2_rel)
            .field("final_abs", r.errors->final_abs)
            .field("linf_abs", r.errors->linf_abs)
            .field("l2_abs", r.errors->l2_abs)
            .field("scd", r.errors->scd)
            .end_object();
      }
      w.key("counters").begin_object()
          .field("rhs_evals", r.counters.rhs_evals)
          .field("jacobian_evals", r.counters.jacobian_evals)
          .field("steps_accepted", r.counters.steps_accepted)
          .field("steps_rejected", r.counters.steps_rejected)
          .field("matrix_exponentials", r.counters.matrix_exponentials)
          .end_object();
      if (!r.ladder.empty()) {
        w.key("ladder").begin_array();
        for (const auto& p : r.ladder)
          w.begin_object().field("knob", p.knob).field("rel_error", p.rel_error).field("rhs_evals", p.rhs_evals).end_object();
        w.end_array();
      }
      w.end_object();
    }
    w.end_array().end_object();
    os << '\n';
  }
  write_output_file(path, os.str());
}

}  // namespace

int cmd_verify(Args& args) {
  std::string case_glob = "*", solver_glob = "*", json_path;
  while (!args.done()) {
    const auto a = args.next();
    if (is_help(a)) {
      std::cout << kHelp;
      return kExitOk;
    }
    if (a == "--case") case_glob = args.option(a);
    else if (a == "--solver") solver_glob = args.option(a);
    else if (a == "--json") json_path = args.option(a);
    else throw UsageError("verify: unknown option '" + std::string(a) + "'");
  }
  std::vector<const Case*> cases;
  for (const auto& c : case_list())
    if (matches(case_glob, c->info().id)) cases.push_back(c.get());
  std::vector<const SolverInfo*> solvers;
  for (const auto& s : solver_list())
    if (matches(solver_glob, s.id)) solvers.push_back(&s);
  if (!json_path.empty()) check_output_file(json_path, "verify: --json");  // before the work
  if (cases.empty()) throw UsageError("verify: no case matches '" + case_glob + "'");
  if (solvers.empty()) throw UsageError("verify: no solver matches '" + solver_glob + "'");

  std::vector<VerifyRow> rows;
  int passed = 0, failed = 0, na = 0, findings = 0;
  std::printf("%-17s %-24s %-10s %-15s %s\n", "case", "solver", "check", "verdict", "measured");
  std::size_t done = 0;
  const std::size_t total = cases.size() * solvers.size();
  const bool tty = isatty(fileno(stderr));
  auto emit = [&](std::vector<VerifyRow> batch) {
    for (auto& r : batch) {
      if (tty) std::fprintf(stderr, "\r\033[K");
      std::printf("%-17s %-24s %-10s %-15s %s\n", r.case_id.c_str(), r.solver.c_str(), r.check.c_str(),
                  std::string(verdict_name(r.verdict)).c_str(), r.detail.c_str());
      std::fflush(stdout);
      switch (r.verdict) {
        case Verdict::pass: ++passed; break;
        case Verdict::fail: ++failed; break;
        case Verdict::not_applicable: ++na; break;
        case Verdict::finding: ++findings; break;
      }
      rows.push_back(std::move(r));
    }
  };
  for (const Case* c : cases) {
    // Asymptotic cases are judged by their claims (the approximation against the exact
    // solution of the model); their reference is the approximation, so no solver rule applies.
    // Invariant cases have an exact reference: solver rows and claims both.
    emit(verify_claims(*c));  // the printed statements behind the case
    if (c->info().kind == CaseKind::asymptotic) {
      done += solvers.size();
      continue;
    }
    auto run = build_case(*c);
    for (const SolverInfo* s : solvers) {
      if (tty) std::fprintf(stderr, "\r[%zu/%zu] %s × %s ...\033[K", ++done, total, c->info().id.c_str(), s->id.c_str());
      emit(verify_solver(c->info().id, *run, *s));
    }
  }
  if (tty) std::fprintf(stderr, "\r\033[K");
  if (!json_path.empty()) write_json(json_path, rows);
  std::printf("verify: %d checks passed, %d failed, %d not applicable, %d findings\n", passed, failed, na, findings);
  return failed ? kExitFailed : kExitOk;
}

}  // namespace gyro::cli
