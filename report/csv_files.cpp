// The report's CSV files (case_section.hpp): one row per check, ladder point, claim and audited
// statement, and each case's own tables, every number as the results hold it.
#include "case_section.hpp"

namespace gyro::report {

void add_csv(Report& out, const std::vector<CaseSection>& sections) {
  Table a{"accuracy",
          "",
          {"case", "solver", "check", "verdict", "final_rel", "linf_rel", "l2_rel", "scd", "final_abs", "linf_abs",
           "l2_abs", "rhs_evals", "jacobian_evals", "steps_accepted", "steps_rejected", "matrix_exponentials",
           "observed", "expected", "detail"},
          {}};
  Table l{"ladders", "", {"case", "solver", "check", "parameter", "rel_error", "rhs_evals"}, {}};
  Table c{
      "claims",
      "",
      {"case", "claim", "verdict", "status", "rule", "source", "expected", "observed", "statement", "truth", "detail"},
      {}};
  Table au{"paper_audit",
           "",
           {"paper", "source", "case", "claim", "statement", "printed", "computed", "rel_diff", "status", "detail"},
           {}};
  auto e6 = [](double x) { return fmt::format("{:.6e}", x); };
  for (const auto& s : sections) {
    for (const VerifyRow* row : s.rows) {
      if (row->check == "claim") continue;
      std::vector<std::string> r = {row->case_id, row->solver, row->check, std::string(verdict_name(row->verdict))};
      if (const auto& e = row->errors)
        r.insert(r.end(), {e6(e->final_rel), e6(e->linf_rel), e6(e->l2_rel), fmt::format("{:.3f}", e->scd),
                           e6(e->final_abs), e6(e->linf_abs), e6(e->l2_abs)});
      else
        r.insert(r.end(), 7, std::string());
      const Counters& k = row->counters;
      r.insert(r.end(),
               {std::to_string(k.rhs_evals), std::to_string(k.jacobian_evals), std::to_string(k.steps_accepted),
                std::to_string(k.steps_rejected), std::to_string(k.matrix_exponentials), opt(row_observed(*row)),
                opt(row->expected), row->detail});
      a.rows.push_back(std::move(r));
      for (const auto& p : row->ladder)
        l.rows.push_back(
            {row->case_id, row->solver, row->check, e6(p.parameter), e6(p.rel_error), std::to_string(p.rhs_evals)});
    }
    const std::string& id = s.info->id;
    for (const ClaimRecord* cl : s.claims) {
      c.rows.push_back({id, cl->claim, std::string(verdict_name(cl->verdict)),
                        std::string(claim_status_name(cl->status)), std::string(claim_rule_id(cl->rule)),
                        cl->source.text(), opt(claim_expected(*cl)), opt(claim_observed(*cl)), cl->statement, cl->truth,
                        cl->detail});
      for (const auto& p : cl->ladder)
        l.rows.push_back({id, cl->claim, "claim", e6(p.parameter), e6(p.rel_error), "0"});
      if (!cl->source.empty())
        au.rows.push_back({s.info->paper, cl->source.text(), id, cl->claim, cl->statement, cl->printed, cl->computed,
                           opt(cl->rel_diff), std::string(claim_status_name(cl->status)), cl->detail});
    }
  }
  for (const auto& s : sections)
    for (const auto& t : s.info->tables) out.files.emplace_back(s.info->id + "-" + t.name + ".csv", csv_table(t));
  for (const Table* t : {&a, &l, &c, &au}) out.files.emplace_back(t->name + ".csv", csv_table(*t));
}

}  // namespace gyro::report
