// Velocities from positions (positions.hpp).
#include "positions.hpp"

#include <GeographicLib/GeodesicLine.hpp>

namespace gyro::tracks::detail {

void PositionIntervals::point(double lat_deg, double lon_deg, double t, std::size_t line) {
  ++points_;
  const Point p{lat_deg, lon_deg, t};
  if (have_prev_ && p.t == prev_.t) {
    ++sum_.dropped["point at the previous point's time"];
    return;
  }
  if (have_prev_ && p.t < prev_.t)
    rules_.fail(line, fmt::format("time {} goes back before the previous point's {} (a track is in time order)",
                                  iso_utc(p.t), iso_utc(prev_.t)));
  if (have_prev_ && !broken_) {
    const GeographicLib::GeodesicLine g = wgs84_.InverseLine(prev_.lat, prev_.lon, p.lat, p.lon);
    const double s12 = g.Distance(), dt = p.t - prev_.t;
    double mlat = 0, mlon = 0, mazi = 0;
    g.Position(0.5 * s12, mlat, mlon, mazi);
    RawSample s;
    s.t = 0.5 * (prev_.t + p.t);
    s.speed = s12 / dt;
    s.course = s12 > 0 ? mazi * kDegree : kNaN;  // no displacement: no course
    s.latitude = mlat * kDegree;
    s.longitude = mlon * kDegree;
    s.line = line;
    if (!first_) first_ = s.t;
    rules_.add(s);
  } else if (broken_) {
    ++sum_.dropped["interval across a <trkseg> break"];
    broken_ = false;
  }
  prev_ = p;
  have_prev_ = true;
}

}  // namespace gyro::tracks::detail
