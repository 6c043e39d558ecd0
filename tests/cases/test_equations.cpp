// The account of the papers' numbered equations (cases/equations.cpp): every equation of the
// inventory has a claim that checks it or a reason, and the account finds an equation left
// without either, or a reason left over beside a claim.
#include "gyrobench/cases/equations.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/case.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

using namespace gyro;

// The inventory: each equation once, 140 of Roitenberg's and 36 of Merkin's (the numbered
// displays scripts/scan-equations.py finds in the papers' text).
TEST(Equations, Inventory) {
  std::set<std::pair<std::string, std::string>> seen;
  int roitenberg = 0, merkin = 0;
  for (const EquationEntry& e : equation_inventory()) {
    EXPECT_TRUE(seen.insert({e.paper, e.equation}).second) << e.paper << " " << e.equation;
    roitenberg += std::string(e.paper) == "Roitenberg (1943)";
    merkin += std::string(e.paper) == "Merkin (1963)";
  }
  EXPECT_EQ(roitenberg, 140);
  EXPECT_EQ(merkin, 36);
}

// Each way a row of the inventory can be unusable is named, and the account reports it as the
// equation's problem (verify fails on it): the table is data, and a slip in it must show.
TEST(Equations, BadInventoryRowsHaveProblems) {
  const std::string header = "# a comment\npaper\tequation\treason\n";
  auto problem = [&](const std::string& row) { return parse_equation_inventory(header + row).at(0).problem; };
  EXPECT_EQ(problem("Roitenberg (1943)\t(2.1)\t\n"), "");
  EXPECT_EQ(problem("Merkin (1963)\t(5.4)\ta definition\n"), "");
  EXPECT_NE(problem("Roitenberg (1943)\t(2.1)\n"), "");            // a field missing
  EXPECT_NE(problem("Roitenberg (1943)\t(2.1)\tr\textra\n"), "");  // one too many
  EXPECT_NE(problem("Roitenberg 1943\t(2.1)\t\n"), "");            // not a paper's name
  EXPECT_NE(problem("Merkin (1963)\t5.4\t\n"), "");                // not "(N.M)"
  const auto twice = parse_equation_inventory(header + "Merkin (1963)\t(1.1)\t\nMerkin (1963)\t(1.1)\t\n");
  ASSERT_EQ(twice.size(), 2u);
  EXPECT_EQ(twice[0].problem, "");
  EXPECT_NE(twice[1].problem, "");                                             // a second row for one equation
  EXPECT_TRUE(parse_equation_inventory("paper\tequation\treason\n").empty());  // the header alone
}

// With every case's claims, every equation is accounted for (what verify enforces).
TEST(Equations, EveryEquationAccounted) {
  std::vector<ClaimRecord> claims;
  std::vector<CaseRecord> cases;
  for (const auto& c : case_list()) {
    const ParamMap p = resolve_params(*c, {});
    for (ClaimRecord cl : c->claims(p)) {
      cl.case_id = c->info().id;
      claims.push_back(std::move(cl));
    }
    for (const auto& u : c->unmeasured()) {
      ClaimRecord cl = not_measured_claim(u);
      cl.case_id = c->info().id;
      claims.push_back(std::move(cl));
    }
    CaseRecord r;
    r.id = c->info().id;
    r.paper = c->info().paper;
    r.equations = c->info().equations;
    cases.push_back(std::move(r));
  }
  // Every source as the results store it reads back to its value (the report's --from path), and
  // a built-in case's equations are of its own paper.
  for (const ClaimRecord& cl : claims) EXPECT_EQ(parse_source(cl.source.text()), cl.source) << cl.claim;
  for (const CaseRecord& r : cases) {
    EXPECT_EQ(paper_name(r.equations.paper), r.paper) << r.id;
    EXPECT_EQ(parse_source(r.equations.text_beside(r.paper), paper_named(r.paper)), r.equations) << r.id;
  }
  int problems = 0;
  for (const EquationRecord& e : account_equations(claims, cases)) {
    problems += !e.problem.empty();
    EXPECT_TRUE(e.problem.empty()) << e.paper << " " << e.equation << ": " << e.problem;
  }
  EXPECT_EQ(problems, 0);
}

// Without claims, exactly the equations that rely on a claim are reported; a claim citing an
// equation that still has a reason reports the reason as left over.
TEST(Equations, AccountFindsTheGaps) {
  std::size_t without_reason = 0;
  for (const EquationEntry& e : equation_inventory()) without_reason += std::string(e.reason).empty();
  std::size_t found = 0;
  for (const EquationRecord& e : account_equations({}, {})) found += !e.problem.empty();
  EXPECT_EQ(found, without_reason);
  EXPECT_GT(found, 100u);  // most equations are checked by claims
  ClaimRecord c;
  c.case_id = "r3-fixed-base";
  c.claim = "made-up";
  c.source = roitenberg_1943({cite::eq(3, 6)});  // (3.6) carries a reason in the inventory
  c.status = ClaimStatus::confirmed;
  bool left_over = false;
  for (const EquationRecord& e : account_equations({c}, {}))
    if (e.paper == "Roitenberg (1943)" && e.equation == "(3.6)")
      left_over = e.problem.find("left over") != std::string::npos;
  EXPECT_TRUE(left_over);
}

// A claim on the text between the equations (its source cites none) is a row of its own.
TEST(Equations, TextStatementsHaveRows) {
  ClaimRecord c;
  c.case_id = "r7-worst-case";
  c.claim = "made-up";
  c.source = roitenberg_1943({cite::sec(7, "example")});
  c.status = ClaimStatus::confirmed;
  int rows = 0;
  for (const EquationRecord& e : account_equations({c}, {}))
    if (e.text) {
      ++rows;
      EXPECT_EQ(e.equation, "§7 example");
      EXPECT_EQ(e.section, "§7");
      EXPECT_EQ(e.claims, std::vector<std::string>{"r7-worst-case/made-up"});
      EXPECT_TRUE(e.problem.empty());
    }
  EXPECT_EQ(rows, 1);
}

// The cross-references compiled in: one row each, every row with its verdict (what verify
// enforces); the wrong ones carry the reference they should have been.  (7.37)#2 is the one the
// claim r8-short-manoeuvre/8.13-reference measures: both must say (7.36).
TEST(CrossReferences, TableHasAVerdictForEach) {
  const auto rows = account_cross_references();
  int wrong = 0;
  for (const CrossReferenceRecord& r : rows) {
    EXPECT_TRUE(r.problem.empty()) << r.paper << " " << r.id << ": " << r.problem;
    wrong += r.verdict == "wrong";
  }
  EXPECT_EQ(rows.size(), 208u);  // scripts/scan-references.py on the two papers
  EXPECT_EQ(wrong, 5);
  const auto it = std::find_if(rows.begin(), rows.end(), [](const CrossReferenceRecord& r) {
    return r.paper == "Roitenberg (1943)" && r.id == "(7.37)#2";
  });
  ASSERT_NE(it, rows.end());
  EXPECT_EQ(it->verdict, "wrong");
  EXPECT_EQ(it->should_be, "(7.36)");
}

// Each way a row can be unusable is named: the check can fail.
TEST(CrossReferences, BadRowsHaveProblems) {
  const std::string header = "paper\tid\tsection\treference\tverdict\tshould_be\tuse\tcontext\n";
  auto problem = [&](const std::string& row) { return parse_cross_references(header + row).at(0).problem; };
  EXPECT_EQ(problem("P\t(1.1)#1\t§1\t(1.1)\tright\t\tsubstituted\tctx\n"), "");
  EXPECT_NE(problem("P\t(1.1)#1\t§1\t(1.1)\t\t\tsubstituted\tctx\n"), "");            // no verdict
  EXPECT_NE(problem("P\t(1.1)#1\t§1\t(1.1)\twrong\t\tsubstituted\tctx\n"), "");       // no correction
  EXPECT_NE(problem("P\t(1.1)#1\t§1\t(1.1)\tright\t(1.2)\tsubstituted\tctx\n"), "");  // a right one corrected
  EXPECT_NE(problem("P\t(1.1)#1\t§1\t(1.1)\tright\t\t\tctx\n"), "");                  // no use
  EXPECT_NE(problem("P\t(1.1)#1\t§1\tright\n"), "");                                  // fields missing
  const auto twice = parse_cross_references(header + "P\t(1.1)#1\t§1\t(1.1)\tright\t\tu\tc\n" +
                                            "P\t(1.1)#1\t§1\t(1.1)\tright\t\tu\tc\n");
  EXPECT_EQ(twice.at(0).problem, "");
  EXPECT_NE(twice.at(1).problem, "");  // a second row for one reference
}

// Every built-in case names the system its model is of (the report's "The papers' systems"):
// a case registered without one would drop out of that table.
TEST(Systems, EveryBuiltInCaseNamesItsSystem) {
  std::set<std::string> systems;
  for (const auto& c : case_list()) {
    EXPECT_FALSE(c->info().system.empty()) << c->info().id;
    systems.insert(c->info().system);
  }
  // four-gyro (2.12) and (2.11), one-gyro, the ellipsoid, Ishlinsky's, Merkin's frame
  EXPECT_EQ(systems.size(), 6u);
}
