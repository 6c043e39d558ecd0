// The NMEA reader's epochs and clock (tracks/nmea_clock.hpp) and its framing of the field's
// receivers: which sentence's times are the samples', what the summary says when the others
// disagree, the receivers whose one epoch carries times milliseconds apart or whose clock steps
// back, and the bytes a receiver puts before a sentence.  The sentences are built here with
// their checksums, each scenario one receiver's habit as gpsd's test/daemon logs show it.
#include "nmea_text.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <numbers>
#include <string>

namespace {

using gyro::tracks::Options;

using nmea_text::kDeg;
using nmea_text::kKnot;
using nmea_text::nmea;
using nmea_text::read;
using nmea_text::rmc;

std::string gga(const std::string& time) {
  return nmea(fmt::format("GPGGA,{},6000.0,N,00500.0,E,1,08,,,M,,M,,", time));
}
std::string gll(const std::string& time) { return nmea(fmt::format("GPGLL,6000.0,N,00500.0,E,{},A,A", time)); }
std::string vtg(double kn, double cog) { return nmea(fmt::format("IIVTG,{},T,,M,{},N,,K,A", cog, kn)); }
std::string hms(int s) { return fmt::format("{:02d}{:02d}{:02d}", 12 + s / 3600, s / 60 % 60, s % 60); }

}  // namespace

// A chartplotter's instruments each cycle: a VTG, a ZDA with the time of day and no date, a GLL.
// In every third cycle the GLL says one second later than the ZDA (two clocks in one log).  By
// the rule the clock is GLL's (a position's time before a time alone); the summary counts the
// ZDAs that disagree (the first ZDA was the clock until the first GLL: four of five) and by how
// much, and that each VTG lay between two epochs; the VTG opens each cycle here, so only
// vtg_opens_epoch gives each sample its own cycle's speed (10, 11, 12, 10, ... kn, in turn).
// time_source ZDA times the samples by the ZDAs.  With the GLLs removed the date-less ZDAs are
// the clock: the log is read, a time of day.
TEST(NmeaClock, TheClockIsChosenByARuleAndTheOthersAreCounted) {
  std::string both, zda_only;
  for (int s = 0; s < 30; s += 2) {
    const std::string cycle = vtg(10 + s / 2 % 3, 40) + nmea(fmt::format("IIZDA,{},,,,,", hms(s)));
    both += cycle + gll(hms(s % 6 == 0 ? s + 1 : s));
    zda_only += cycle;
  }
  const auto a = read(both);
  EXPECT_EQ(a.summary.time_source, "GLL");
  ASSERT_EQ(a.summary.clock_disagreements.count("ZDA"), 1u);
  EXPECT_EQ(a.summary.clock_disagreements.at("ZDA").sentences, 4u);  // s = 6, 12, 18, 24
  EXPECT_EQ(a.summary.clock_disagreements.at("ZDA").largest_s, 1);
  EXPECT_EQ(a.summary.vtg_between_epochs, a.summary.vtg_velocities);
  EXPECT_EQ(a.samples[0].speed, 11 * kKnot);  // the next cycle's VTG, timed by the epoch before it

  Options o;
  o.vtg_opens_epoch = true;
  const auto n = read(both, o);
  // 14: the first cycle's velocity was the ZDA clock's, dropped when the first GLL became the clock.
  ASSERT_EQ(n.samples.size(), 14u);
  for (int k = 0; k < 14; ++k) EXPECT_EQ(n.samples[k].speed, (10 + (k + 1) % 3) * kKnot) << k;
  EXPECT_EQ(n.samples[1].t, 2);  // GLL's 12:00:04 after its 12:00:02

  Options z;
  z.time_source = gyro::tracks::TimeSentence::zda;
  z.vtg_opens_epoch = true;
  const auto b = read(both, z);
  EXPECT_EQ(b.summary.time_source, "ZDA");
  ASSERT_EQ(b.samples.size(), 15u);
  EXPECT_EQ(b.samples[0].speed, 10 * kKnot);
  EXPECT_EQ(b.samples[1].t, 2);
  EXPECT_EQ(b.summary.clock_disagreements.at("GLL").sentences, 5u);

  const auto c = read(zda_only, z);
  EXPECT_EQ(c.samples.size(), 15u);
  EXPECT_EQ(c.summary.clock_start, "12:00:00.000000 (a time of day: the log has no date)");
  EXPECT_EQ(read(zda_only).summary.time_source, "ZDA");
  z.time_source = gyro::tracks::TimeSentence::rmc;
  EXPECT_THROW(read(zda_only, z), gyro::tracks::TrackError);  // no RMC: the named clock is absent
}

// One epoch stamped a few milliseconds apart (Magellan eXplorist 210: GLL 20:06:20.303, GGA
// 20:06:20.30) is one epoch, as in gpsd (10 ms); an Ashtech AC12's ZDA two seconds ahead of its
// RMC is a disagreement, counted, not a time going back; a Telit HE910 that steps its clock back
// 0.302 s at its first fix drops the epoch it stepped back from.  Before, all three were refused.
TEST(NmeaClock, MillisecondsApartAreOneEpochAndAClockStepIsNoRefusal) {
  std::string ms;
  for (int s = 0; s < 3; ++s)
    ms += nmea(fmt::format("GPGLL,6000.0,N,00500.0,E,{}.303,A,A", hms(s))) + gga(hms(s) + ".30") +
          rmc(hms(s) + ".30", 5, "10");
  const auto a = read(ms);
  EXPECT_EQ(a.samples.size(), 3u);
  EXPECT_TRUE(a.summary.clock_disagreements.empty());

  std::string ac12;
  for (int s = 0; s < 4; ++s)
    ac12 += rmc(hms(s), 5, "10") + nmea(fmt::format("GPZDA,{},18,12,2026,00,00", hms(s + 2))) + gga(hms(s + 1));
  const auto b = read(ac12);
  EXPECT_EQ(b.samples.size(), 4u);
  EXPECT_EQ(b.summary.time_source, "RMC");
  EXPECT_EQ(b.summary.clock_disagreements.at("ZDA").sentences, 4u);

  const auto c = read(rmc("105153.71", 5, "10") + rmc("105153.408", 6, "10") + rmc("105154.408", 7, "10"));
  ASSERT_EQ(c.samples.size(), 2u);
  EXPECT_EQ(c.samples[0].speed, 6 * kKnot);
  EXPECT_EQ(c.summary.dropped.at("an epoch the clock then stepped back from"), 1u);
  EXPECT_THROW(read(rmc("105153", 5, "10") + rmc("105151.9", 6, "10")), gyro::tracks::TrackError);  // 1.1 s back
}

// What a receiver puts before or around a sentence: binary frames holding a '!' or a '$' (u-blox
// ZED-F9R interleaves UBX with NMEA on one port), an NMEA 4 tag block, a '#' comment line, blank
// noise.  Each sentence is read from its last '$' before the checksum; a line with no sentence
// is counted, never taken as a sentence without a checksum.
TEST(NmeaClock, BinaryNoiseTagBlocksAndCommentsAreFramed) {
  const std::string log = "# Name: a receiver\n" + std::string("\xb5\x62\x01!AI\x92\x06$\x01", 10) +
                          rmc("120000", 5, "10") + "\\s:r003,c:1577836800*5B\\" + rmc("120001", 6, "11") +
                          std::string("\xb5\x62\x01\x07\x00", 5) + "\n" + rmc("120002", 7, "12");
  const auto t = read(log);
  ASSERT_EQ(t.samples.size(), 3u);
  EXPECT_EQ(t.samples[1].speed, 6 * kKnot);
  EXPECT_TRUE(t.summary.dropped.empty());
  EXPECT_EQ(t.summary.skipped.at("comment (#)"), 1u);
  EXPECT_EQ(t.summary.skipped.at("not a sentence"), 1u);
}

// A receiver blanks its course at rest: with the hold turned off (0) an empty COG is still read,
// the course held and the sample counted as without one (before, it was dropped as empty).
TEST(NmeaClock, AnEmptyCourseIsHeldWithTheHoldOff) {
  Options o;
  o.hold_course_below_speed = 0;
  const auto t = read(rmc("120000", 5, "30") + rmc("120001", 0.013, "") + rmc("120002", 5, "31"), o);
  ASSERT_EQ(t.samples.size(), 3u);
  EXPECT_EQ(t.samples[1].course, 30 * kDeg);
  EXPECT_EQ(t.summary.course_not_given, 1u);
  EXPECT_TRUE(t.summary.dropped.empty());
}

// An epoch whose RMC was lost (a bad checksum) still sends its GGA: that GGA's time is the next
// epoch's, so its position is not the pending sample's (which keeps its own GGA's latitude), and
// it is no disagreement (the GGA comes twice between the two RMC times).
TEST(NmeaClock, ALostClockSentenceLeavesThePositionsWhereTheyBelong) {
  const auto g = [](const std::string& time, const std::string& lat) {
    return nmea(fmt::format("GPGGA,{},{},N,00500.0,E,1,08,,,M,,M,,", time, lat));
  };
  const auto t = read(rmc("120000", 5, "10") + g("120000", "6000.0") + "$GPRMC,120001,bad*00\n" +
                      g("120001", "6030.0") + rmc("120002", 5, "10") + g("120002", "6100.0"));
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_NEAR(t.samples[0].latitude, 60.0 * kDeg, 1e-15);
  EXPECT_NEAR(t.samples[1].latitude, 61.0 * kDeg, 1e-15);
  EXPECT_TRUE(t.summary.clock_disagreements.empty());
}

// A log with positions and no velocity (GGA alone, as a Mobile Robots MR-350P sends it): read by
// its positions, as a GPX is, each interval a sample at its midpoint.  Along the equator eastwards
// 0.001° a second the geodesic is the equator: speed a·Δλ (WGS84's a), course 90°.  Fewer than
// ten epochs are held until the log is known to have no velocity; a velocity within them (an
// RMC from the fourth epoch) makes it a log of velocities.
TEST(NmeaClock, PositionsWithoutVelocityAreDifferentiated) {
  const auto gga_at = [](int s) {
    return nmea(fmt::format("GPGGA,{},0000.000,N,{:09.5f},E,1,08,,,M,,M,,", hms(s), 500 + 0.06 * s));
  };
  std::string log;
  for (int s = 0; s < 12; ++s) log += gga_at(s);
  const auto t = read(log);
  ASSERT_EQ(t.samples.size(), 11u);
  EXPECT_TRUE(t.summary.velocities_from_positions);
  const double a = 6378137.0, v = a * 0.001 * kDeg;
  for (const auto& s : t.samples) {
    EXPECT_NEAR(s.speed, v, 1e-9 * v) << s.t;
    EXPECT_NEAR(s.course, 90 * kDeg, 1e-12) << s.t;
  }
  EXPECT_EQ(t.summary.clock_start, "12:00:00.500000 (a time of day: the log has no date)");
  std::string short_log;
  for (int s = 0; s < 4; ++s) short_log += gga_at(s);
  EXPECT_EQ(read(short_log).samples.size(), 3u);
  std::string mixed;
  for (int s = 0; s < 8; ++s) mixed += gga_at(s) + (s >= 3 ? rmc(hms(s), 5, "10") : "");
  const auto m = read(mixed);
  EXPECT_FALSE(m.summary.velocities_from_positions);
  EXPECT_EQ(m.samples.size(), 5u);
  EXPECT_EQ(m.samples[0].speed, 5 * kKnot);
}
