// What the case-file readers share (spec.cpp for the file and Roitenberg's vertical,
// gyroframe.cpp for Ishlinsky's gyroframe): reading a file, one-line messages, and the
// Reader that refuses an unknown key at its place with the nearest valid one.
#pragma once

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/models/constants.hpp"
#include "gyrobench/results/digest.hpp"
#include "gyrobench/tracks/track.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace gyro::case_file_detail {

namespace fs = std::filesystem;

inline constexpr double kDeg = constants::deg;
inline constexpr double kArcmin = constants::arcmin;

// The largest case file read (a case file is a few kilobytes of TOML; the cap keeps a wrong
// name from filling the memory).  A track's default cap is the readers' (tracks::Options).
// The shortest span of time a case file's time line resolves (a segment's duration, the step
// between two output times): a microsecond, far below the instruments' seconds-to-hours rates
// and far above the ~1e-12 s at which a solver's pieces stop being resolved at t ~ hours.
inline constexpr double kMinSpanS = 1e-6;
inline constexpr std::uintmax_t kCaseFileMaxBytes = std::uintmax_t{16} << 20;

// A case file's recorded track ([manoeuvre] track, track.cpp): the manoeuvre, what it is in one
// line (with the clock time of t = 0), and the latitude at t = 0 when the log's latitudes are
// used (`use_log_latitude`: [earth] latitude_deg is not given); the file, its rules and the
// reader's summary go to `out.track`.
struct TrackPart {
  std::shared_ptr<const SegmentManoeuvre> m;
  std::string text;
  std::optional<double> start_latitude;  // rad
};
class Reader;
TrackPart read_track_part(const toml::table& root, const Reader& man, const std::string& name, const fs::path& base,
                          bool use_log_latitude, CaseFileSpec& out);

// The whole file (a case file) and, if asked, the digest of its bytes.
std::string read_file(const fs::path& file, const char* what, std::string* digest = nullptr);
// Why a file given as a case file is a voyage log instead (by its name, or its first character:
// '$' or '!' of an NMEA sentence, '<' of XML), with how a case file names one; empty when it is
// not one.
std::string track_instead(std::string_view text, const std::string& name);

inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The keys a table holds, each read through here: an unknown key is an error at its place.
class Reader {
 public:
  Reader(const toml::table& t, std::string name, std::string where, std::vector<std::string> allowed)
      : t_(t), name_(std::move(name)), where_(std::move(where)), allowed_(std::move(allowed)) {
    for (auto&& [k, v] : t_) {
      const std::string key(k.str());
      if (std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end()) continue;
      std::string best;
      std::size_t d = 1000;
      for (const auto& a : allowed_)
        if (const std::size_t e = edit_distance(key, a); e < d) d = e, best = a;
      throw CaseFileError(at(k.source()) + "unknown key '" + key + "' in " + where_ +
                          (d <= std::max<std::size_t>(2, key.size() / 3) ? " (did you mean '" + best + "'?)"
                                                                         : " (valid: " + list() + ")"));
    }
  }

  bool has(const char* key) const { return t_.contains(key); }

  std::optional<double> number(const char* key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_number()) throw CaseFileError(at(n->source()) + key_name(key) + " must be a number");
    // An integer is taken as the nearest double (toml++'s value<double>() refuses one that a
    // double does not hold exactly, 4888888888888888885 say: found by fuzz_case_file).
    const double x = n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
    if (!std::isfinite(x)) throw CaseFileError(at(n->source()) + key_name(key) + " must be finite");
    return x;
  }
  double number(const char* key, double fallback) const { return number(key).value_or(fallback); }
  double required(const char* key) const {
    if (auto x = number(key)) return *x;
    throw CaseFileError(at(t_.source()) + where_ + " needs '" + key + "'");
  }
  std::optional<bool> boolean(const char* key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_boolean()) throw CaseFileError(at(n->source()) + key_name(key) + " must be true or false");
    return n->value<bool>().value();
  }
  std::optional<std::string> text(const char* key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) throw CaseFileError(at(n->source()) + key_name(key) + " must be a string");
    return n->value<std::string>().value();
  }
  const toml::node* node(const char* key) const { return t_.get(key); }

  // A check on a value read: `ok` or an error at the key's place.
  void require(bool ok, const char* key, const std::string& why) const {
    if (ok) return;
    const toml::node* n = t_.get(key);
    throw CaseFileError(at(n ? n->source() : t_.source()) + key_name(key) + " " + why);
  }

  // A key as the file writes it: "[output].t_end_s" in a table, "solvers" at the top (where is
  // "the file").
  std::string key_name(const char* key) const { return where_ == "the file" ? std::string(key) : where_ + "." + key; }

  std::string at(const toml::source_region& r) const {
    return r.begin.line ? fmt::format("{}:{}:{}: ", name_, r.begin.line, r.begin.column) : name_ + ": ";
  }

 private:
  std::string list() const {
    std::string s;
    for (const auto& a : allowed_) s += (s.empty() ? "" : ", ") + a;
    return s;
  }
  const toml::table& t_;
  std::string name_, where_;
  std::vector<std::string> allowed_;
};

inline const toml::table* table_at(const toml::table& root, const char* key, const std::string& name, bool required) {
  const toml::node* n = root.get(key);
  if (!n) {
    if (required) throw CaseFileError(name + ": the file needs a [" + std::string(key) + "] table");
    return nullptr;
  }
  if (!n->is_table()) {
    const auto& r = n->source();
    throw CaseFileError(
        fmt::format("{}:{}:{}: '{}' must be a table ([{}])", name, r.begin.line, r.begin.column, key, key));
  }
  return n->as_table();
}

// Refuses a float written in the file that toml++ took as 0 or a subnormal although it is not:
// 1e-400 is outside double's range, as a track cell or the command line says (a parameter
// silently 0 would be another instrument).  `text` is the file as parsed (input.cpp).
void check_float_range(const toml::node& root, std::string_view text, const std::string& name);

// [random_manoeuvre] (random.cpp).
RandomManoeuvreSpec parse_random_manoeuvre(const toml::table& root, const std::string& name);

// Ishlinsky's gyroframe from the file's [instrument], [earth], [manoeuvre] and [initial]
// (gyroframe.cpp).
GyroframeFileSpec parse_gyroframe(const toml::table& root, const std::string& name);
// The spec (with `gyroframe` set) as a case.
LoadedCase make_gyroframe_file_case(const CaseFileSpec& spec);

}  // namespace gyro::case_file_detail
