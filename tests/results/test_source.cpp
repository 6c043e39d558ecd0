// A statement's source as a value: its text, the grammar that reads the text back, and what it
// cites.  Exact: every assertion is an equality of strings, numbers or values.
#include "gyrobench/results/source.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

using namespace gyro;

// Each kind of citation, written as the papers' sources are.
TEST(Source, TextOfEachCitation) {
  EXPECT_EQ(roitenberg_1943({cite::eq(4, 4)}).text(), "Roitenberg (1943) (4.4)");
  EXPECT_EQ(roitenberg_1943({cite::eqs(7, 29, 38)}).text(), "Roitenberg (1943) (7.29)-(7.38)");
  EXPECT_EQ(merkin_1963({cite::sec(5), cite::eq(5, 4)}).text(), "Merkin (1963) §5, (5.4)");
  EXPECT_EQ(roitenberg_1943({cite::sec(7, "example")}).text(), "Roitenberg (1943) §7 example");
  EXPECT_EQ(roitenberg_1943({cite::figs({9, 10})}).text(), "Roitenberg (1943) Figs. 9, 10");
  EXPECT_EQ(roitenberg_1943({cite::sec(8), cite::figs({10})}).text(), "Roitenberg (1943) §8, Fig. 10");
  EXPECT_EQ(roitenberg_1943({cite::table(1)}).cites_text(), "Table 1");
  EXPECT_EQ(outside_source("WGS84 test value (open INS library)").text(), "WGS84 test value (open INS library)");
  EXPECT_TRUE(Source{}.empty());
  EXPECT_EQ(Source{}.text(), "");
}

// What a source cites is decided by its values: a range is expanded, a section is no equation.
TEST(Source, EquationsCited) {
  const Source s = roitenberg_1943({cite::eq(6, 5), cite::eq(6, 7), cite::eqs(6, 9, 11), cite::sec(6)});
  const std::vector<EquationNumber> want{{6, 5}, {6, 7}, {6, 9}, {6, 10}, {6, 11}};
  EXPECT_EQ(s.equations(), want);
  EXPECT_TRUE(s.cites_equation({6, 9}));    // a range's first
  EXPECT_TRUE(s.cites_equation({6, 11}));   // and last
  EXPECT_FALSE(s.cites_equation({6, 8}));   // between two citations
  EXPECT_FALSE(s.cites_equation({6, 12}));  // just past the range
  EXPECT_FALSE(s.cites_equation({7, 10}));  // the same number in another section
  EXPECT_TRUE(roitenberg_1943({cite::sec(7, "example")}).equations().empty());
  EXPECT_EQ(s.first_section(), "§6");
}

// A record beside its own paper stores the citations only; beside another, the whole text.
TEST(Source, TextBesideItsPaper) {
  const Source s = merkin_1963({cite::eq(5, 1), cite::eq(5, 3)});
  EXPECT_EQ(s.text_beside("Merkin (1963)"), "(5.1), (5.3)");
  EXPECT_EQ(s.text_beside("case file"), "Merkin (1963) (5.1), (5.3)");
  EXPECT_EQ(parse_source("(5.1), (5.3)", Paper::merkin_1963), s);
  EXPECT_EQ(parse_source("Merkin (1963) (5.1), (5.3)", Paper::roitenberg_1943), s);  // its own paper wins
}

// Every text the grammar accepts reads back to the value that writes it, on random sources.
TEST(Source, RandomSourcesReadBack) {
  std::mt19937 rng(20261224);
  auto n = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int i = 0; i < 2000; ++i) {
    Source s;
    s.paper = n(0, 1) ? Paper::roitenberg_1943 : Paper::merkin_1963;
    for (int k = n(1, 4); k > 0; --k) switch (n(0, 4)) {
        case 0:
          s.cites.push_back(cite::eq(n(1, 9), n(1, 40)));
          break;
        case 1: {
          const int a = n(1, 39);
          s.cites.push_back(cite::eqs(n(1, 9), a, n(a + 1, 40)));
          break;
        }
        case 2:
          s.cites.push_back(cite::sec(n(1, 9), n(0, 1) ? "example" : ""));
          break;
        case 3:
          s.cites.push_back(n(0, 1) ? cite::figs({n(1, 12)}) : cite::figs({n(1, 6), n(7, 12)}));
          break;
        default:
          s.cites.push_back(cite::table(n(1, 3)));
      }
    const std::string t = s.text();
    ASSERT_EQ(parse_source(t), s) << t;
    ASSERT_EQ(parse_source(t).text(), t);
    ASSERT_EQ(parse_source(s.cites_text(), s.paper), s) << t;
  }
}

// Texts that are not sources: each names what is wrong, none is taken for another source.
TEST(Source, MalformedTextsAreRefused) {
  for (const char* bad : {
           "Roitenberg (1943) (4.4",            // an unclosed equation
           "Roitenberg (1943)(4.4)",            // no space after the paper
           "Roitenberg (1943) (2.11)-(3.2)",    // a range across sections says nothing of what lies between
           "Roitenberg (1943) (7.38)-(7.29)",   // a range that descends
           "Roitenberg (1943) (7.29)-(7.29)",   // a range of one: written as the one equation
           "Roitenberg (1943) (0.5)",           // numbers start at 1
           "Roitenberg (1943) (4.4) , (4.5)",   // one separator: ", "
           "Roitenberg (1943) Figs. 9",         // "Figs." names two or more
           "Roitenberg (1943) Fig. 9, 10",      // and "Fig." one
           "Roitenberg (1943) §7 Example",      // a section's part is a lowercase word
           "Roitenberg (1943) (4.4) and more",  // nothing after the last citation
           "(7.29) - (7.38)",                   // a citation without its paper is still a citation
       }) {
    EXPECT_THROW(parse_source(bad), std::invalid_argument) << bad;
  }
  // Prose that starts no citation is a source outside the papers, kept as it is.
  EXPECT_EQ(parse_source("GeographicLib 2.1").other, "GeographicLib 2.1");
  EXPECT_TRUE(parse_source("").empty());
}

// The builders refuse what no paper prints.
TEST(Source, BuildersRefuseImpossibleCitations) {
  EXPECT_THROW(cite::eqs(7, 38, 29), std::invalid_argument);
  EXPECT_THROW(cite::eq(0, 1), std::invalid_argument);
  EXPECT_THROW(cite::sec(7, "Example"), std::invalid_argument);
  EXPECT_THROW(cite::figs({}), std::invalid_argument);
  EXPECT_THROW(outside_source(""), std::invalid_argument);
}
