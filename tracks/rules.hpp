// What the track readers share (private to tracks/): the lines of a file or a text, the raw
// sample a reader gives, the rules every format obeys after it (rules.cpp), and the clock.
#pragma once

#include "gyrobench/tracks/input_file.hpp"
#include "gyrobench/tracks/track.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyro::tracks::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kDegree = 0.017453292519943295;  // π/180
inline constexpr double kKnot = 1852.0 / 3600.0;         // m/s: the international nautical mile an hour
inline constexpr double kKmh = 1000.0 / 3600.0;          // m/s

// The lines of a file (streamed in blocks: a line is a view valid until the next call) or of a
// text in memory; '\n' ends a line, a '\r' before it is removed.
class LineSource {
 public:
  LineSource(std::string_view text, std::string name);
  // `cap_setting`: the front end's name of the setting that raises the cap (empty: none).
  LineSource(const std::filesystem::path& file, std::uintmax_t max_bytes, const std::string& cap_setting);
  bool next(std::string_view& line);
  std::size_t line_no() const { return line_no_; }
  const std::string& name() const { return name_; }
  std::string digest() const;
  // The whole input (GPX: its parser needs the document): the text, or the file's bytes.
  std::string rest();
  // The file's size cap (what a reader may hold of it, its parse included); none for a text.
  std::uintmax_t max_bytes() const { return max_bytes_; }
  const std::string& cap_setting() const { return cap_setting_; }
  // The longest line next() returns: a longer one is refused at its line number (a text log's
  // lines are under 200 bytes; a file with no newline is not one).
  static constexpr std::size_t kMaxLine = std::size_t{1} << 20;

 private:
  bool refill();
  std::string name_;
  std::string_view text_;   // memory: the unread text; file: the unread part of buf_
  std::string_view whole_;  // memory: the whole text (its digest)
  std::unique_ptr<InputFile> file_;
  std::vector<char> buf_;
  std::size_t line_no_ = 0;
  std::uintmax_t max_bytes_ = UINTMAX_MAX;
  std::string cap_setting_;
  bool eof_ = false;
  std::string carry_;  // a line longer than the block
};

// A sample as a reader gives it: a time on the log's own clock (s), and either speed and course
// or velocity components.  NaN course: not given (held by the rules).
struct RawSample {
  double t = 0;
  double speed = kNaN, course = kNaN;        // m/s, rad
  double v_north = kNaN, v_east = kNaN;      // m/s (components: speed is NaN)
  double latitude = kNaN, longitude = kNaN;  // rad
  std::size_t line = 0;
};

// The rules shared by every format, applied as samples arrive (docs/tracks.md): times from the
// first sample; increasing by at least the resolution; gaps; components to speed and course
// with a reversal passed at its least speed; the course held while stopped; the summary's stops,
// turn rates and accelerations.
class Rules {
 public:
  Rules(const Options& o, std::string name, Summary& summary, const SampleSink& sink);
  void add(const RawSample& raw);
  // After the last sample: at least two, or a TrackError.
  void finish();
  // How a time on the log's clock is written in a message (default: "12.5 s").
  void set_clock(std::function<std::string(double)> c) { clock_ = std::move(c); }
  [[noreturn]] void fail(std::size_t line, const std::string& what) const;

 private:
  void emit(Sample s);
  void deliver(const Sample& s);
  std::string clock(double t) const;
  Options o_;
  std::string name_;
  Summary& sum_;
  const SampleSink& sink_;
  std::function<std::string(double)> clock_;
  std::optional<double> t0_;
  bool have_prev_ = false;
  RawSample prev_raw_{};
  Sample last_{};                // the last emitted (its course NaN while held back)
  Sample prev_{};                // the last delivered
  std::vector<Sample> pending_;  // before the first course
  double held_ = kNaN;
  bool stopped_ = false;
  double stop_from_ = 0;
};

// Days since 1970-01-01 of a proleptic Gregorian date (Hinnant's days_from_civil).
long days_from_civil(long y, unsigned m, unsigned d);
// The same of a date that exists (month 1 to 12, day 1 to the month's length in year y: not 31
// April, 29 February only in a leap year), or nullopt.
std::optional<long> civil_date(long y, long m, long d);
// "YYYY-MM-DDThh:mm:ss.sssZ" of Unix seconds (to the microsecond, trailing zeros dropped).
std::string iso_utc(double unix_s);
// ISO 8601 date and time ("2026-12-18T00:46:46.25Z", "+01:00", "-0500", "+01"; a space or RFC 3339's "t" for the T, "z"
// for Z; no zone: UTC) as Unix seconds; nullopt if `text` is not one.
std::optional<double> parse_iso8601(std::string_view text, bool* leap_second = nullptr);

// The times of a log of ISO 8601 timestamps, leap seconds counted: 23:59:60 is the second after
// 23:59:59, and every time after it one second later than its Unix time (which has no leap
// seconds: 23:59:60 and the next 00:00:00 are the same Unix time).
class IsoTimes {
 public:
  std::optional<double> at(std::string_view text);

 private:
  std::vector<double> leap_ends_;  // the Unix times at which the log's leap seconds end
};
// A decimal number, the whole text (no hex, no inf), or nullopt.
std::optional<double> decimal(std::string_view text);

// The readers (csv.cpp, nmea.cpp, gpx.cpp), each feeding `rules` and filling the summary's
// dropped, skipped and clock_start.
void read_csv(LineSource& in, const Options& o, Rules& rules, Summary& sum);
void read_nmea(LineSource& in, const Options& o, Rules& rules, Summary& sum);
void read_gpx(LineSource& in, const Options& o, Rules& rules, Summary& sum);

// A text from the file made one line for a message (control bytes as \xNN, at most 40 chars).
std::string shown(std::string_view s);
// Why a log's first line says the file is not text gyrobench reads (UTF-16, as Excel's "Unicode
// text" saves; NUL bytes; lines ended by CR alone, as classic Mac OS ends them, which make the
// whole file one line), or empty.  `sentences`: an NMEA log's, where binary noise may come first
// and only a CR before a sentence's '$' or '!' says how its lines end.
std::string first_line_problem(std::string_view line, bool sentences);

}  // namespace gyro::tracks::detail
