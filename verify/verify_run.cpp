#include "gyrobench/verify/verify_run.hpp"

#include "gyrobench/ode/interrupt.hpp"
#include "gyrobench/verify/verify.hpp"

namespace gyro {

CaseRecord case_record(const Case& c, const ParamMap& params, bool figures) {
  const CaseInfo info = c.info();
  CaseRecord r;
  r.id = info.id;
  r.title = info.title;
  r.paper = info.paper;
  r.section = info.section;
  r.equations = info.equations;
  r.kind = std::string(kind_name(info.kind));
  r.reference = info.reference;
  r.system = info.system;
  for (const auto& [k, v] : params) r.parameters.emplace_back(k, v);
  if (figures) {
    r.figures = c.figures(params);
    r.tables = c.tables(params);
  }
  return r;
}

SolverRecord solver_record(const SolverInfo& s) {
  return {s.id,
          std::string(kind_name(s.kind)),
          s.order,
          s.stiff,
          s.family,
          s.description,
          std::string(order_kind_name(s.order_kind)),
          std::string(origin_name(s.origin)),
          s.peer};
}

VerifyDocument run_verification(const std::vector<const Case*>& cases, const std::vector<const Solver*>& solvers,
                                bool figures, const VerifyCallbacks& cb) {
  std::vector<CaseAt> at;
  for (const Case* c : cases) at.push_back({c, {}});
  return run_verification(at, solvers, figures, cb);
}

VerifyDocument run_verification(const std::vector<CaseAt>& cases, const std::vector<const Solver*>& solvers,
                                bool figures, const VerifyCallbacks& cb) {
  VerifyDocument doc;
  for (const Solver* s : solvers) doc.solvers.push_back(solver_record(*s));
  std::size_t done = 0;
  const std::size_t total = cases.size() * solvers.size();
  for (const auto& [c, overrides] : cases) {
    const ParamMap params = resolve_params(*c, overrides);
    doc.cases.push_back(case_record(*c, params, figures));
    VerifyDocument claims = verify_claims(*c, overrides);  // the printed statements behind the case
    for (auto& r : claims.checks) {
      if (cb.on_check) cb.on_check(r);
      doc.checks.push_back(std::move(r));
    }
    for (auto& cl : claims.claims) {
      if (cb.on_claim) cb.on_claim(cl);
      doc.claims.push_back(std::move(cl));
    }
    if (c->info().kind == CaseKind::asymptotic) {
      done += solvers.size();
      continue;
    }
    auto run = build_case(*c, overrides);
    for (const Solver* s : solvers) {
      interruption_point_now();
      if (cb.on_progress) cb.on_progress(c->info().id, s->id, ++done, total);
      if (s == c->reference_solver()) {  // the reference is not judged against itself
        VerifyRow r;
        r.case_id = c->info().id;
        r.solver = s->id;
        r.check = "accuracy";
        r.verdict = Verdict::not_applicable;
        r.detail = "it computes this case's reference (" + c->info().reference + ")";
        if (cb.on_check) cb.on_check(r);
        doc.checks.push_back(std::move(r));
        continue;
      }
      for (auto& r : verify_solver(c->info().id, *run, *s)) {
        if (cb.on_check) cb.on_check(r);
        doc.checks.push_back(std::move(r));
      }
    }
  }
  return doc;
}

}  // namespace gyro
