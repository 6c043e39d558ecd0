// A small document model rendered twice, to Markdown and to self-contained HTML, so that
// index.md and index.html say the same thing.  Text is written as the cases write it (ASCII
// formulas, `code` in backticks); both renderings show the formulas with Greek letters, √ and
// superscripts, and HTML shows code spans as <code>.  Headings carry GitHub's anchors, so the
// contents link in both.
#pragma once

#include <string>
#include <vector>

namespace gyro::cli {

struct Block {
  enum Kind { heading, paragraph, table, image, list };
  Kind kind = paragraph;
  int level = 1;                                // heading
  std::string text;                             // heading, paragraph; image caption
  std::vector<std::string> header;              // table
  std::vector<std::vector<std::string>> rows;   // table
  std::string src, alt;                         // image (PNG; an SVG of the same stem beside it)
  std::vector<std::string> items;               // list
  bool links = false;                           // list: each item links to the heading of its text
};

// The anchor of a heading, as GitHub computes it for Markdown (and index.html uses as its id).
std::string anchor_of(const std::string& heading);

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
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  void image(std::string src, std::string caption);
  void list(std::vector<std::string> items);
  // A list of links to the headings of these texts (the contents).
  void contents(std::vector<std::string> headings);
  std::string markdown() const;
  std::string html(const std::string& title) const;
  // Every file an image block points at (PNG and SVG), relative to the document.
  std::vector<std::string> references() const;

 private:
  std::vector<Block> blocks_;
};

}  // namespace gyro::cli
