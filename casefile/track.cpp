// Recorded tracks: CSV with a header naming its columns (t_s, speed, course_deg or t_s, v_north,
// v_east), streamed line by line through an InputFile (a file is never held whole), every cell a
// whole decimal number, the times increasing by at least the time line's resolution.  A new
// track format is a reader beside this one, producing the same samples.
#include "gyrobench/casefile/case_file.hpp"

#include "reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>

namespace gyro {

namespace fs = std::filesystem;
using namespace case_file_detail;

namespace {

// Samples closer than this are refused: 1 µs (a GPS log is sampled at 1 to 20 Hz), or the
// timeline's resolution 1e-12 |t| where that is coarser (a piece shorter is below any step
// control, timeline.hpp): a 90° turn in 1e-15 s would otherwise be lost by every solver alike.
double kTrackResolution(double t) { return std::max(1e-6, 1e-12 * std::abs(t)); }

// A track given as velocity components, as speed and course per sample, by two rules:
//  - at rest (v_north = v_east = 0) the course is meaningless: a sample at rest takes the course of
//    the last moving sample before it (before the first moving one, the first moving one's), so
//    a stop invents no turn;
//  - the components are linear between samples, so a direction change over 90° between two
//    samples (a reversal, say) passes close to rest: two samples are inserted at the instant of
//    least speed t* ± Δ/2 (Δ a thousandth of the interval), with the interpolated velocities' own
//    speed and course.  The speed then falls to its least and rises again, and the turn is taken
//    at that least speed, not at the ends' speed.
std::vector<TrackSample> from_components(const std::vector<TrackSample>& in,
                                         const std::vector<std::array<double, 2>>& v) {
  std::size_t first_moving = 0;
  while (first_moving < in.size() && in[first_moving].speed == 0) ++first_moving;
  std::vector<TrackSample> out;
  out.reserve(in.size());
  double held = first_moving < in.size() ? in[first_moving].course : 0.0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (i > 0 && in[i - 1].speed > 0 && in[i].speed > 0 && v[i - 1][0] * v[i][0] + v[i - 1][1] * v[i][1] < 0) {
      const double dn = v[i][0] - v[i - 1][0], de = v[i][1] - v[i - 1][1];
      // The least speed's place in (0, 1), kept a whole Δ inside so the samples stay in order.
      const double s = std::clamp(-(v[i - 1][0] * dn + v[i - 1][1] * de) / (dn * dn + de * de), 1e-3, 1 - 1e-3);
      const double T = in[i].t - in[i - 1].t, half = T * 5e-4;
      if (half >= kTrackResolution(in[i].t))
        for (const double ds : {-half / T, half / T}) {
          const double n = v[i - 1][0] + (s + ds) * dn, e = v[i - 1][1] + (s + ds) * de;
          const double sp = std::hypot(n, e);
          out.push_back({in[i - 1].t + (s + ds) * T, sp, sp > 0 ? std::atan2(e, n) : out.back().course});
        }
    }
    TrackSample x = in[i];
    if (x.speed > 0)
      held = x.course;
    else
      x.course = held;
    out.push_back(x);
  }
  return out;
}

// A track read line by line from `in` (a file is streamed, never held whole).
std::vector<TrackSample> parse_track(std::istream& in, const std::string& name) {
  std::vector<TrackSample> out;
  std::vector<std::array<double, 2>> components;  // v_north, v_east of a component track
  std::string line;
  int line_no = 0, kind = 0;  // 1: t_s, speed, course_deg; 2: t_s, v_north, v_east
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::string cell;
    std::istringstream ls(l);
    while (std::getline(ls, cell, ',')) {
      const auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
      f.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
    }
    return f;
  };
  while (std::getline(in, line)) {
    ++line_no;
    // A UTF-8 byte-order mark (spreadsheets write one) is no part of the header.
    if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const auto f = split(line);
    if (!kind) {
      if (f == std::vector<std::string>{"t_s", "speed", "course_deg"})
        kind = 1;
      else if (f == std::vector<std::string>{"t_s", "v_north", "v_east"})
        kind = 2;
      else
        throw CaseFileError(
            fmt::format("{}:{}: the header must be 't_s,speed,course_deg' or 't_s,v_north,v_east'", name, line_no));
      continue;
    }
    if (f.size() != 3) throw CaseFileError(fmt::format("{}:{}: {} fields, expected 3", name, line_no, f.size()));
    double x[3];
    for (int i = 0; i < 3; ++i) {
      // Decimal only, the whole cell (a NUL inside it is not the end of the number), in double's
      // range: the command line's rule (hex floats, "inf", and 1e-400 rounding to 0 are refused).
      const std::string& c = f[static_cast<std::size_t>(i)];
      const char* b = c.data() + (c.size() > 1 && c[0] == '+' ? 1 : 0);
      const auto [p, ec] = std::from_chars(b, c.data() + c.size(), x[i]);
      if (ec == std::errc::result_out_of_range)
        throw CaseFileError(
            fmt::format("{}:{}: field {} '{}' is outside double's range (it would round to 0 or "
                        "to infinity)",
                        name, line_no, i + 1, one_line(c.substr(0, 40))));
      if (c.empty() || ec != std::errc() || p != c.data() + c.size() || !std::isfinite(x[i]))
        throw CaseFileError(fmt::format("{}:{}: field {} '{}' is not a finite decimal number", name, line_no, i + 1,
                                        one_line(c.substr(0, 40))));
    }
    TrackSample s;
    s.t = x[0];
    if (kind == 1) {
      if (x[1] < 0)
        throw CaseFileError(
            fmt::format("{}:{}: speed {} m/s is negative (a speed along the track is >= 0)", name, line_no, x[1]));
      s.speed = x[1];
      s.course = x[2] * kDeg;
    } else {
      s.speed = std::hypot(x[1], x[2]);
      s.course = std::atan2(x[2], x[1]);  // clockwise from north: east is +90°
    }
    if (!out.empty() && !(s.t > out.back().t))
      throw CaseFileError(fmt::format("{}:{}: time {} s is not after the previous sample's {} s{}", name, line_no, s.t,
                                      out.back().t, s.t == out.back().t ? " (a duplicate time)" : ""));
    if (!out.empty() && !std::isfinite(s.t - out.back().t))
      throw CaseFileError(
          fmt::format("{}:{}: time {:g} s is too far after the previous sample's {:g} s (the "
                      "interval is beyond double's range)",
                      name, line_no, s.t, out.back().t));
    if (!out.empty() && s.t - out.back().t < kTrackResolution(s.t))
      throw CaseFileError(fmt::format(
          "{}:{}: time {:.17g} s is {:.3g} s after the previous sample's, closer than the {:.3g} s a track resolves; "
          "merge the two samples (a step in speed is a [[manoeuvre.segment]] speed_jump)",
          name, line_no, s.t, s.t - out.back().t, kTrackResolution(s.t)));
    out.push_back(s);
    if (kind == 2) components.push_back({x[1], x[2]});
  }
  if (!kind) throw CaseFileError(name + ": no header (t_s,speed,course_deg or t_s,v_north,v_east)");
  if (out.size() < 2)
    throw CaseFileError(fmt::format("{}: {} sample(s); a track needs at least two", name, out.size()));
  if (kind == 2) return from_components(out, components);
  return out;
}

}  // namespace

std::vector<TrackSample> parse_track_csv(std::string_view text, const std::string& name) {
  std::istringstream in{std::string(text)};
  return parse_track(in, name);
}

std::vector<TrackSample> read_track_csv(const fs::path& file) {
  std::string digest;
  return read_track(file, case_file_detail::kTrackMaxBytes, digest);
}

std::vector<TrackSample> case_file_detail::read_track(const fs::path& file, std::uintmax_t max_bytes,
                                                      std::string& digest) {
  InputFile buf(file, "track", max_bytes, "[manoeuvre] track_max_mib raises it");
  std::istream in(&buf);
  in.exceptions(std::ios::badbit);  // the buffer's CaseFileError (a read error, the cap) as it is
  std::vector<TrackSample> out = parse_track(in, file.string());
  digest = buf.digest();
  return out;
}

}  // namespace gyro
