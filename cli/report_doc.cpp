#include "report_doc.hpp"

#include <sstream>

namespace gyro::cli {

namespace {

std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += "\\|";
    else if (c == '\n') o += ' ';
    else o += c;
  }
  return o;
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string svg_of(const std::string& png) {
  return png.size() > 4 ? png.substr(0, png.size() - 4) + ".svg" : png;
}

}  // namespace

void Doc::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  Block b;
    b.kind = Block::table;
  b.header = std::move(header);
  b.rows = std::move(rows);
  blocks_.push_back(std::move(b));
}

void Doc::image(std::string src, std::string caption) {
  Block b;
    b.kind = Block::image;
  b.src = std::move(src);
  b.text = std::move(caption);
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
      case Block::heading: o << std::string(static_cast<std::size_t>(b.level), '#') << ' ' << b.text << "\n\n"; break;
      case Block::paragraph: o << b.text << "\n\n"; break;
      case Block::list:
        for (const auto& i : b.items) o << "- " << i << '\n';
        o << '\n';
        break;
      case Block::image:
        o << "![" << md_cell(b.text) << "](" << b.src << ")  \n*" << b.text << "* ([SVG](" << svg_of(b.src) << "))\n\n";
        break;
      case Block::table:
        o << '|';
        for (const auto& h : b.header) o << ' ' << md_cell(h) << " |";
        o << "\n|";
        for (std::size_t i = 0; i < b.header.size(); ++i) o << "---|";
        o << '\n';
        for (const auto& r : b.rows) {
          o << '|';
          for (const auto& c : r) o << ' ' << md_cell(c) << " |";
          o << '\n';
        }
        o << '\n';
        break;
    }
  }
  return o.str();
}

std::string Doc::html(const std::string& title) const {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.4}"
       "table{border-collapse:collapse;margin:1em 0;font-size:90%}td,th{border:1px solid #bbb;padding:3px 6px;"
       "vertical-align:top}th{background:#eee}img{max-width:100%;border:1px solid #ddd}"
       "figure{margin:1em 0}figcaption{font-style:italic}code{background:#f4f4f4}</style>\n</head><body>\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::heading: o << "<h" << b.level << '>' << esc(b.text) << "</h" << b.level << ">\n"; break;
      case Block::paragraph: o << "<p>" << esc(b.text) << "</p>\n"; break;
      case Block::list:
        o << "<ul>\n";
        for (const auto& i : b.items) o << "<li>" << esc(i) << "</li>\n";
        o << "</ul>\n";
        break;
      case Block::image:
        o << "<figure><img src=\"" << esc(b.src) << "\" alt=\"" << esc(b.text) << "\"><figcaption>" << esc(b.text)
          << " (<a href=\"" << esc(svg_of(b.src)) << "\">SVG</a>)</figcaption></figure>\n";
        break;
      case Block::table:
        o << "<table>\n<tr>";
        for (const auto& h : b.header) o << "<th>" << esc(h) << "</th>";
        o << "</tr>\n";
        for (const auto& r : b.rows) {
          o << "<tr>";
          for (const auto& c : r) o << "<td>" << esc(c) << "</td>";
          o << "</tr>\n";
        }
        o << "</table>\n";
        break;
    }
  }
  o << "</body></html>\n";
  return o.str();
}

}  // namespace gyro::cli
