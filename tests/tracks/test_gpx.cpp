// The GPX reader (tracks/gpx.cpp): velocities from positions by WGS84 geodesics at each
// interval's midpoint, checked against a geodesic known in closed form (along the equator the
// geodesic is the equator while Δλ < (1 − f)π, its length a Δλ); namespaces, time zones and
// fractions; every refusal with its line.
#include "gyrobench/tracks/track.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

std::string gpx(const std::string& points, const std::string& prefix = "") {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<{0}gpx version=\"1.1\" creator=\"test\" "
      "{1}>\n<{0}trk><{0}trkseg>\n{2}</{0}trkseg></{0}trk>\n"
      "</{0}gpx>\n",
      prefix,
      prefix.empty() ? "xmlns=\"http://www.topografix.com/GPX/1/1\""
                     : "xmlns:gpx=\"http://www.topografix.com/GPX/1/1\"",
      points);
}

std::string pt(double lat, double lon, const std::string& time, const std::string& prefix = "") {
  return fmt::format("<{0}trkpt lat=\"{1}\" lon=\"{2}\"><{0}ele>3</{0}ele><{0}time>{3}</{0}time></{0}trkpt>\n", prefix,
                     lat, lon, time);
}

std::string refusal(const std::string& text) {
  try {
    gyro::tracks::parse_track(text, "walk.gpx", gyro::tracks::Options{});
  } catch (const gyro::tracks::TrackError& e) {
    return e.what();
  }
  return "";
}

constexpr double kA = 6378137.0;  // WGS84's equatorial radius, m
constexpr double kDeg = std::numbers::pi / 180;

}  // namespace

// Along the equator eastwards, 0.001° a second then 0.002° in two seconds: speed a Δλ / Δt,
// course 90°, latitude 0, each at its interval's midpoint.  GeographicLib's geodesics are
// accurate to 15 nm (Karney 2013): 1e-12 relative is far above that and far below any velocity
// a log resolves.
TEST(Gpx, VelocitiesAreGeodesicsAtTheMidpoints) {
  const auto t =
      gyro::tracks::parse_track(gpx(pt(0, 10, "2026-12-18T12:00:00Z") + pt(0, 10.001, "2026-12-18T12:00:01Z") +
                                    pt(0, 10.003, "2026-12-18T13:00:03.000+01:00")),
                                "walk.gpx", gyro::tracks::Options{});
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.samples[0].t, 0);
  EXPECT_EQ(t.samples[1].t, 1.5);  // midpoints 0.5 s and 2 s after the first point
  EXPECT_NEAR(t.samples[0].speed, kA * 0.001 * kDeg, 1e-12 * kA * 0.001 * kDeg);
  EXPECT_NEAR(t.samples[1].speed, kA * 0.002 * kDeg / 2, 1e-12 * kA * 0.001 * kDeg);
  EXPECT_NEAR(t.samples[0].course, 90 * kDeg, 1e-12);
  EXPECT_NEAR(t.samples[0].latitude, 0, 1e-15);
  EXPECT_EQ(t.summary.clock_start, "2026-12-18T12:00:00.5Z");
}

// A document written with a namespace prefix (gpx:trkpt) is the same track; a point at the
// previous one's time is dropped and counted (a phone writes such duplicates).
TEST(Gpx, PrefixesAndDuplicateTimes) {
  const std::string p = "gpx:";
  const auto t = gyro::tracks::parse_track(
      gpx(pt(0, 10, "2026-12-18T12:00:00Z", p) + pt(0, 10.001, "2026-12-18T12:00:01Z", p) +
              pt(0, 10.001, "2026-12-18T12:00:01Z", p) + pt(0, 10.002, "2026-12-18T12:00:02Z", p),
          p),
      "walk.gpx", gyro::tracks::Options{});
  EXPECT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.summary.dropped.at("point at the previous point's time"), 1u);
}

// Each refusal names the line.
TEST(Gpx, RefusalsNameTheLine) {
  const std::string a = pt(0, 10, "2026-12-18T12:00:00Z"), b = pt(0, 10.001, "2026-12-18T12:00:01Z"),
                    c = pt(0, 10.002, "2026-12-18T12:00:02Z");
  EXPECT_EQ(refusal("<gpx><trk>\n<trkseg>\n</trk></gpx>"), "walk.gpx:3: not well-formed XML: Start-end tags mismatch");
  EXPECT_EQ(refusal("<kml/>"), "walk.gpx:1: the root element is <kml>, not <gpx>");
  EXPECT_EQ(refusal(gpx(a + b + "<trkpt lat=\"0\" lon=\"10\"></trkpt>\n")),
            "walk.gpx:6: <trkpt> has no <time> (a velocity needs the times of the positions)");
  EXPECT_EQ(refusal(gpx(a + b + pt(91, 10, "2026-12-18T12:00:02Z"))),
            "walk.gpx:6: <trkpt> needs lat in [-90, 90] and lon in [-180, 180] (degrees): lat='91' lon='10'");
  EXPECT_EQ(refusal(gpx(a + b + pt(0, 10, "18/12/2026 12:00"))),
            "walk.gpx:6: <time>18/12/2026 12:00</time> is not an ISO 8601 time");
  EXPECT_EQ(refusal(gpx(b + a + c)),
            "walk.gpx:5: time 2026-12-18T12:00:00Z goes back before the previous point's 2026-12-18T12:00:01Z (a "
            "track is in time order)");
  EXPECT_EQ(refusal(gpx(a + b)),
            "walk.gpx: 2 <trkpt> with a time; a track of velocities needs at least three (two intervals)");
  EXPECT_EQ(refusal(gpx(a + b + c)), "");
}
