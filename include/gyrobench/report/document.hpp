// A small document model rendered twice, to Markdown and to self-contained HTML, so that
// index.md and index.html say the same thing.  Text is written as the cases write it (ASCII
// formulas, `code` in backticks); both renderings show the formulas with Greek letters, √ and
// superscripts, and HTML shows code spans as <code>.  Headings carry GitHub's anchors, so the
// contents link in both.
//
// One table type (results' Table) renders three ways: markdown_table, html_table, csv_table —
// the page's tables and every CSV file go through these, with one CSV quoting rule (csv_field).
#pragma once

#include "gyrobench/results/records.hpp"

#include <string>
#include <vector>

namespace gyro::report {

struct Block {
  enum Kind { heading, paragraph, table, image, list };
  Kind kind = paragraph;
  int level = 1;                   // heading
  std::string text;                // heading, paragraph; image caption
  Table table_data;                // table (its header and rows)
  std::string src;                 // image (PNG; an SVG of the same stem beside it)
  std::vector<std::string> items;  // list
  bool links = false;              // list: each item links to the heading of its text
};

// The anchor of a heading, as GitHub computes it for Markdown (and index.html uses as its id).
std::string anchor_of(const std::string& heading);

// RFC 4180: a field with a comma, a quote, CR or LF is quoted, its quotes doubled; any other as
// it is.
std::string csv_field(const std::string& s);
// Header line and rows, each line ended by LF; cells as they are (no formula rewriting).
std::string csv_table(const Table& t);
// The table in the page: formulas pretty-printed, `code` kept (Markdown) or as <code> (HTML).
std::string markdown_table(const Table& t);
std::string html_table(const Table& t);

class Doc {
 public:
  void h(int level, std::string text) {
    Block b;
    b.kind = Block::heading;
    b.level = level;
    b.text = std::move(text);
    blocks_.push_back(std::move(b));
  }
  void p(std::string text) {
    Block b;
    b.kind = Block::paragraph;
    b.text = std::move(text);
    blocks_.push_back(std::move(b));
  }
  void table(Table t);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
    table(Table{{}, {}, std::move(header), std::move(rows)});
  }
  void image(std::string src, std::string caption);
  void list(std::vector<std::string> items);
  // A list of links to the headings of these texts (the contents).
  void contents(std::vector<std::string> headings);
  std::string markdown() const;
  std::string html(const std::string& title) const;
  // Every file an image block points at (PNG and SVG), relative to the document.
  std::vector<std::string> references() const;
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  std::vector<Block> blocks_;
};

}  // namespace gyro::report
