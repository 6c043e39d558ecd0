// The case-file readers' input (reader.hpp): a case file read through the tracks' InputFile
// (regular files only, digested, capped), and the floats toml++ took out of double's range.
#include "reader.hpp"

#include "gyrobench/tracks/input_file.hpp"
#include "gyrobench/tracks/track.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace gyro::case_file_detail {

std::string read_file(const fs::path& file, const char* what, std::string* digest) {
  try {
    tracks::InputFile buf(file, what, kCaseFileMaxBytes);
    std::string text;
    char block[1 << 16];
    while (const std::size_t n = buf.read_some(block, sizeof block)) text.append(block, n);
    if (digest) *digest = buf.digest();
    return text;
  } catch (const tracks::TrackError& e) {
    throw CaseFileError(e.what());
  }
}

namespace {

// The literal at a node's place: from its column to the next character that ends a TOML value.
// `lines` holds where each line of `text` starts (found once, not per literal).
std::string_view literal_at(std::string_view text, const std::vector<std::size_t>& lines,
                            const toml::source_position& at) {
  if (at.line == 0 || at.line > lines.size()) return {};
  const std::size_t i = lines[at.line - 1] + (at.column > 0 ? at.column - 1 : 0);  // columns: ASCII here
  if (i >= text.size()) return {};
  std::size_t j = i;
  while (j < text.size() && std::string_view(" \t\r\n,]}#").find(text[j]) == std::string_view::npos) ++j;
  return text.substr(i, j - i);
}

void check_floats(const toml::node& n, std::string_view text, const std::vector<std::size_t>& lines,
                  const std::string& name) {
  if (const toml::table* t = n.as_table()) {
    for (auto&& [k, v] : *t) check_floats(v, text, lines, name);
  } else if (const toml::array* a = n.as_array()) {
    for (const toml::node& v : *a) check_floats(v, text, lines, name);
  } else if (const auto* f = n.as_floating_point()) {
    const double x = f->get();
    if (x != 0 && std::isnormal(x)) return;
    std::string lit(literal_at(text, lines, n.source().begin));
    lit.erase(std::remove(lit.begin(), lit.end(), '_'), lit.end());  // TOML's digit separators
    double y = 0;
    const char* b = lit.data() + (!lit.empty() && lit[0] == '+' ? 1 : 0);
    if (std::from_chars(b, lit.data() + lit.size(), y).ec == std::errc::result_out_of_range)
      throw CaseFileError(fmt::format("{}:{}:{}: {} is outside double's range (it would be taken as {})", name,
                                      n.source().begin.line, n.source().begin.column, one_line(lit), x));
  }
}

}  // namespace

void check_float_range(const toml::node& root, std::string_view text, const std::string& name) {
  std::vector<std::size_t> lines = {0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') lines.push_back(i + 1);
  check_floats(root, text, lines, name);
}

std::string track_instead(std::string_view text, const std::string& name) {
  std::optional<tracks::Format> f = tracks::format_of_name(name);
  const auto first = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (!f && first != std::string_view::npos) {
    if (text[first] == '$' || text[first] == '!') f = tracks::Format::nmea0183;
    if (text[first] == '<') f = tracks::Format::gpx;
  }
  if (!f) return {};
  const std::string file = fs::path(name).filename().string();
  return fmt::format(
      "{}: is a voyage log ({}), not a case file: a case file (TOML, docs/case-files.md) names it as [manoeuvre] "
      "track = \"{}\", and `gyrobench track {}` reads it alone",
      name, tracks::format_id(*f), one_line(file), one_line(file));
}

}  // namespace gyro::case_file_detail
