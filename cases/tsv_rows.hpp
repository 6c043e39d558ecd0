// The papers' data tables (cases/equations.tsv, cases/cross_references.tsv), read as they are
// compiled in: '#' lines and blank lines skipped, the first other line the header, each row after
// it cut at its tabs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gyro::detail {

// Calls row(line_no, fields) for every row after the header, line_no counted from 1 in `text`.
template <class Row>
void for_each_tsv_row(std::string_view text, Row&& row) {
  bool header = true;
  int line_no = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> fields;
    for (std::size_t start = 0;;) {
      const std::size_t tab = line.find('\t', start);
      fields.emplace_back(line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
      if (tab == std::string_view::npos) break;
      start = tab + 1;
    }
    row(line_no, fields);
  }
}

}  // namespace gyro::detail
