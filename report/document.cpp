#include "gyrobench/report/document.hpp"

#include <cctype>
#include <regex>
#include <sstream>
#include <string_view>

namespace gyro::report {

namespace {

// Whole words (not touching a letter, digit, _ or -) that name a Greek letter, written as that
// letter; a digit after it, directly or after _, as a subscript (omega1 -> ω₁, sigma_1 -> σ₁).
std::string greek_words(const std::string& s) {
  static const std::pair<std::string_view, std::string_view> greek[] = {
      {"omega", "ω"}, {"Omega", "Ω"}, {"nu", "ν"},    {"pi", "π"},  {"eps", "ε"},   {"epsilon", "ε"}, {"lambda", "λ"},
      {"mu", "μ"},    {"phi", "φ"},   {"psi", "ψ"},   {"chi", "χ"}, {"alpha", "α"}, {"beta", "β"},    {"gamma", "γ"},
      {"delta", "δ"}, {"theta", "θ"}, {"sigma", "σ"}, {"tau", "τ"}, {"Delta", "Δ"}, {"inf", "∞"}};
  static const char* const sub[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (!std::isalpha(static_cast<unsigned char>(s[i])) || (i > 0 && word_char(s[i - 1]))) {
      out += s[i++];
      continue;
    }
    std::size_t j = i;
    while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
    const std::string_view w(s.data() + i, j - i);
    std::string_view g;
    for (const auto& [name, letter] : greek)
      if (w == name) g = letter;
    // The subscript: a digit right after the word (or after one _), then a word boundary.
    std::size_t k = j;
    int digit = -1;
    if (k < s.size() && s[k] == '_') ++k;
    if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k])) && (k + 1 >= s.size() || !word_char(s[k + 1]))) {
      digit = s[k] - '0';
      ++k;
    } else {
      k = j;
    }
    if (!g.empty() && (k >= s.size() || !word_char(s[k]))) {
      out += g;
      if (digit >= 0) out += sub[digit];
      i = k;
    } else {
      out.append(w);
      i = j;
    }
  }
  return out;
}

// The papers' ASCII formulas as a reader writes them: Greek letters, √, superscripts, ≤ and ±.
// Whole words only (an id such as "delta-bracket" or a parameter such as "s_nu" stays as it is),
// and never inside `code`.
std::string pretty_plain(std::string s) {
  static const std::vector<std::pair<std::regex, std::string>> rules = [] {
    std::vector<std::pair<std::regex, std::string>> r;
    // sqrt(token) -> √token; sqrt(expression) -> √(expression)
    r.emplace_back(std::regex(R"(\bsqrt\(([A-Za-z0-9]+)\))"), "√$1");
    r.emplace_back(std::regex(R"(\bsqrt\()"), "√(");
    const std::pair<const char*, const char*> sup[] = {{"\\^-1\\b", "⁻¹"}, {"\\^1\\b", "¹"}, {"\\^2\\b", "²"},
                                                       {"\\^3\\b", "³"},   {"\\^4\\b", "⁴"}, {"\\^N\\b", "ᴺ"}};
    for (const auto& [a, b] : sup) r.emplace_back(std::regex(a), b);
    r.emplace_back(std::regex("<="), "≤");
    r.emplace_back(std::regex(">="), "≥");
    r.emplace_back(std::regex(R"(\+-)"), "±");
    r.emplace_back(std::regex("->"), "→");
    return r;
  }();
  for (const auto& [re, to] : rules) s = std::regex_replace(s, re, to);
  return greek_words(s);
}

// Control bytes (ESC, BEL, ... from a case file's title) as visible \xNN: a report carries no
// terminal escape or invisible byte.  Line breaks and tabs stay.
std::string visible(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string o;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n' && c != '\t') || u == 0x7f) {
      o += "\\x";
      o += hex[u >> 4];
      o += hex[u & 15];
    } else {
      o += c;
    }
  }
  return o;
}

// `pretty_plain` outside backtick spans; `code` passes through `code` (Markdown) or becomes
// <code> (HTML, escaped).
std::string inline_text(const std::string& raw, bool html, std::string (*escape)(const std::string&)) {
  const std::string s = visible(raw);
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t a = s.find('`', i);
    const std::size_t b = a == std::string::npos ? std::string::npos : s.find('`', a + 1);
    if (b == std::string::npos) {
      const std::string rest = pretty_plain(s.substr(i));
      out += html ? escape(rest) : rest;
      break;
    }
    const std::string before = pretty_plain(s.substr(i, a - i)), code = s.substr(a + 1, b - a - 1);
    out += html ? escape(before) + "<code>" + escape(code) + "</code>" : before + "`" + code + "`";
    i = b + 1;
  }
  return out;
}

std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|')
      o += "\\|";
    else if (c == '\n')
      o += ' ';
    else
      o += c;
  }
  return o;
}

std::string esc(const std::string& raw) {
  std::string o;
  for (char c : visible(raw)) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

}  // namespace

// GitHub's heading anchors: lower case, ASCII punctuation but - and _ dropped (and the dashes,
// relations and arrows pretty_plain writes), spaces to hyphens; other letters kept.
std::string anchor_of(const std::string& heading) {
  const std::string text = pretty_plain(heading);
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (std::isalnum(c) || c == '-' || c == '_')
        out += static_cast<char>(std::tolower(c));
      else if (c == ' ')
        out += '-';
      ++i;
      continue;
    }
    std::size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
    const std::string ch = text.substr(i, n);
    static const char* const dropped[] = {"—", "–", "≤", "≥", "±", "→", "·", "×", "∞", "√"};
    bool drop = false;
    for (const char* d : dropped) drop = drop || ch == d;
    if (!drop) out += ch;
    i += n;
  }
  return out;
}

namespace {

std::string md(const std::string& s) { return inline_text(s, false, nullptr); }
std::string ht(const std::string& s) { return inline_text(s, true, esc); }

std::string svg_of(const std::string& png) { return png.size() > 4 ? png.substr(0, png.size() - 4) + ".svg" : png; }

}  // namespace

void Doc::table(Table t) {
  Block b;
  b.kind = Block::table;
  b.table_data = std::move(t);
  blocks_.push_back(std::move(b));
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string csv_table(const Table& t) {
  std::string o;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) o += (i ? "," : "") + csv_field(cells[i]);
    o += '\n';
  };
  line(t.header);
  for (const auto& r : t.rows) line(r);
  return o;
}

std::string markdown_table(const Table& t) {
  std::ostringstream o;
  o << '|';
  for (const auto& h : t.header) o << ' ' << md_cell(md(h)) << " |";
  o << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) o << "---|";
  o << '\n';
  for (const auto& r : t.rows) {
    o << '|';
    for (const auto& c : r) o << ' ' << md_cell(md(c)) << " |";
    o << '\n';
  }
  return o.str();
}

std::string html_table(const Table& t) {
  std::ostringstream o;
  o << "<table>\n<tr>";
  for (const auto& h : t.header) o << "<th>" << ht(h) << "</th>";
  o << "</tr>\n";
  for (const auto& r : t.rows) {
    o << "<tr>";
    for (const auto& c : r) o << "<td>" << ht(c) << "</td>";
    o << "</tr>\n";
  }
  o << "</table>\n";
  return o.str();
}

void Doc::image(std::string src, std::string caption) {
  Block b;
  b.kind = Block::image;
  b.src = std::move(src);
  b.text = std::move(caption);
  blocks_.push_back(std::move(b));
}

void Doc::contents(std::vector<std::string> headings) {
  Block b;
  b.kind = Block::list;
  b.items = std::move(headings);
  b.links = true;
  blocks_.push_back(std::move(b));
}

void Doc::list(std::vector<std::string> items) {
  Block b;
  b.kind = Block::list;
  b.items = std::move(items);
  blocks_.push_back(std::move(b));
}

std::vector<std::string> Doc::references() const {
  std::vector<std::string> r;
  for (const auto& b : blocks_)
    if (b.kind == Block::image) {
      r.push_back(b.src);
      r.push_back(svg_of(b.src));
    }
  return r;
}

std::string Doc::markdown() const {
  std::ostringstream o;
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::heading:
        o << std::string(static_cast<std::size_t>(b.level), '#') << ' ' << md(b.text) << "\n\n";
        break;
      case Block::paragraph:
        o << md(b.text) << "\n\n";
        break;
      case Block::list:
        for (const auto& i : b.items) o << "- " << (b.links ? "[" + md(i) + "](#" + anchor_of(i) + ")" : md(i)) << '\n';
        o << '\n';
        break;
      case Block::image:
        o << "![" << md_cell(md(b.text)) << "](" << b.src << ")  \n*" << md(b.text) << "* ([SVG](" << svg_of(b.src)
          << "))\n\n";
        break;
      case Block::table:
        o << markdown_table(b.table_data) << '\n';
        break;
    }
  }
  return o.str();
}

std::string Doc::html(const std::string& title) const {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.4}"
       "table{border-collapse:collapse;margin:1em "
       "0;font-size:90%;display:block;overflow-x:auto;max-width:100%}td,th{border:1px solid #bbb;padding:3px 6px;"
       "vertical-align:top}th{background:#eee}img{max-width:100%;border:1px solid #ddd}"
       "figure{margin:1em 0}figcaption{font-style:italic}code{background:#f4f4f4}</style>\n</head><body>\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::heading:
        o << "<h" << b.level << " id=\"" << esc(anchor_of(b.text)) << "\">" << ht(b.text) << "</h" << b.level << ">\n";
        break;
      case Block::paragraph:
        o << "<p>" << ht(b.text) << "</p>\n";
        break;
      case Block::list:
        o << "<ul>\n";
        for (const auto& i : b.items)
          o << "<li>" << (b.links ? "<a href=\"#" + esc(anchor_of(i)) + "\">" + ht(i) + "</a>" : ht(i)) << "</li>\n";
        o << "</ul>\n";
        break;
      case Block::image:
        o << "<figure><img src=\"" << esc(b.src) << "\" alt=\"" << esc(pretty_plain(b.text)) << "\"><figcaption>"
          << ht(b.text) << " (<a href=\"" << esc(svg_of(b.src)) << "\">SVG</a>)</figcaption></figure>\n";
        break;
      case Block::table:
        o << html_table(b.table_data);
        break;
    }
  }
  o << "</body></html>\n";
  return o.str();
}

}  // namespace gyro::report
