// The recorded track in a study (study.hpp): what was read (the summary gyrobench track prints,
// as a table), the speed and the course against time, and the path where the log has positions.
#include "gyrobench/sweeps/study.hpp"

#include "gyrobench/tracks/track.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <sstream>

namespace gyro {

namespace {

// At most this many points a series (a figure shows no more; the samples stay in the log).
constexpr std::size_t kPlotPoints = 4000;

Table summary_table(const tracks::Summary& s) {
  Table t{"track", "the recorded track as read (gyrobench track)", {"what", "as read"}, {}};
  std::istringstream in(tracks::summary_text(s));
  std::string line;
  while (std::getline(in, line)) {
    // summary_text's lines: the key in the first 11 columns, the value after.
    if (line.size() <= 11) continue;
    std::string key = line.substr(0, 11);
    key.erase(key.find_last_not_of(' ') + 1);
    t.rows.push_back({key, line.substr(11)});
  }
  return t;
}

}  // namespace

void add_track_to_study(const CaseFileSpec& spec, StudyDocument& doc) {
  if (!spec.track) return;
  constexpr double deg = 180 / std::numbers::pi;
  std::vector<tracks::Sample> samples;
  const tracks::Summary sum =
      tracks::read_track(spec.track->file, spec.track->options, [&](const tracks::Sample& s) { samples.push_back(s); });
  doc.c.tables.push_back(summary_table(sum));
  const std::size_t every = std::max<std::size_t>(1, (samples.size() + kPlotPoints - 1) / kPlotPoints);
  Series speed{"speed over ground", {}, {}, false}, course{"course over ground", {}, {}, false};
  Series path{"the log's positions", {}, {}, false};
  const tracks::Sample& o = samples.front();
  const bool positions = !std::isnan(o.latitude) && !std::isnan(o.longitude);
  constexpr double R = 6371.0088;  // km, the mean Earth radius: a local map's scale, not a geodesic
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < samples.size(); i += every) shown.push_back(i);
  if (shown.back() + 1 != samples.size()) shown.push_back(samples.size() - 1);  // the last sample too
  for (const std::size_t i : shown) {
    const tracks::Sample& s = samples[i];
    speed.x.push_back(s.t);
    speed.y.push_back(s.speed);
    course.x.push_back(s.t);
    course.y.push_back(std::fmod(s.course * deg + 360, 360));
    if (positions && !std::isnan(s.longitude)) {
      path.x.push_back(R * std::cos(o.latitude) * std::remainder(s.longitude - o.longitude, 2 * std::numbers::pi));
      path.y.push_back(R * (s.latitude - o.latitude));
    }
  }
  doc.c.figures.push_back({"track-speed",
                           "speed over ground against time (the samples as read)",
                           "t, s",
                           "m/s",
                           false,
                           false,
                           {std::move(speed)}});
  doc.c.figures.push_back({"track-course",
                           "course over ground against time (degrees true, the samples as read)",
                           "t, s",
                           "degrees",
                           false,
                           false,
                           {std::move(course)}});
  if (positions && path.x.size() >= 2)
    doc.c.figures.push_back({"track-path",
                             "the track's path from the log's positions (east and north of the start, a local map)",
                             "east, km",
                             "north, km",
                             false,
                             false,
                             {std::move(path)}});
  doc.notes.push_back(fmt::format(
      "The track {} ({}): {} samples, read by the rules of docs/tracks.md; t = 0 at {}.  The figures show at most {} "
      "points a series.",
      spec.track->file.filename().string(), sum.format, sum.samples,
      sum.clock_start.empty() ? "the log's first sample" : sum.clock_start, kPlotPoints));
}

}  // namespace gyro
