// The papers' cross-references: the table cases/cross_references.tsv (compiled in as text by
// CMake), one row a reference, each row checked for a verdict the reader can use.
#include "gyrobench/cases/equations.hpp"

#include "tsv_rows.hpp"

#include <fmt/format.h>

#include <set>

namespace gyro {

extern const std::string_view kCrossReferenceTable;

namespace {

std::string row_problem(const CrossReferenceRecord& r) {
  if (r.verdict != "right" && r.verdict != "wrong") return "verdict '" + r.verdict + "' is neither right nor wrong";
  if (r.verdict == "wrong" && r.should_be.empty()) return "a wrong reference without the one it should have been";
  if (r.verdict == "right" && !r.should_be.empty()) return "a right reference with a correction";
  if (r.use.empty()) return "no use: what the sentence uses the reference for";
  return {};
}

}  // namespace

std::vector<CrossReferenceRecord> parse_cross_references(std::string_view text) {
  std::vector<CrossReferenceRecord> out;
  std::set<std::pair<std::string, std::string>> seen;
  // paper, id, section, reference, verdict, should_be, use, context
  detail::for_each_tsv_row(text, [&](int line_no, const std::vector<std::string>& f) {
    CrossReferenceRecord r;
    if (f.size() != 8) {
      r.paper = f[0];
      r.problem = fmt::format("line {}: {} fields, not 8", line_no, f.size());
      out.push_back(std::move(r));
      return;
    }
    r = {f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], {}};
    r.problem = row_problem(r);
    if (!seen.insert({r.paper, r.id}).second) r.problem = "a second row for " + r.id;
    out.push_back(std::move(r));
  });
  return out;
}

std::vector<CrossReferenceRecord> account_cross_references() { return parse_cross_references(kCrossReferenceTable); }

}  // namespace gyro
