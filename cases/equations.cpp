// The account of the papers' numbered equations: each one's claims, cases and reason.
#include "gyrobench/cases/equations.hpp"

#include "tsv_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <set>
#include <string_view>

namespace gyro {

std::vector<std::string> cited_equations(const std::string& source) {
  static const std::regex one(R"(\((\d+)\.(\d+)\)(\s*-\s*\((\d+)\.(\d+)\))?)");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(source.begin(), source.end(), one); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    const int sec = std::stoi(m[1]), first = std::stoi(m[2]);
    int last = first;
    // A range within one section; one across sections ("(2.11)-(3.2)") names its ends only.
    if (m[3].matched && std::stoi(m[4]) == sec) last = std::stoi(m[5]);
    for (int i = first; i <= last; ++i) out.push_back(fmt::format("({}.{})", sec, i));
    if (m[3].matched && std::stoi(m[4]) != sec) out.push_back(fmt::format("({}.{})", m[4].str(), m[5].str()));
  }
  return out;
}

extern const std::string_view kEquationTable;

std::vector<EquationEntry> parse_equation_inventory(std::string_view text) {
  static const std::regex numbered(R"(\(\d+\.\d+\))");
  std::vector<EquationEntry> out;
  std::set<std::pair<std::string, std::string>> seen;
  detail::for_each_tsv_row(text, [&](int line_no, const std::vector<std::string>& f) {  // paper, equation, reason
    EquationEntry e{f[0], f.size() > 1 ? f[1] : std::string(), f.size() > 2 ? f[2] : std::string(), {}};
    if (f.size() != 3)
      e.problem = fmt::format("line {}: {} fields, not 3", line_no, f.size());
    else if (e.paper != "Roitenberg (1943)" && e.paper != "Merkin (1963)")
      e.problem = fmt::format("line {}: '{}' is neither paper", line_no, e.paper);
    else if (!std::regex_match(e.equation, numbered))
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

// "Roitenberg (1943) (5.30)" cites Roitenberg's equations; a source of no paper cites none.
bool of_paper(const std::string& text, const std::string& paper) { return text.rfind(paper, 0) == 0; }

std::string section_of(const std::string& equation) {  // "(5.30)" -> "§5"
  return "§" + equation.substr(1, equation.find('.') - 1);
}

}  // namespace

std::vector<EquationRecord> account_equations(const std::vector<ClaimRecord>& claims,
                                              const std::vector<CaseRecord>& cases) {
  // Each source's citations parsed once, not once an equation.
  std::vector<std::vector<std::string>> claim_cites, case_cites;
  for (const ClaimRecord& c : claims) claim_cites.push_back(cited_equations(c.source));
  for (const CaseRecord& c : cases) case_cites.push_back(cited_equations(c.equations));
  auto cites = [](const std::vector<std::string>& v, const std::string& eq) {
    return std::find(v.begin(), v.end(), eq) != v.end();
  };
  std::vector<EquationRecord> out;
  for (const EquationEntry& e : equation_inventory()) {
    EquationRecord r{e.paper, e.equation, section_of(e.equation), {}, {}, e.reason, e.problem};
    if (!e.problem.empty()) {  // a row of the table that is not an equation: reported, not accounted
      out.push_back(std::move(r));
      continue;
    }
    bool measured = false;  // a claim checks it (a statement listed unmeasured carries a reason only)
    for (std::size_t i = 0; i < claims.size(); ++i) {
      const ClaimRecord& c = claims[i];
      if (!of_paper(c.source, r.paper) || !cites(claim_cites[i], r.equation)) continue;
      const bool unmeasured = c.status == ClaimStatus::not_measured;
      r.claims.push_back(c.case_id + "/" + c.claim + (unmeasured ? " (not measured)" : ""));
      measured = measured || !unmeasured;
    }
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (cases[i].paper == r.paper && cites(case_cites[i], r.equation)) r.cases.push_back(cases[i].id);
    if (r.claims.empty() && r.reason.empty())
      r.problem = "no claim checks it and it has no reason";
    else if (measured && !r.reason.empty())
      r.problem = "a claim checks it (" + r.claims.front() + "): its reason is left over";
    out.push_back(std::move(r));
  }
  // The text's statements: each claim of a paper whose source cites no numbered equation.
  for (std::size_t i = 0; i < claims.size(); ++i)
    for (const std::string paper : {"Roitenberg (1943)", "Merkin (1963)"}) {
      const ClaimRecord& c = claims[i];
      if (!of_paper(c.source, paper) || !claim_cites[i].empty()) continue;
      std::string where = c.source.substr(paper.size());
      where.erase(0, where.find_first_not_of(' '));
      const std::size_t sec = where.find("§");
      const std::string section =
          sec == std::string::npos ? where : where.substr(sec, where.find_first_of(" ,", sec) - sec);
      const bool unmeasured = c.status == ClaimStatus::not_measured;
      EquationRecord r{paper, where, section, {c.case_id + "/" + c.claim + (unmeasured ? " (not measured)" : "")},
                       {},    {},    {}};
      r.text = true;
      out.push_back(std::move(r));
    }
  return out;
}

}  // namespace gyro
