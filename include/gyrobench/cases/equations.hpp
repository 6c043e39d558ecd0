// Every numbered equation of the two papers, and its account: which claims check it, which
// cases are built on it, or the reason it has none (the inventory is the table cases/equations.tsv,
// compiled in; scripts/scan-equations.py checks the same table against the papers' text).
#pragma once

#include "gyrobench/results/records.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace gyro {

struct EquationEntry {
  std::string paper;     // "Roitenberg (1943)"
  std::string equation;  // "(5.30)"
  std::string reason;    // why no claim checks it ("" where a claim does)
  std::string problem;   // what is wrong with its row of the table (empty: nothing)
  // The same paper and equation as values (meaningful where there is no problem).
  Paper paper_id = Paper::none;
  EquationNumber number{};
};

// The inventory, in the papers' order (cases/equations.tsv).
const std::vector<EquationEntry>& equation_inventory();
// The same from a table's text (the header row paper, equation, reason, then one row an equation,
// separated by tabs; '#' lines are comments).  A row that is not an equation "(N.M)" of one of the
// two papers, has other than three fields, or repeats one is kept with its problem.
std::vector<EquationEntry> parse_equation_inventory(std::string_view text);

// Every equation of the inventory with the claims (of `claims`, by their source) and the cases
// (by their equations) that cite it, as the sources' values say (Source::cites_equation), and its problem where the
// account is wrong; then a row
// (`text`) for each claim on the text between the equations (a source that cites none).
std::vector<EquationRecord> account_equations(const std::vector<ClaimRecord>& claims,
                                              const std::vector<CaseRecord>& cases);

// The papers' cross-references: every reference the text makes to a numbered equation, a section,
// a figure or a table, with its use and verdict (cases/cross_references.tsv, compiled in;
// scripts/scan-references.py lists the references from the papers' text and checks the table has
// one row for each).  A row's `problem` says what is wrong with it; verify fails on one.
std::vector<CrossReferenceRecord> account_cross_references();
// The same from a table's text (header row, then paper, id, section, reference, verdict,
// should_be, use, context separated by tabs; '#' lines are comments).
std::vector<CrossReferenceRecord> parse_cross_references(std::string_view text);

}  // namespace gyro
