// The account of the papers' numbered equations: each one's claims, cases and reason.
#include "gyrobench/cases/equations.hpp"

#include "tsv_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

namespace gyro {

extern const std::string_view kEquationTable;

namespace {

// "(5.30)" and nothing else: one equation, as a source cites it.
std::optional<EquationNumber> one_equation(const std::string& text) {
  if (text.empty() || text.front() != '(') return std::nullopt;
  try {
    const std::vector<EquationNumber> eqs = parse_source(text).equations();
    if (eqs.size() == 1 && equation_text(eqs.front()) == text) return eqs.front();
  } catch (const std::invalid_argument&) {
  }
  return std::nullopt;
}

}  // namespace

std::vector<EquationEntry> parse_equation_inventory(std::string_view text) {
  std::vector<EquationEntry> out;
  std::set<std::pair<std::string, std::string>> seen;
  detail::for_each_tsv_row(text, [&](int line_no, const std::vector<std::string>& f) {  // paper, equation, reason
    EquationEntry e{f[0], f.size() > 1 ? f[1] : std::string(), f.size() > 2 ? f[2] : std::string(), {}};
    e.paper_id = paper_named(e.paper);
    const std::optional<EquationNumber> number = one_equation(e.equation);
    if (number) e.number = *number;
    if (f.size() != 3)
      e.problem = fmt::format("line {}: {} fields, not 3", line_no, f.size());
    else if (e.paper_id == Paper::none)
      e.problem = fmt::format("line {}: '{}' is neither paper", line_no, e.paper);
    else if (!number)
      e.problem = fmt::format("line {}: '{}' is not an equation number (N.M)", line_no, e.equation);
    else if (!seen.insert({e.paper, e.equation}).second)
      e.problem = fmt::format("line {}: a second row for {}", line_no, e.equation);
    out.push_back(std::move(e));
  });
  return out;
}

const std::vector<EquationEntry>& equation_inventory() {
  static const std::vector<EquationEntry> rows = parse_equation_inventory(kEquationTable);
  return rows;
}

namespace {

std::string section_of(const std::string& equation) {  // "(5.30)" -> "§5"
  return "§" + equation.substr(1, equation.find('.') - 1);
}

std::string claim_ref(const ClaimRecord& c) {
  return c.case_id + "/" + c.claim + (c.status == ClaimStatus::not_measured ? " (not measured)" : "");
}

}  // namespace

std::vector<EquationRecord> account_equations(const std::vector<ClaimRecord>& claims,
                                              const std::vector<CaseRecord>& cases) {
  std::vector<EquationRecord> out;
  for (const EquationEntry& e : equation_inventory()) {
    EquationRecord r{e.paper, e.equation, section_of(e.equation), {}, {}, e.reason, e.problem};
    if (!e.problem.empty()) {  // a row of the table that is not an equation: reported, not accounted
      out.push_back(std::move(r));
      continue;
    }
    const Paper paper = e.paper_id;
    const EquationNumber number = e.number;
    bool measured = false;  // a claim checks it (a statement listed unmeasured carries a reason only)
    for (const ClaimRecord& c : claims) {
      if (c.source.paper != paper || !c.source.cites_equation(number)) continue;
      r.claims.push_back(claim_ref(c));
      measured = measured || c.status != ClaimStatus::not_measured;
    }
    for (const CaseRecord& c : cases)
      if (c.equations.paper == paper && c.equations.cites_equation(number)) r.cases.push_back(c.id);
    if (r.claims.empty() && r.reason.empty())
      r.problem = "no claim checks it and it has no reason";
    else if (measured && !r.reason.empty())
      r.problem = "a claim checks it (" + r.claims.front() + "): its reason is left over";
    out.push_back(std::move(r));
  }
  // The text's statements: each claim of a paper whose source cites no numbered equation.
  for (const ClaimRecord& c : claims) {
    if (c.source.paper == Paper::none || !c.source.equations().empty()) continue;
    const std::string where = c.source.cites_text(), section = c.source.first_section();
    EquationRecord r{
        std::string(paper_name(c.source.paper)), where, section.empty() ? where : section, {claim_ref(c)}, {}, {}, {}};
    r.text = true;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace gyro
