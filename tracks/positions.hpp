// Velocities from positions (GPX's points; an NMEA log with positions and no velocity): each
// interval between consecutive points is one sample at its midpoint in time, its speed the
// geodesic distance on WGS84 over the interval's duration and its course the geodesic's azimuth
// at its midpoint, both from GeographicLib (Karney 2013, "Algorithms for geodesics", J. Geodesy
// 87: accurate to 15 nm), the latitude the geodesic's midpoint's.  Private to tracks/.
#pragma once

#include "rules.hpp"

#include <GeographicLib/Geodesic.hpp>

#include <optional>

namespace gyro::tracks::detail {

// A break (GPX 1.1: "If GPS reception was lost, or the GPS receiver was turned off, start a new
// Track Segment") makes the interval across it no velocity: the samples either side are joined
// by the gap rule.  A point at the previous point's time is dropped (counted); one before it is
// refused naming its line.
class PositionIntervals {
 public:
  PositionIntervals(Rules& rules, Summary& sum) : rules_(rules), sum_(sum) {}
  void segment() {
    if (have_prev_) broken_ = true;
  }
  // A position (degrees) at a time (s on the log's clock).
  void point(double lat_deg, double lon_deg, double t, std::size_t line);
  std::size_t points() const { return points_; }
  // The first sample's time (the first interval's midpoint), once there is one.
  std::optional<double> first_sample() const { return first_; }

 private:
  struct Point {
    double lat, lon, t;
  };
  Rules& rules_;
  Summary& sum_;
  const GeographicLib::Geodesic& wgs84_ = GeographicLib::Geodesic::WGS84();
  Point prev_{};
  bool have_prev_ = false, broken_ = false;
  std::size_t points_ = 0;
  std::optional<double> first_;
};

}  // namespace gyro::tracks::detail
