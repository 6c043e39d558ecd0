// A statement's source as a value, its text, and the text read back (the grammar in source.hpp).
#include "gyrobench/results/source.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

namespace gyro {

std::string_view paper_name(Paper p) {
  switch (p) {
    case Paper::roitenberg_1943:
      return "Roitenberg (1943)";
    case Paper::merkin_1963:
      return "Merkin (1963)";
    case Paper::none:
      break;
  }
  return {};
}

Paper paper_named(std::string_view name) {
  for (Paper p : {Paper::roitenberg_1943, Paper::merkin_1963})
    if (name == paper_name(p)) return p;
  return Paper::none;
}

std::string equation_text(EquationNumber e) { return fmt::format("({}.{})", e.section, e.number); }

namespace {

std::string citation_text(const Citation& c) {
  switch (c.kind) {
    case Citation::Kind::equations:
      return c.last == c.first ? equation_text(c.first) : equation_text(c.first) + "-" + equation_text(c.last);
    case Citation::Kind::section:
      return fmt::format("§{}", c.numbers.front()) + (c.part.empty() ? "" : " " + c.part);
    case Citation::Kind::figures:
      return fmt::format("{} {}", c.numbers.size() == 1 ? "Fig." : "Figs.", fmt::join(c.numbers, ", "));
    case Citation::Kind::table:
      return fmt::format("Table {}", c.numbers.front());
  }
  return {};
}

void positive(int n, const char* what) {
  if (n < 1) throw std::invalid_argument(fmt::format("{} {} is not a number from 1", what, n));
}

}  // namespace

std::string Source::cites_text() const {
  std::string out;
  for (const Citation& c : cites) out += (out.empty() ? "" : ", ") + citation_text(c);
  return out;
}

std::string Source::text() const {
  if (!other.empty()) return other;
  const std::string name(paper_name(paper)), rest = cites_text();
  return name.empty() || rest.empty() ? name + rest : name + " " + rest;
}

std::string Source::text_beside(std::string_view paper_field) const {
  return !other.empty() || paper_name(paper) != paper_field ? text() : cites_text();
}

std::vector<EquationNumber> Source::equations() const {
  std::vector<EquationNumber> out;
  for (const Citation& c : cites)
    if (c.kind == Citation::Kind::equations)
      for (int n = c.first.number; n <= c.last.number; ++n) out.push_back({c.first.section, n});
  return out;
}

bool Source::cites_equation(EquationNumber e) const {
  return std::any_of(cites.begin(), cites.end(), [&](const Citation& c) {
    return c.kind == Citation::Kind::equations && c.first <= e && e <= c.last;
  });
}

std::string Source::first_section() const {
  for (const Citation& c : cites)
    if (c.kind == Citation::Kind::section) return fmt::format("§{}", c.numbers.front());
  return {};
}

namespace cite {

Citation eq(int section, int number) { return eqs(section, number, number); }

Citation eqs(int section, int first, int last) {
  positive(section, "section");
  positive(first, "equation");
  if (last < first)
    throw std::invalid_argument(fmt::format("({}.{})-({}.{}) does not ascend", section, first, section, last));
  return {Citation::Kind::equations, {section, first}, {section, last}, {}, {}};
}

Citation sec(int section, std::string part) {
  positive(section, "section");
  const bool word = std::all_of(part.begin(), part.end(), [](char ch) { return ch >= 'a' && ch <= 'z'; });
  if (!word) throw std::invalid_argument("a section's part '" + part + "' is not a lowercase word");
  return {Citation::Kind::section, {}, {}, {section}, std::move(part)};
}

Citation figs(std::initializer_list<int> numbers) {
  if (numbers.size() == 0) throw std::invalid_argument("a citation of figures names at least one");
  for (int n : numbers) positive(n, "figure");
  return {Citation::Kind::figures, {}, {}, std::vector<int>(numbers), {}};
}

Citation table(int number) {
  positive(number, "table");
  return {Citation::Kind::table, {}, {}, {number}, {}};
}

}  // namespace cite

Source roitenberg_1943(std::initializer_list<Citation> cites) { return {Paper::roitenberg_1943, cites, {}}; }
Source merkin_1963(std::initializer_list<Citation> cites) { return {Paper::merkin_1963, cites, {}}; }
Source outside_source(std::string name) {
  if (name.empty()) throw std::invalid_argument("a source outside the papers needs its name");
  return {Paper::none, {}, std::move(name)};
}

namespace {

// A cursor over the text of the citations; each reader consumes what it reads or throws.
class CiteReader {
 public:
  CiteReader(std::string_view whole, std::string_view rest) : whole_(whole), s_(rest) {}

  std::vector<Citation> all() {
    std::vector<Citation> out;
    do out.push_back(one());
    while (take(", "));
    if (!s_.empty()) fail("unexpected '" + std::string(s_) + "'");
    return out;
  }

 private:
  Citation one() {
    if (take("(")) {
      const auto [sec, first] = equation_rest();
      if (!take("-(")) return cite::eq(sec, first);
      const auto [sec2, last] = equation_rest();
      if (sec2 != sec) fail("a range of equations across sections");
      if (last <= first) fail("a range of equations that does not ascend");
      return cite::eqs(sec, first, last);
    }
    if (take("§")) {
      const int n = number();
      std::string part;
      if (!s_.empty() && s_.front() == ' ') {
        std::size_t i = 1;
        while (i < s_.size() && s_[i] >= 'a' && s_[i] <= 'z') ++i;
        if (i == 1) fail("a section's part must be a lowercase word");
        part = std::string(s_.substr(1, i - 1));
        s_.remove_prefix(i);
      }
      return cite::sec(n, part);
    }
    if (take("Figs. ")) {
      std::vector<int> ns{number()};
      while (s_.size() > 2 && s_.substr(0, 2) == ", " && s_[2] >= '0' && s_[2] <= '9') {
        s_.remove_prefix(2);
        ns.push_back(number());
      }
      if (ns.size() < 2) fail("'Figs.' names two figures or more");
      return {Citation::Kind::figures, {}, {}, std::move(ns), {}};
    }
    if (take("Fig. ")) return cite::figs({number()});
    if (take("Table ")) return cite::table(number());
    fail("no citation at '" + std::string(s_) + "'");
  }

  std::pair<int, int> equation_rest() {  // after "(": "N.M)"
    const int sec = number();
    if (!take(".")) fail("an equation number is (N.M)");
    const int n = number();
    if (!take(")")) fail("an equation number is (N.M)");
    return {sec, n};
  }

  int number() {
    std::size_t i = 0;
    int n = 0;
    while (i < s_.size() && i < 4 && s_[i] >= '0' && s_[i] <= '9') n = 10 * n + (s_[i++] - '0');
    if (i == 0 || n == 0) fail("expected a number from 1");
    s_.remove_prefix(i);
    return n;
  }

  bool take(std::string_view prefix) {
    if (s_.substr(0, prefix.size()) != prefix) return false;
    s_.remove_prefix(prefix.size());
    return true;
  }

  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument("'" + std::string(whole_) + "' is not a source: " + why);
  }

  std::string_view whole_, s_;
};

bool starts_a_citation(std::string_view s) {
  for (std::string_view p : {"(", "§", "Fig. ", "Figs. ", "Table "})
    if (s.substr(0, p.size()) == p) return true;
  return false;
}

}  // namespace

Source parse_source(std::string_view text, Paper paper) {
  Source out;
  for (Paper p : {Paper::roitenberg_1943, Paper::merkin_1963}) {
    const std::string_view name = paper_name(p);
    if (text.substr(0, name.size()) != name) continue;
    out.paper = p;
    std::string_view rest = text.substr(name.size());
    if (rest.empty()) return out;
    if (rest.front() != ' ')
      throw std::invalid_argument("'" + std::string(text) + "' is not a source: a space after the paper");
    out.cites = CiteReader(text, rest.substr(1)).all();
    return out;
  }
  if (starts_a_citation(text)) {
    out.paper = paper;
    out.cites = CiteReader(text, text).all();
  } else {
    out.other = std::string(text);
  }
  return out;
}

}  // namespace gyro
