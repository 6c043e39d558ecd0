// Tracks in CSV (RFC 4180 quoting): the shipped headers t_s,speed,course_deg (m/s, degrees) and
// t_s,v_north,v_east (m/s), or any columns a [track] map names — the time in seconds or as ISO
// 8601 timestamps, a speed in m/s, knots or km/h with the course over ground in degrees true, or
// velocity components, and a latitude in degrees.  Every cell is a whole decimal number (no hex
// floats, no "inf", nothing outside double's range); a `#` line is a comment, a spreadsheet's
// UTF-8 byte-order mark before the header no part of it.
#include "rules.hpp"

#include <algorithm>
#include <charconv>

namespace gyro::tracks::detail {

namespace {

// The fields of a record, split at `delim` outside double quotes ("a,b" is one field, "" a quote),
// each trimmed of spaces, tabs and a '\r'.  True if it ends inside quotes: RFC 4180's quoted cell
// holding a line break, whose record goes on on the next line.
bool split(std::string_view line, char delim, std::vector<std::string>& out) {
  out.clear();
  std::string cell;
  bool quoted_cell = false, in_quotes = false;
  auto finish = [&] {
    if (!quoted_cell) {
      const auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
      cell = a == std::string::npos ? std::string() : cell.substr(a, b - a + 1);
    }
    out.push_back(std::move(cell));
    cell.clear();
    quoted_cell = false;
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cell += '"', ++i;
      else if (c == '"')
        in_quotes = false;
      else
        cell += c;
    } else if (c == '"' && cell.find_first_not_of(" \t") == std::string::npos) {
      cell.clear();
      in_quotes = quoted_cell = true;
    } else if (c == delim) {
      finish();
    } else {
      cell += c;
    }
  }
  finish();
  return in_quotes;
}

// A cell as a number: the whole cell a decimal, finite, in double's range (a NUL inside it is
// not the end of the number), with the reason in the message.
double number(const Rules& rules, std::size_t line, std::size_t field, const std::string& c) {
  const char* b = c.data() + (c.size() > 1 && c[0] == '+' ? 1 : 0);
  double x = 0;
  const auto [p, ec] = std::from_chars(b, c.data() + c.size(), x);
  if (ec == std::errc::result_out_of_range)
    rules.fail(line, fmt::format("field {} '{}' is outside double's range (it would round to 0 or to infinity)",
                                 field + 1, shown(c)));
  if (c.empty() || ec != std::errc() || p != c.data() + c.size() || !std::isfinite(x))
    rules.fail(line, fmt::format("field {} '{}' is not a finite decimal number", field + 1, shown(c)));
  return x;
}

struct Layout {
  std::size_t time = 0, a = 1, b = 2, lat = SIZE_MAX, lon = SIZE_MAX;  // a, b: speed and course, or v_north and v_east
  bool components = false;
  double unit = 1;  // m/s per unit of the speed cells
  std::size_t fields = 3;
};

// The header against the column map: each named column's index, or a TrackError listing the header.
Layout layout_of(const Rules& rules, std::size_t line, const std::vector<std::string>& f, const CsvColumns& m) {
  auto index = [&](const std::string& want, const char* key) {
    const auto it = std::find(f.begin(), f.end(), want);
    if (it == f.end()) {
      std::string have;
      for (const auto& h : f) have += (have.empty() ? "'" : ", '") + shown(h) + "'";
      rules.fail(line, fmt::format("no column '{}' ([track] {}); the header has {}", shown(want), key, have));
    }
    return static_cast<std::size_t>(it - f.begin());
  };
  Layout l;
  l.fields = f.size();
  l.time = index(m.time, "time");
  l.components = m.speed.empty();
  l.a = l.components ? index(m.v_north, "v_north") : index(m.speed, "speed");
  l.b = l.components ? index(m.v_east, "v_east") : index(m.course, "course");
  if (!m.latitude.empty()) l.lat = index(m.latitude, "latitude");
  if (!m.longitude.empty()) l.lon = index(m.longitude, "longitude");
  l.unit = m.speed_unit == SpeedUnit::knots ? kKnot : m.speed_unit == SpeedUnit::kmh ? kKmh : 1.0;
  return l;
}

}  // namespace

void read_csv(LineSource& in, const Options& o, Rules& rules, Summary& sum) {
  const CsvColumns* map = o.columns ? &*o.columns : nullptr;
  const char delim = map ? map->delimiter : ',';
  std::optional<Layout> layout;
  IsoTimes iso_times;
  std::optional<bool> iso;  // the time column holds ISO 8601 timestamps (told by its first cell)
  std::vector<std::string> f;
  std::string record;  // a record over several lines (a quoted line break)
  std::string_view line;
  while (in.next(line)) {
    if (in.line_no() == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    if (in.line_no() == 1)
      if (const std::string why = first_line_problem(line, false); !why.empty()) rules.fail(1, why);
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;
    const std::size_t no = in.line_no();
    if (split(line, delim, f)) {
      record.assign(line);
      std::string_view more;
      do {
        if (!in.next(more)) rules.fail(no, "a quoted cell is not closed before the end of the file");
        record += '\n';
        record.append(more);
      } while (split(record, delim, f));
    }
    if (!layout) {
      if (map) {
        layout = layout_of(rules, no, f, *map);
      } else if (f == std::vector<std::string>{"t_s", "speed", "course_deg"}) {
        layout = Layout{};
      } else if (f == std::vector<std::string>{"t_s", "v_north", "v_east"}) {
        layout = Layout{};
        layout->components = true;
      } else {
        rules.fail(no,
                   "the header must be 't_s,speed,course_deg' or 't_s,v_north,v_east' (other columns: a [track] "
                   "table names them)");
      }
      continue;
    }
    const Layout& l = *layout;
    if (f.size() != l.fields) rules.fail(no, fmt::format("{} fields, expected {}", f.size(), l.fields));
    RawSample s;
    s.line = no;
    const std::string& tc = f[l.time];
    if (!iso) {
      iso = map && parse_iso8601(tc).has_value();
      // A date that does not exist (31 February) or a time past 23:59:60 is no number either.
      if (!*iso && map && tc.size() >= 10 && tc[4] == '-' && tc[7] == '-')
        rules.fail(no,
                   fmt::format("field {} '{}' is not an ISO 8601 time (no such date or time)", l.time + 1, shown(tc)));
      if (*iso) rules.set_clock([](double t) { return iso_utc(t); });
    }
    if (*iso) {
      const auto t = iso_times.at(tc);
      if (!t)
        rules.fail(no,
                   fmt::format("field {} '{}' is not an ISO 8601 time (the first row's is)", l.time + 1, shown(tc)));
      s.t = *t;
      if (sum.clock_start.empty()) sum.clock_start = iso_utc(s.t);
    } else {
      s.t = number(rules, no, l.time, tc);
    }
    const double a = number(rules, no, l.a, f[l.a]) * l.unit;
    // An empty course is a receiver's "no course" (at rest): held, as NMEA's empty COG.
    const bool no_course = !l.components && f[l.b].empty();
    const double b = no_course ? kNaN : number(rules, no, l.b, f[l.b]);
    if (l.components) {
      s.v_north = a;
      s.v_east = b * l.unit;
    } else {
      if (a < 0) rules.fail(no, fmt::format("speed {} m/s is negative (a speed over ground is >= 0)", a));
      s.speed = a;
      s.course = b * kDegree;
      if (no_course) ++sum.course_not_given;
    }
    if (l.lat != SIZE_MAX) {
      const double lat = number(rules, no, l.lat, f[l.lat]);
      if (!(std::abs(lat) <= 90)) rules.fail(no, fmt::format("latitude {} deg is past a pole", lat));
      s.latitude = lat * kDegree;
    }
    if (l.lon != SIZE_MAX) {
      const double lon = number(rules, no, l.lon, f[l.lon]);
      if (!(std::abs(lon) <= 180)) rules.fail(no, fmt::format("longitude {} deg is outside [-180, 180]", lon));
      s.longitude = lon * kDegree;
    }
    rules.add(s);
  }
  if (!layout)
    rules.fail(0, map ? "no header (the [track] table names its columns)"
                      : "no header (t_s,speed,course_deg or t_s,v_north,v_east)");
}

}  // namespace gyro::tracks::detail
