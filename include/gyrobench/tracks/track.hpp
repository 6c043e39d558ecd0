// A voyage as it was recorded: the readers of the formats a ship's or a phone's instruments write
// (NMEA 0183, GPX 1.1, CSV with any columns), each producing the same samples of time, speed
// and course over ground (and latitude where the log has positions), and the rules every format
// shares — times from the first sample, stops, gaps, reversals — with a summary of what was
// read.  docs/tracks.md states every rule; each reader cites the format's own definition.
//
// The samples are Roitenberg's inputs: speed and course linear between samples (track_manoeuvre,
// models/manoeuvre.hpp), so the exact propagator stays exact on a recorded voyage.
#pragma once

#include "gyrobench/ode/error.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyro::tracks {

// A log that cannot be used: exit 2 with this one-line message, naming the file and the line.
class TrackError : public InputError {
 public:
  using InputError::InputError;
};

enum class Format { csv, nmea0183, gpx };
// "csv", "nmea0183", "gpx"; nullopt for any other text.
std::optional<Format> parse_format(std::string_view text);
const char* format_id(Format f);
// The ids for a message: "csv, nmea0183 or gpx" (quoted: "\"csv\", \"nmea0183\" or \"gpx\"").
std::string format_choices(bool quoted);
// By the name's extension (case-insensitive): .csv; .nmea, .log, .txt; .gpx.  nullopt: unknown.
std::optional<Format> format_of_name(const std::filesystem::path& file);

enum class SpeedUnit { mps, knots, kmh };
std::optional<SpeedUnit> parse_speed_unit(std::string_view text);  // "m/s", "kn", "km/h"

// The columns of a CSV ([track] in a case file).  Without a map the two shipped headers are
// read: t_s,speed,course_deg and t_s,v_north,v_east (m/s, s, degrees).
struct CsvColumns {
  std::string time;                 // column name; seconds, or ISO 8601 timestamps (told per cell)
  std::string speed, course;        // speed in speed_unit, course over ground in degrees true
  std::string v_north, v_east;      // or velocity components in speed_unit
  std::string latitude, longitude;  // optional: degrees north, east
  SpeedUnit speed_unit = SpeedUnit::mps;
  char delimiter = ',';
};

// The NMEA sentences that carry a time, in the order an NMEA log's clock prefers them
// (docs/tracks.md): RMC (the velocity's own fix, with its date), GGA and GNS (a fix), GLL (a
// position), ZDA (a time alone).
enum class TimeSentence { rmc, gga, gns, gll, zda };
// "RMC", "GGA", "GNS", "GLL", "ZDA"; nullopt for any other text.
std::optional<TimeSentence> parse_time_sentence(std::string_view text);
const char* time_sentence_id(TimeSentence s);

// What the rules shared by every format do with the samples a reader gives.
enum class GapRule { refuse, straight, linear };
// How the front end that reads the track spells the settings a message tells the user to change:
// a case file's keys by default, `gyrobench track`'s options on the command line (for_command_line).
struct OptionNames {
  std::string max_gap_s = "[manoeuvre] max_gap_s";
  std::string gaps_straight = "gaps = \"straight\"", gaps_linear = "gaps = \"linear\"";
  std::string format = "[manoeuvre] track_format = " + format_choices(true);
  std::string time_source = "[manoeuvre] track_time_source";
  std::string vtg_epoch = "[manoeuvre] track_vtg_epoch = \"next\"";
  std::string max_bytes = "[manoeuvre] track_max_mib";  // empty: the front end has no such setting
  static OptionNames for_command_line() {
    return {"--max-gap-s",
            "--gaps straight",
            "--gaps linear",
            "--format " + format_choices(false),
            "--time-source",
            "--vtg-epoch next",
            ""};
  }
};
struct Options {
  std::optional<Format> format;             // default: by the file's extension
  std::optional<CsvColumns> columns;        // a CSV's column map (default: the shipped headers)
  double hold_course_below_speed = 0.2;     // m/s: below it the course is held (0: linear as given)
  double max_gap_s = 60;                    // an interval longer is a gap
  GapRule gaps = GapRule::refuse;           // refuse a gap; hold the velocity through it; or linear
  std::optional<TimeSentence> time_source;  // NMEA: the clock's sentence (default: by the rule)
  bool vtg_opens_epoch = false;             // NMEA: a VTG between epochs is the next one's (default: the one before)
  std::uintmax_t max_bytes = std::uintmax_t{1} << 30;  // 1 GiB ([manoeuvre] track_max_mib; 10^6 samples ~ 30 MiB)
  OptionNames names;
};

struct Sample {
  double t = 0;                                                 // s from the log's first sample
  double speed = 0;                                             // m/s, >= 0
  double course = 0;                                            // rad, clockwise from true north
  double latitude = std::numeric_limits<double>::quiet_NaN();   // rad; NaN where the log has none
  double longitude = std::numeric_limits<double>::quiet_NaN();  // rad, east; NaN where the log has none
};

// What was read, as `gyrobench track` prints it.
struct Summary {
  std::string file, format;
  std::size_t samples = 0, lines = 0;
  double span_s = 0;
  std::string clock_start;  // the clock time of t = 0 (ISO 8601 UTC; a time of day without a date) or empty
  std::size_t stops = 0;    // spells below hold_course_below_speed (or at rest when it is 0)
  double stopped_s = 0, longest_stop_s = 0;
  std::size_t gaps = 0;  // intervals longer than max_gap_s (held or linear when allowed)
  double longest_interval_s = 0, longest_interval_at_s = 0;
  std::size_t inserted = 0;  // samples inserted at a reversal's least speed or a held gap
  std::map<std::string, std::size_t, std::less<>> dropped;  // by reason
  std::map<std::string, std::size_t, std::less<>> skipped;  // sentences not used, by type
  double max_turn_rate = 0, max_turn_rate_at_s = 0;         // rad/s between samples
  double max_accel = 0, max_accel_at_s = 0;                 // m/s², along the track and across it
  bool implausible = false;                                 // max_accel above 0.5 g
  std::string time_source;                                  // NMEA: the clock's sentence ("RMC", ...), else empty
  struct Disagreement {
    std::size_t sentences = 0;  // sentences whose time differs from their epoch's clock time
    double largest_s = 0;       // by at most this much
  };
  std::map<std::string, Disagreement, std::less<>> clock_disagreements;  // by sentence (NMEA)
  std::size_t late_dates = 0;        // NMEA dates one day behind just after midnight, taken as the next day
  std::size_t course_not_given = 0;  // samples whose course the receiver left empty (held)
  std::size_t vtg_velocities = 0,
              vtg_between_epochs = 0;      // NMEA: samples a VTG timed; of them between two epochs' times
  bool vtg_opens_epoch = false;            // such a VTG was timed by the next epoch
  bool velocities_from_positions = false;  // NMEA without RMC or VTG: geodesics between its epochs' positions
  bool has_latitude = false;
  double latitude_min = 0, latitude_max = 0;  // rad
  std::string digest;                         // of the file's bytes
};
inline constexpr double kImplausibleAccel = 0.5 * 9.80665;  // m/s²: 0.5 g, no ship turns or brakes so

struct Track {
  std::vector<Sample> samples;
  Summary summary;
};

// The samples one at a time, in time order, after every rule; the summary at the end.  Memory is
// independent of the log's length (only the samples before the first moving one are held).
using SampleSink = std::function<void(const Sample&)>;
Summary read_track(const std::filesystem::path& file, const Options& options, const SampleSink& sink);
Track read_track(const std::filesystem::path& file, const Options& options);
// The same from text in memory (tests, fuzzing); `name` is the file's name in messages and picks
// the format when options.format is not set.
Track parse_track(std::string_view text, const std::string& name, const Options& options);

// The summary as text, one fact per line (gyrobench track, study).
std::string summary_text(const Summary& s);

}  // namespace gyro::tracks
