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
            "walk.gpx:6: <trkpt> has no <time>, though other points of its <trkseg> have (a velocity needs the "
            "times of the positions)");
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

// A new <trkseg> is a break (reception lost): a walk along the equator at 1 m/s, then a 31 s
// break over which the positions move 500 m, then the walk again.  Joined, the break would be
// one sample of 16.1 m/s; as a break it is no sample, counted, and the gap rule joins the
// samples either side (refused past max_gap_s).  A <trkseg> without times, a route and a waypoint
// are skipped and counted; ISO 8601's hours-only zone and RFC 3339's lower-case t and z are times.
TEST(Gpx, SegmentsAreBreaksAndUntimedTracksAreSkipped) {
  const double step = 1 / (kA * kDeg);  // degrees of longitude for 1 m on the equator
  std::string a, b;
  for (int s = 0; s < 4; ++s) a += pt(0, 10 + s * step, fmt::format("2026-12-18T12:00:0{}Z", s));
  for (int s = 0; s < 4; ++s) b += pt(0, 10 + (503 + s) * step, fmt::format("2026-12-18t12:00:{}z", 34 + s));
  const std::string text =
      "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n"
      "<wpt lat=\"0\" lon=\"10\"/><rte><rtept lat=\"0\" lon=\"10\"/></rte>\n"
      "<trk><trkseg><trkpt lat=\"1\" lon=\"1\"/><trkpt lat=\"1\" lon=\"2\"/></trkseg></trk>\n<trk><trkseg>" +
      a + "</trkseg><trkseg>" + b + "</trkseg></trk>\n</gpx>\n";
  gyro::tracks::Options o;
  const auto t = gyro::tracks::parse_track(text, "walk.gpx", o);
  ASSERT_EQ(t.samples.size(), 6u);
  for (const auto& s : t.samples) EXPECT_NEAR(s.speed, 1, 1e-9) << s.t;
  EXPECT_EQ(t.samples[3].t, 34);  // 12:00:34.5 after 12:00:00.5: no sample in the break
  EXPECT_EQ(t.summary.dropped.at("interval across a <trkseg> break"), 1u);
  EXPECT_EQ(t.summary.skipped.at("<trkseg> without times"), 1u);
  EXPECT_EQ(t.summary.skipped.at("<rte> (planned, not recorded)"), 1u);
  EXPECT_EQ(t.summary.skipped.at("<wpt> (planned, not recorded)"), 1u);
  o.max_gap_s = 30;
  EXPECT_THROW(gyro::tracks::parse_track(text, "walk.gpx", o), gyro::tracks::TrackError);
  const auto z =
      gyro::tracks::parse_track(gpx(pt(0, 10, "2026-12-18T13:00:00+01") + pt(0, 10.001, "2026-12-18T12:00:01Z") +
                                    pt(0, 10.002, "2026-12-18T12:00:02Z")),
                                "walk.gpx", gyro::tracks::Options{});
  EXPECT_EQ(z.samples[1].t, 1);
}
