// gyrobench track FILE: what a recorded voyage was read as — a log (NMEA 0183, GPX, CSV) or a
// case file's [manoeuvre] track under the file's rules — as a summary (samples, span, the clock
// time of t = 0, stops, gaps, sentences dropped by reason, the largest turn rate and
// acceleration), and with --csv the samples themselves as t_s,speed,course_deg (and
// latitude_deg when the log has positions), the form a case file's track takes.
#include "args.hpp"

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/tracks/track.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <numbers>
#include <optional>

namespace gyro::cli {

namespace {

struct TrackSettings {
  std::string file, format, gaps, time_source, vtg_epoch;
  std::optional<double> hold, max_gap;
  bool csv = false;
};

bool is_case_file(const std::string& f) {
  const auto ext = std::filesystem::path(f).extension().string();
  return ext == ".toml" || ext == ".TOML";
}

int track(const TrackSettings& set) {
  std::filesystem::path file = set.file;
  tracks::Options o;
  if (is_case_file(set.file)) {
    if (!set.format.empty() || !set.gaps.empty() || set.hold || set.max_gap || !set.time_source.empty() ||
        !set.vtg_epoch.empty())
      throw UsageError(
          "track: a case file's track is read by the file's own rules ([manoeuvre] track_format, "
          "gaps, max_gap_s, hold_course_below_speed, track_time_source, track_vtg_epoch); the options are for a log "
          "given directly");
    const CaseFileSpec spec = load_case_spec(set.file);
    if (!spec.track) throw UsageError("track: " + printable(set.file) + " has no [manoeuvre] track");
    if (!set.csv) {  // loading the case read the track once already: its summary is the answer
      std::fputs(tracks::summary_text(spec.track->summary).c_str(), stdout);
      if (std::fflush(stdout) != 0 || std::ferror(stdout)) throw FailureError("track: writing to stdout failed");
      return kExitOk;
    }
    file = spec.track->file;
    o = spec.track->options;
  } else {
    o.names = tracks::OptionNames::for_command_line();
    if (!set.format.empty()) {
      o.format = tracks::parse_format(set.format);
      if (!o.format) throw UsageError("track: --format must be " + tracks::format_choices(false));
    }
    if (!set.time_source.empty()) {
      o.time_source = tracks::parse_time_sentence(set.time_source);
      if (!o.time_source) throw UsageError("track: --time-source must be RMC, GGA, GNS, GLL or ZDA");
    }
    if (!set.vtg_epoch.empty()) {
      if (set.vtg_epoch != "previous" && set.vtg_epoch != "next")
        throw UsageError("track: --vtg-epoch must be previous or next");
      o.vtg_opens_epoch = set.vtg_epoch == "next";
    }
    if (set.hold) {
      if (!(*set.hold >= 0)) throw UsageError("track: --hold-course-below-speed must be >= 0 (m/s)");
      o.hold_course_below_speed = *set.hold;
    }
    if (set.max_gap) {
      if (!(*set.max_gap > 0)) throw UsageError("track: --max-gap-s must be > 0 (s)");
      o.max_gap_s = *set.max_gap;
    }
    if (!set.gaps.empty()) {
      if (set.gaps != "refuse" && set.gaps != "straight" && set.gaps != "linear")
        throw UsageError("track: --gaps must be refuse, straight or linear");
      o.gaps = set.gaps == "straight" ? tracks::GapRule::straight
               : set.gaps == "linear" ? tracks::GapRule::linear
                                      : tracks::GapRule::refuse;
    }
  }
  constexpr double deg = 180 / std::numbers::pi;
  // The samples go out as they are read (a log of any length in constant memory); the latitude
  // column is there when the first sample has one (a log with positions has them throughout).
  bool header = false, with_lat = false;
  std::string buf;
  const tracks::SampleSink sink = [&](const tracks::Sample& s) {
    if (!set.csv) return;
    if (!header) {
      header = true;
      with_lat = !std::isnan(s.latitude);
      std::fputs(with_lat ? "t_s,speed,course_deg,latitude_deg\n" : "t_s,speed,course_deg\n", stdout);
    }
    buf = fmt::format("{:.17g},{:.17g},{:.17g}", s.t, s.speed, s.course * deg);
    if (with_lat) buf += std::isnan(s.latitude) ? std::string(",") : fmt::format(",{:.17g}", s.latitude * deg);
    buf += '\n';
    std::fputs(buf.c_str(), stdout);
  };
  // With --csv the log is read twice, first to check it: a log refused at a line prints no sample.
  if (set.csv) tracks::read_track(file, o, tracks::SampleSink{});
  const tracks::Summary sum = tracks::read_track(file, o, sink);
  std::fputs(tracks::summary_text(sum).c_str(), set.csv ? stderr : stdout);
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) throw FailureError("track: writing to stdout failed");
  return kExitOk;
}

}  // namespace

Action add_track(CLI::App& app) {
  auto* cmd = app.add_subcommand("track");
  cmd->description(
      "what a recorded voyage was read as: a summary, or the samples (--csv)\n\n"
      "Reads FILE, a log (NMEA 0183: .nmea, .log, .txt; GPX: .gpx; CSV: .csv) or a case file (.toml)\n"
      "whose [manoeuvre] track it reads by the file's rules, and prints: the samples and their span,\n"
      "the clock time of t = 0, the stops (below the hold speed), the gaps, the sentences dropped by\n"
      "reason and skipped by type, the latitudes, the largest turn rate and acceleration (above\n"
      "0.5 g: flagged implausible).  With --csv the samples go to stdout as t_s,speed,course_deg\n"
      "(m/s, degrees; latitude_deg when the log has positions) and the summary to stderr; a log\n"
      "refused at a line prints no sample.  An NMEA log's summary names its clock's sentence and\n"
      "the sentences whose times disagree with it.\n"
      "docs/tracks.md states every rule.");
  auto set = std::make_shared<TrackSettings>();
  cmd->add_option("FILE", set->file, "the log or the case file")->required()->check(path_name());
  cmd->add_flag("--csv", set->csv, "the samples as CSV on stdout (the summary on stderr)");
  cmd->add_option("--format", set->format,
                  "a log's format when its name does not tell: " + tracks::format_choices(false))
      ->type_name("FORMAT");
  cmd->add_option("--hold-course-below-speed", set->hold, "m/s: below it the course is held (default 0.2; 0: as given)")
      ->type_name("V")
      ->check(finite_number());
  cmd->add_option("--max-gap-s", set->max_gap, "s: a longer interval is a gap (default 60)")
      ->type_name("S")
      ->check(finite_number());
  cmd->add_option("--gaps", set->gaps, "a gap is refused (default), held straight, or linear")->type_name("RULE");
  cmd->add_option("--time-source", set->time_source,
                  "NMEA: the sentence whose times are the clock: RMC, GGA, GNS, GLL or ZDA (default: the first of "
                  "these the log has)")
      ->type_name("SENTENCE");
  cmd->add_option("--vtg-epoch", set->vtg_epoch,
                  "NMEA: a VTG between two epochs' times is the epoch's before it (previous, default, as gpsd) "
                  "or after it (next: a receiver that sends VTG first)")
      ->type_name("WHICH");
  return [set] { return track(*set); };
}

}  // namespace gyro::cli
