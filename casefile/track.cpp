// A case file's recorded voyage: [manoeuvre] track and the keys of its rules, the [track] column
// map of a CSV, read by the track readers (gyrobench/tracks/track.hpp) into the manoeuvre.
#include "reader.hpp"

#include "gyrobench/tracks/track.hpp"

#include <algorithm>

namespace gyro::case_file_detail {

namespace {

tracks::CsvColumns columns(const toml::table& t, const std::string& name) {
  const Reader r(t, name, "[track]",
                 {"time", "speed", "speed_unit", "course", "v_north", "v_east", "latitude", "longitude", "delimiter"});
  tracks::CsvColumns c;
  c.time = r.text("time").value_or("t_s");
  c.speed = r.text("speed").value_or("");
  c.course = r.text("course").value_or("");
  c.v_north = r.text("v_north").value_or("");
  c.v_east = r.text("v_east").value_or("");
  c.latitude = r.text("latitude").value_or("");
  c.longitude = r.text("longitude").value_or("");
  const bool polar = !c.speed.empty() || !c.course.empty(), cartesian = !c.v_north.empty() || !c.v_east.empty();
  r.require(polar != cartesian, polar ? "v_north" : "speed",
            "names the velocity's columns one way: speed and course, or v_north and v_east");
  r.require(!polar || (!c.speed.empty() && !c.course.empty()), c.speed.empty() ? "speed" : "course",
            "needs its pair: speed and course (degrees true) together");
  r.require(polar || (!c.v_north.empty() && !c.v_east.empty()), c.v_north.empty() ? "v_north" : "v_east",
            "needs its pair: v_north and v_east together");
  if (auto u = r.text("speed_unit")) {
    const auto unit = tracks::parse_speed_unit(*u);
    r.require(unit.has_value(), "speed_unit", "must be \"m/s\", \"kn\" or \"km/h\"");
    c.speed_unit = *unit;
  }
  if (auto d = r.text("delimiter")) {
    // The reader splits bytes: a character of several UTF-8 bytes ("§") cannot be one.
    r.require(d->empty() || static_cast<unsigned char>((*d)[0]) < 0x80, "delimiter",
              fmt::format("= \"{}\" is a character of {} bytes in UTF-8; the delimiter is one ASCII character "
                          "(\",\", \";\", \"\\t\", \"|\", ...)",
                          one_line(*d), d->size()));
    r.require(d->size() == 1 && *d != "\"" && *d != "\n" && *d != "\r", "delimiter",
              "must be one character (\",\", \";\", \"\\t\", ...), not a quote or a line end");
    c.delimiter = (*d)[0];
  }
  return c;
}

}  // namespace

TrackPart read_track_part(const toml::table& root, const Reader& man, const std::string& name, const fs::path& base,
                          bool use_log_latitude, CaseFileSpec& out) {
  const std::string file = *man.text("track");
  const fs::path tf = fs::path(file).is_absolute() ? fs::path(file) : base / file;
  tracks::Options o;
  const double cap_mib = man.number("track_max_mib", static_cast<double>(o.max_bytes >> 20));
  man.require(cap_mib >= 1 && cap_mib <= 1 << 20, "track_max_mib", "must be from 1 to 1048576 (MiB)");
  o.max_bytes = static_cast<std::uintmax_t>(cap_mib * (1 << 20));
  if (auto f = man.text("track_format")) {
    o.format = tracks::parse_format(*f);
    man.require(o.format.has_value(), "track_format", "must be " + tracks::format_choices(true));
  }
  o.hold_course_below_speed = man.number("hold_course_below_speed", o.hold_course_below_speed);
  man.require(o.hold_course_below_speed >= 0, "hold_course_below_speed", "must be >= 0 (m/s; 0 turns it off)");
  o.max_gap_s = man.number("max_gap_s", o.max_gap_s);
  man.require(o.max_gap_s > 0, "max_gap_s", "must be > 0 (s)");
  if (auto g = man.text("gaps")) {
    man.require(*g == "refuse" || *g == "straight" || *g == "linear", "gaps",
                "must be \"refuse\", \"straight\" or \"linear\"");
    o.gaps = *g == "straight" ? tracks::GapRule::straight
             : *g == "linear" ? tracks::GapRule::linear
                              : tracks::GapRule::refuse;
  }
  if (auto ts = man.text("track_time_source")) {
    o.time_source = tracks::parse_time_sentence(*ts);
    man.require(o.time_source.has_value(), "track_time_source",
                "must be \"RMC\", \"GGA\", \"GNS\", \"GLL\" or \"ZDA\"");
  }
  if (auto ve = man.text("track_vtg_epoch")) {
    man.require(*ve == "previous" || *ve == "next", "track_vtg_epoch", "must be \"previous\" or \"next\"");
    o.vtg_opens_epoch = *ve == "next";
  }
  if (const toml::table* t = table_at(root, "track", name, false)) o.columns = columns(*t, name);
  TrackPart part;
  // The samples go straight into the manoeuvre's segments: the voyage is held once.
  TrackManoeuvreBuilder m;
  tracks::Summary sum;
  try {
    sum = tracks::read_track(tf, o, [&](const tracks::Sample& s) { m.add(s.t, s.speed, s.course, s.latitude); });
  } catch (const tracks::TrackError& e) {
    throw CaseFileError(e.what());
  }
  out.inputs.push_back({tf.string(), sum.digest});
  const bool latitude = sum.has_latitude && use_log_latitude;
  if (latitude) part.start_latitude = m.first_latitude();  // before the log's first position, its first latitude
  const std::size_t samples = m.samples();
  const double span = m.last_time() - m.first_time();
  part.m = m.finish(latitude ? TrackLatitude::recorded_from_start : TrackLatitude::none);
  part.text = fmt::format("the recorded track {} ({}, {} samples over {} s{})", file, sum.format, samples, span,
                          sum.clock_start.empty() ? "" : ", t = 0 at " + sum.clock_start);
  out.track = CaseFileSpec::Track{tf, o, std::move(sum)};
  return part;
}

}  // namespace gyro::case_file_detail
