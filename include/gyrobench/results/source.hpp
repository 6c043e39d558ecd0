// Where a statement stands in the papers, as a value: the paper, and what of it is cited —
// equations (one, or a range within one section), sections (with a part: "example", "footnote"),
// figures, a table.  A source outside the papers is named as it is ("WGS84 test value (...)").
// It becomes text only when it is serialised, and the text is read back by one strict grammar:
//
//   source   := paper [" " cite {", " cite}] | cite {", " cite} | other
//   paper    := "Roitenberg (1943)" | "Merkin (1963)"
//   cite     := "(" N "." M ")" ["-(" N "." K ")"]   equations N.M to N.K, K > M
//             | "§" N [" " part]                       a section, its part a lowercase word
//             | "Fig. " N | "Figs. " N {", " N}         figures
//             | "Table " N                             a table
//
// so text(parse_source(t)) == t for every text it accepts, and what cites an equation is
// decided by the values (Source::cites), not by a pattern over prose.
#pragma once

#include <compare>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace gyro {

enum class Paper : std::uint8_t { none, roitenberg_1943, merkin_1963 };
// "Roitenberg (1943)", "Merkin (1963)"; empty for none.
std::string_view paper_name(Paper p);

// An equation's number (N.M): section N, number M within it.
struct EquationNumber {
  int section = 0, number = 0;
  friend auto operator<=>(const EquationNumber&, const EquationNumber&) = default;
};
std::string equation_text(EquationNumber e);  // "(7.29)"

struct Citation {
  enum class Kind : std::uint8_t { equations, section, figures, table };
  Kind kind = Kind::equations;
  EquationNumber first{}, last{};  // equations: first to last (last == first for one)
  std::vector<int> numbers;        // a section's, figures', a table's number(s)
  std::string part;                // a section's part ("example"), else empty
  friend bool operator==(const Citation&, const Citation&) = default;
};

struct Source {
  Paper paper = Paper::none;
  std::vector<Citation> cites;
  std::string other;  // a source outside the papers, as it is named

  bool empty() const { return paper == Paper::none && cites.empty() && other.empty(); }
  std::string text() const;        // the serialised form: "Roitenberg (1943) (7.29)-(7.38)"
  std::string cites_text() const;  // without the paper: "(7.29)-(7.38)"
  // As a record beside its paper writes it: the citations only where `paper` names this
  // source's paper, else the whole text ("case file" beside "Merkin (1963) (5.1), (5.3)").
  std::string text_beside(std::string_view paper) const;
  // Every equation cited, ranges expanded, in the order cited.
  std::vector<EquationNumber> equations() const;
  bool cites_equation(EquationNumber e) const;
  // The first section cited, "§7"; empty where none is.
  std::string first_section() const;
  friend bool operator==(const Source&, const Source&) = default;
};

// The citations, built as values (a range is within one section; it throws std::invalid_argument
// on a range that does not ascend, or on a number below 1).
namespace cite {
Citation eq(int section, int number);               // (section.number)
Citation eqs(int section, int first, int last);     // (section.first)-(section.last)
Citation sec(int section, std::string part = {});   // §section [part]
Citation figs(std::initializer_list<int> numbers);  // Fig. N / Figs. N, M
Citation table(int number);                         // Table N
}  // namespace cite

Source roitenberg_1943(std::initializer_list<Citation> cites);  // Roitenberg (1943), the four-gyro vertical
Source merkin_1963(std::initializer_list<Citation> cites);      // Merkin (1963), the oblate Earth
Source outside_source(std::string name);                        // a source outside the papers

// The serialised text read back by the grammar above; a text without a paper takes `paper`
// (a record's own paper field).  Throws std::invalid_argument naming what is wrong.
Source parse_source(std::string_view text, Paper paper = Paper::none);
// The paper a name names, or none.
Paper paper_named(std::string_view name);

}  // namespace gyro
