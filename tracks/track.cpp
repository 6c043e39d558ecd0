// The track readers' entry points and the summary's text (track.hpp).
#include "rules.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <new>
#include <numbers>
#include <vector>

namespace gyro::tracks {

using namespace detail;

namespace {

// Every format, once: its id, the name's extensions that select it, how the messages describe
// them, and its reader.  A new format is its reader (tracks/<format>.cpp) and a row here.
using Reader = void (*)(LineSource&, const Options&, Rules&, Summary&);
struct FormatRow {
  Format format;
  const char* id;
  const char* name;                       // as the messages name it
  std::array<const char*, 3> extensions;  // lower case, unused ones null
  Reader read;
};
constexpr std::array<FormatRow, 3> kFormats = {{
    {Format::csv, "csv", "CSV", {".csv", nullptr, nullptr}, &read_csv},
    {Format::nmea0183, "nmea0183", "NMEA 0183", {".nmea", ".log", ".txt"}, &read_nmea},
    {Format::gpx, "gpx", "GPX", {".gpx", nullptr, nullptr}, &read_gpx},
}};

const FormatRow& row_of(Format f) {
  for (const FormatRow& r : kFormats)
    if (r.format == f) return r;
  return kFormats.front();
}

}  // namespace

std::optional<Format> parse_format(std::string_view text) {
  for (const FormatRow& r : kFormats)
    if (text == r.id) return r.format;
  return std::nullopt;
}

const char* format_id(Format f) { return row_of(f).id; }

std::string format_choices(bool quoted) {
  std::string out;
  for (std::size_t i = 0; i < kFormats.size(); ++i) {
    out += i == 0 ? "" : i + 1 == kFormats.size() ? " or " : ", ";
    out += quoted ? "\"" + std::string(kFormats[i].id) + "\"" : std::string(kFormats[i].id);
  }
  return out;
}

// "(.csv for CSV; .nmea, .log or .txt for NMEA 0183; .gpx for GPX)".
std::string extension_choices() {
  std::string out = "(";
  for (std::size_t i = 0; i < kFormats.size(); ++i) {
    std::vector<const char*> e;
    for (const char* x : kFormats[i].extensions)
      if (x) e.push_back(x);
    out += i == 0 ? "" : "; ";
    for (std::size_t k = 0; k < e.size(); ++k)
      out += (k == 0 ? "" : k + 1 == e.size() ? " or " : ", ") + std::string(e[k]);
    out += std::string(" for ") + kFormats[i].name;
  }
  return out + ")";
}

std::optional<Format> format_of_name(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const FormatRow& r : kFormats)
    for (const char* e : r.extensions)
      if (e && ext == e) return r.format;
  return std::nullopt;
}

std::optional<SpeedUnit> parse_speed_unit(std::string_view text) {
  if (text == "m/s") return SpeedUnit::mps;
  if (text == "kn") return SpeedUnit::knots;
  if (text == "km/h") return SpeedUnit::kmh;
  return std::nullopt;
}

namespace {

Summary read(LineSource& in, const Options& o, const SampleSink& sink) {
  const std::optional<Format> f = o.format ? o.format : format_of_name(in.name());
  if (!f)
    throw TrackError(in.name() + ": the track's format is not known from its name " + extension_choices() + ": give " +
                     o.names.format);
  if (o.columns && *f != Format::csv)
    throw TrackError(in.name() + ": a [track] column map is for a CSV track, not " + format_id(*f));
  Summary sum;
  sum.file = in.name();
  sum.format = format_id(*f);
  Rules rules(o, in.name(), sum, sink);
  row_of(*f).read(in, o, rules, sum);
  rules.finish();
  sum.lines = std::max(sum.lines, in.line_no());  // GPX counts its own (its parser takes the whole text)
  sum.digest = in.digest();
  return sum;
}

}  // namespace

Summary read_track(const std::filesystem::path& file, const Options& options, const SampleSink& sink) {
  try {
    LineSource in(file, options.max_bytes, options.names.max_bytes);
    return read(in, options, sink);
  } catch (const std::bad_alloc&) {
    // The machine's memory ran out, not the input's fault: a failure (exit 1) naming the file.
    throw FailureError("out of memory reading " + file.string());
  }
}

Track read_track(const std::filesystem::path& file, const Options& options) {
  Track t;
  t.summary = read_track(file, options, [&t](const Sample& s) { t.samples.push_back(s); });
  return t;
}

Track parse_track(std::string_view text, const std::string& name, const Options& options) {
  LineSource in(text, name);
  Track t;
  t.summary = read(in, options, [&t](const Sample& s) { t.samples.push_back(s); });
  return t;
}

std::string summary_text(const Summary& s) {
  constexpr double deg = 180 / std::numbers::pi;
  std::string o = fmt::format("track      {} ({}, {} lines)\n", s.file, s.format, s.lines);
  o += fmt::format("samples    {} over {:.1f} s ({:.2f} h){}\n", s.samples, s.span_s, s.span_s / 3600,
                   s.inserted ? fmt::format(", {} of them inserted by the rules", s.inserted) : "");
  o += fmt::format("t = 0      {}\n",
                   s.clock_start.empty() ? "at the log's first sample (no clock in the log)" : s.clock_start);
  if (!s.time_source.empty()) {
    std::string others;
    for (const auto& [k, d] : s.clock_disagreements)
      others += fmt::format("{}{} differs in {} sentence(s), by up to {:.3g} s", others.empty() ? "" : "; ", k,
                            d.sentences, d.largest_s);
    if (s.late_dates)
      others += fmt::format("{}{} date(s) rolled late at midnight", others.empty() ? "" : "; ", s.late_dates);
    o += fmt::format("clock      {} times{}\n", s.time_source, others.empty() ? "" : " (" + others + ")");
  }
  o += fmt::format("stops      {} ({:.1f} s stopped, the longest {:.1f} s)\n", s.stops, s.stopped_s, s.longest_stop_s);
  if (s.velocities_from_positions)
    o += "velocity   from positions: the log has no RMC or VTG (geodesics between its epochs' positions, as for GPX)\n";
  if (s.vtg_between_epochs)
    o += fmt::format(
        "VTG        {} of the {} samples a VTG timed lay between two epochs' times: timed by the epoch {} (a "
        "receiver may send VTG last in its epoch or first; the log cannot say which: --vtg-epoch, "
        "[manoeuvre] track_vtg_epoch)\n",
        s.vtg_between_epochs, s.vtg_velocities, s.vtg_opens_epoch ? "after" : "before");
  if (s.course_not_given)
    o += fmt::format("no course  {} sample(s) without a course (the course held)\n", s.course_not_given);
  o += fmt::format("gaps       {} (the longest interval {:.3g} s, from t = {:.1f} s)\n", s.gaps, s.longest_interval_s,
                   s.longest_interval_at_s);
  if (s.has_latitude) o += fmt::format("latitude   {:.4f} to {:.4f} deg\n", s.latitude_min * deg, s.latitude_max * deg);
  o +=
      fmt::format("turn rate  at most {:.3g} deg/s (from t = {:.1f} s)\n", s.max_turn_rate * deg, s.max_turn_rate_at_s);
  o += fmt::format("accel      at most {:.3g} m/s^2 (from t = {:.1f} s){}\n", s.max_accel, s.max_accel_at_s,
                   s.implausible ? fmt::format(": IMPLAUSIBLE, above 0.5 g = {:.3g} m/s^2", kImplausibleAccel) : "");
  auto list = [](const auto& m) {
    std::string l;
    std::size_t n = 0;
    for (const auto& [k, v] : m) l += fmt::format("{}{} {}", l.empty() ? "" : ", ", v, k), n += v;
    return n ? fmt::format("{} ({})", n, l) : std::string("0");
  };
  o += "dropped    " + list(s.dropped) + "\n";
  if (!s.skipped.empty()) o += "skipped    " + list(s.skipped) + "\n";
  return o;
}

}  // namespace gyro::tracks
