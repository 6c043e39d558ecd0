// The papers' numbered equations: how many each paper's sections have, how many a claim checks,
// how many carry a reason instead, and any left unaccounted; and the papers' cross-references.
#include "equations_section.hpp"

#include "gyrobench/report/document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>

namespace gyro::report {

namespace {

std::string joined(const std::vector<std::string>& v, const std::string& by = " ") {
  return std::accumulate(v.begin(), v.end(), std::string(),
                         [&by](std::string a, const std::string& b) { return a.empty() ? b : a + by + b; });
}

}  // namespace

void add_equations_section(Report& out, const VerifyDocument& results) {
  if (results.equations.empty()) return;
  Table csv{"equations", "", {"paper", "equation", "section", "kind", "claims", "cases", "reason", "problem"}, {}};
  // Per paper and section: equations, checked by a claim, with a reason, with a problem.
  std::map<std::pair<std::string, std::string>, std::array<int, 4>> tally;
  std::vector<std::vector<std::string>> problems;
  int text_rows = 0;
  for (const EquationRecord& e : results.equations) {
    csv.rows.push_back({e.paper, e.equation, e.section, e.text ? "text" : "numbered", joined(e.claims), joined(e.cases),
                        e.reason, e.problem});
    if (e.text) {
      ++text_rows;
      continue;
    }
    auto& t = tally[{e.paper, e.section}];
    ++t[0];
    const bool checked = std::any_of(e.claims.begin(), e.claims.end(), [](const std::string& c) {
      return c.find(" (not measured)") == std::string::npos;
    });
    t[1] += checked;
    t[2] += !checked && e.problem.empty();
    t[3] += !e.problem.empty();
    if (!e.problem.empty()) problems.push_back({e.paper, e.equation, e.problem});
  }
  Doc& d = out.doc;
  d.h(2, "The papers' equations");
  d.p(
      fmt::format("Every numbered equation of both papers ({} in all, listed from the papers' text by "
                  "scripts/scan-equations.py), with the claims that check it or the reason it has none: a definition, "
                  "a case's model or reference checked by every solver, a step measured through the result it leads "
                  "to. verify fails when an equation has neither. One row an equation in equations.csv, and one for "
                  "each of the {} claims on the text between the equations (kind text: where a maximum occurs, "
                  "which equation a step cites, a printed number).",
                  results.equations.size() - static_cast<std::size_t>(text_rows), text_rows));
  std::vector<std::vector<std::string>> rows;
  for (const auto& [key, t] : tally)
    rows.push_back({key.first, key.second, std::to_string(t[0]), std::to_string(t[1]), std::to_string(t[2]),
                    std::to_string(t[3])});
  d.table({"paper", "section", "equations", "checked by a claim", "a reason instead", "unaccounted"}, rows);
  if (!problems.empty()) d.table({"paper", "equation", "problem"}, problems);
  out.files.emplace_back("equations.csv", csv_table(csv));
}

void add_systems_section(Report& out, const VerifyDocument& results) {
  // The systems in the order their first case comes, each with its cases and their claims; a
  // claim about another system than its case's (ClaimRecord::system) counts under that one, which
  // lists the case with the claims' ids.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const CaseRecord*>> cases;
  std::map<std::string, const CaseRecord*> by_id;
  for (const CaseRecord& c : results.cases) {
    by_id[c.id] = &c;
    if (c.system.empty()) continue;
    if (!cases.count(c.system)) order.push_back(c.system);
    cases[c.system].push_back(&c);
  }
  if (order.empty()) return;
  struct Tally {
    int measured = 0, findings = 0;
    std::vector<std::string> claims;  // the ids of claims counted here from another system's case
  };
  std::map<std::pair<std::string, std::string>, Tally> claims;  // (system, case) -> its claims
  std::map<std::string, std::vector<std::string>> borrowed;     // system -> cases lent by another
  for (const ClaimRecord& c : results.claims) {
    if (c.verdict == Verdict::not_applicable || !by_id.count(c.case_id)) continue;
    const std::string& system = c.system.empty() ? by_id[c.case_id]->system : c.system;
    Tally& t = claims[{system, c.case_id}];
    ++t.measured;
    t.findings += c.verdict == Verdict::finding && !c.source.empty();
    if (c.system.empty()) continue;
    if (!cases.count(system) && !borrowed.count(system)) order.push_back(system);
    auto& lent = borrowed[system];
    if (t.claims.empty() && std::find(lent.begin(), lent.end(), c.case_id) == lent.end()) lent.push_back(c.case_id);
    t.claims.push_back(c.claim);
  }
  std::vector<std::vector<std::string>> rows;
  for (const std::string& s : order) {
    std::string ids, where;
    int measured = 0, findings = 0;
    const auto add = [&](const CaseRecord& c, const std::string& what) {
      const Tally& t = claims[{s, c.id}];
      ids += (ids.empty() ? "" : ", ") + c.id;
      if (!t.claims.empty()) ids += " (its claims " + joined(t.claims, ", ") + ")";
      where += (where.empty() ? "" : "; ") + what;
      measured += t.measured;
      findings += t.findings;
    };
    for (const CaseRecord* c : cases[s])
      add(*c, c->paper + " " + c->section + " " + c->equations.text_beside(c->paper));
    for (const std::string& id : borrowed[s]) {
      std::string sources;
      for (const ClaimRecord& c : results.claims)
        if (c.case_id == id && c.system == s && !c.source.empty() && sources.find(c.source.text()) == std::string::npos)
          sources += (sources.empty() ? "" : "; ") + c.source.text();
      add(*by_id[id], sources);
    }
    rows.push_back({s, ids, where, std::to_string(measured), std::to_string(findings)});
  }
  Doc& d = out.doc;
  d.h(2, "The papers' systems");
  d.p("Every system the papers write the equations of, or compare with, and the cases built on it: the model each "
      "case integrates is that system's, and its claims are the papers' statements about it.  The systems the papers "
      "only compare with (Bulgakov's one-gyro gyropendulum; the gyrocompass of Schuler's period, whose "
      "equilibrium m1-deflection's claims measure) are derived here the way the papers derive theirs; a claim about "
      "another system than its case's is counted under that system, with its id.  A statement no case measures is "
      "under \"The papers' statements not measured\", with the reason.");
  d.table({"system", "cases", "where in the papers", "claims measured", "findings"}, rows);
}

void add_cross_references_section(Report& out, const VerifyDocument& results) {
  if (results.cross_references.empty()) return;
  Table csv{"cross_references",
            "",
            {"paper", "id", "section", "reference", "verdict", "should_be", "use", "context", "problem"},
            {}};
  std::map<std::pair<std::string, std::string>, std::array<int, 3>> tally;  // references, right, wrong
  std::vector<std::vector<std::string>> wrong, problems;
  for (const CrossReferenceRecord& r : results.cross_references) {
    csv.rows.push_back({r.paper, r.id, r.section, r.reference, r.verdict, r.should_be, r.use, r.context, r.problem});
    auto& t = tally[{r.paper, r.section}];
    ++t[0];
    t[1] += r.verdict == "right";
    t[2] += r.verdict == "wrong";
    if (r.verdict == "wrong") wrong.push_back({r.paper, r.section, r.reference, r.should_be, r.use});
    if (!r.problem.empty()) problems.push_back({r.paper, r.id, r.problem});
  }
  Doc& d = out.doc;
  d.h(2, "The papers' cross-references");
  d.p(fmt::format(
      "Every reference the text of either paper makes to a numbered equation, a section, a figure or a table ({} in "
      "all; scripts/scan-references.py lists them from the papers' text and checks that cases/cross_references.tsv "
      "has one row for each), with what the sentence uses it for and a verdict: right, or wrong with the reference "
      "it should have been.  A figure's drawing is not in the machine-read text: its reference is judged by the "
      "figure's place and the text around it.  verify fails on a row without a verdict.  One row a reference in "
      "cross_references.csv.",
      results.cross_references.size()));
  std::vector<std::vector<std::string>> rows;
  for (const auto& [key, t] : tally)
    rows.push_back({key.first, key.second, std::to_string(t[0]), std::to_string(t[1]), std::to_string(t[2])});
  d.table({"paper", "section", "references", "right", "wrong"}, rows);
  if (!wrong.empty()) d.table({"paper", "section", "printed", "should be", "why"}, wrong);
  if (!problems.empty()) d.table({"paper", "id", "problem"}, problems);
  out.files.emplace_back("cross_references.csv", csv_table(csv));
}

}  // namespace gyro::report
