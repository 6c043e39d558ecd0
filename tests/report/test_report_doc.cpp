// The report's document model (include/gyrobench/report/document.hpp): formulas written the way the cases write them
// (ASCII) read as formulas in both renderings; identifiers and code spans stay as typed; the
// contents link to the headings' anchors, which follow GitHub's rule so that index.md links too.
#include "gyrobench/report/document.hpp"

#include <gtest/gtest.h>

using gyro::report::anchor_of;
using gyro::report::Doc;

namespace {

std::string md_of(const std::string& paragraph) {
  Doc d;
  d.p(paragraph);
  return d.markdown();
}

std::string html_of(const std::string& paragraph) {
  Doc d;
  d.p(paragraph);
  return d.html("t");
}

}  // namespace

TEST(ReportDoc, FormulasReadAsFormulas) {
  EXPECT_EQ(md_of("omega^2 = kr, sqrt(kr) << omega"), "ω² = kr, √kr << ω\n\n");
  EXPECT_EQ(md_of("sqrt(1 - z^2) and nu^2/kr"), "√(1 - z²) and ν²/kr\n\n");
  EXPECT_EQ(md_of("omega1, sigma_1, W_m(inf), 1 +- 0.15, x <= y"), "ω₁, σ₁, W_m(∞), 1 ± 0.15, x ≤ y\n\n");
}

// Named edge cases: an id with a Greek word inside, a parameter name, a word that starts like one.
TEST(ReportDoc, IdentifiersStayAsTyped) {
  EXPECT_EQ(md_of("delta-bracket, s_nu, kr_nu2, number, nutation, pitch, omega_sign"),
            "delta-bracket, s_nu, kr_nu2, number, nutation, pitch, omega_sign\n\n");
  // In prose a subscripted name is the paper's symbol; the report writes parameter names (what
  // --set takes) as code.
  EXPECT_EQ(md_of("alpha0 and `alpha0`"), "α₀ and `alpha0`\n\n");
  // A code span is left alone: Markdown keeps its backticks, HTML makes it <code> (escaped).
  EXPECT_EQ(md_of("run `--set omega=2` now"), "run `--set omega=2` now\n\n");
  const std::string h = html_of("run `a<b omega` then omega");
  EXPECT_NE(h.find("<p>run <code>a&lt;b omega</code> then ω</p>"), std::string::npos) << h;
  EXPECT_EQ(h.find('`'), std::string::npos) << "no literal backtick in the HTML";
}

TEST(ReportDoc, ContentsLinkToHeadings) {
  // GitHub's anchors: lower case, punctuation dropped (the em dash too), spaces to hyphens.
  EXPECT_EQ(anchor_of("The papers' errors found"), "the-papers-errors-found");
  EXPECT_EQ(anchor_of("r5-fast-circulation — A fast circulation, sqrt(kr) << omega, s = 0"),
            "r5-fast-circulation--a-fast-circulation-kr--ω-s--0");
  Doc d;
  d.contents({"Cases"});
  d.h(2, "Cases");
  const std::string html = d.html("t"), md = d.markdown();
  EXPECT_NE(html.find("<a href=\"#cases\">Cases</a>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2 id=\"cases\">Cases</h2>"), std::string::npos) << html;
  EXPECT_NE(md.find("- [Cases](#cases)"), std::string::npos) << md;
}
