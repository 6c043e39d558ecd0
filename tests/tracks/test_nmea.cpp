// The NMEA 0183 reader (tracks/nmea.cpp): what it takes from each sentence, every reason a
// sentence is dropped (each counted once here), the clock across midnight, and every refusal
// with its line.  The sentences are built here with their checksums (the XOR of the bytes
// between '$' and '*'), so a test changes one thing at a time.
#include "nmea_text.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

using gyro::tracks::Options;

using nmea_text::kDeg;
using nmea_text::kKnot;
using nmea_text::nmea;
using nmea_text::read;
using nmea_text::rmc;

std::string refusal(const std::string& text) {
  try {
    read(text);
  } catch (const gyro::tracks::TrackError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// RMC's speed in knots and course true, from any talker, times with and without fractions; a VTG
// in an RMC's epoch does not replace the RMC's own fix (one sample per epoch); in a log whose
// clock is GGA the VTG is the velocity, in km/h when it has no knots; t counts from the first
// sample and the clock time of t = 0 is kept.
TEST(Nmea, VelocitiesFromRmcAndVtgOneSamplePerEpoch) {
  const std::string log = rmc("004646", 10, "45.5", "181226", "GN") + rmc("004647.25", 10, "46", "181226", "GL") +
                          nmea("IIVTG,47.0,T,,M,12.0,N,22.2,K,A") + rmc("004648.5", 10, "47", "181226", "GA") +
                          rmc("004649", 10, "48", "181226", "II");
  const auto t = read(log);
  ASSERT_EQ(t.samples.size(), 4u);
  EXPECT_EQ(t.samples[0].t, 0);
  EXPECT_EQ(t.samples[1].t, 1.25);
  EXPECT_EQ(t.samples[1].speed, 10.0 * kKnot);  // the RMC's, not the VTG's after it
  EXPECT_EQ(t.samples[1].course, 46.0 * kDeg);
  EXPECT_EQ(t.samples[0].course, 45.5 * kDeg);
  EXPECT_EQ(t.samples[3].t, 3);
  EXPECT_NEAR(t.samples[0].latitude, 60 * kDeg, 1e-15);
  EXPECT_EQ(t.summary.clock_start, "2026-12-18T00:46:46Z");
  EXPECT_EQ(t.summary.time_source, "RMC");
  EXPECT_TRUE(t.summary.dropped.empty());
  const auto g = read(nmea("GPGGA,004646,6000.0,N,00500.0,E,1,08,,,M,,M,,") + nmea("INVTG,48.0,T,,M,,N,36.0,K,A") +
                      nmea("GPGGA,004647,6000.0,N,00500.0,E,1,08,,,M,,M,,") + nmea("INVTG,49.0,T,,M,,N,36.0,K,A"));
  ASSERT_EQ(g.samples.size(), 2u);
  EXPECT_EQ(g.summary.time_source, "GGA");
  EXPECT_EQ(g.samples[0].speed, 36.0 * (1000.0 / 3600.0));  // no knots: km/h
  EXPECT_EQ(g.samples[1].course, 49.0 * kDeg);
}

// A receiver whose epoch opens with VTG (VTG, then the RMC and GGA of the same fix): each sample
// has its own fix's velocity.  Timed by the sentence before it, each VTG would give the previous
// epoch the next one's velocity; the speeds differ from epoch to epoch so that would show.
TEST(Nmea, EachVelocityIsTimedByItsOwnEpoch) {
  std::string log;
  for (int s = 0; s < 5; ++s) {
    const double kn = 10 + s;
    log += nmea(fmt::format("GNVTG,{},T,,M,{},N,,K,A", 40 + s, kn)) +
           rmc(fmt::format("1200{:02d}", s), kn, fmt::format("{}", 40 + s)) +
           nmea(fmt::format("GPGGA,1200{:02d},6000.0,N,00500.0,E,1,08,,,M,,M,,", s));
  }
  const auto t = read(log);
  ASSERT_EQ(t.samples.size(), 5u);
  for (int s = 0; s < 5; ++s) {
    EXPECT_EQ(t.samples[s].t, s);
    EXPECT_EQ(t.samples[s].speed, (10 + s) * kKnot) << "epoch " << s;
    EXPECT_EQ(t.samples[s].course, (40 + s) * kDeg) << "epoch " << s;
  }
  EXPECT_TRUE(t.summary.clock_disagreements.empty());
}

// Every reason a sentence is dropped, one sentence each between two good RMCs, and the unknown
// sentences skipped by type.  Why each: a receiver without a fix says so in three ways (status V,
// mode N, GGA quality 0); a simulator, dead reckoning or a position typed in is no measurement;
// a heading sensor leaves fields empty; a wire corrupts bytes (and a date that does not exist is
// one); a log cut at its start begins with a VTG before any time.
TEST(Nmea, EveryDroppedSentenceIsCountedByItsReason) {
  const std::string log = nmea("GPVTG,10.0,T,,M,5.0,N,,K,A") +                           // before the first time
                          rmc("120000", 10, "10") +                                      // good
                          rmc("120001", 10, "10", "181226", "GP", "V") +                 // no fix: status V
                          nmea("GPGGA,120001,6000.0,N,00500.0,E,0,00,,,M,,M,,") +        // no fix: quality 0
                          nmea("GPGLL,6000.0,N,00500.0,E,120001,V,N") +                  // no fix: status V
                          nmea("GPGLL,6000.0,N,00500.0,E,120001,N,V") +                  // no fix: Magellan's N
                          nmea("GPVTG,10.0,T,,M,5.0,N,,K,N") +                           // no fix: mode N
                          "$IIHDT,,T*0C\n" +                                             // empty field
                          nmea("GPRMC,120001,A,6000.0,N,00500.0,E,,10,181226,,,A") +     // empty SOG
                          nmea("GPRMC,120001,A,6000.0,N,00500.0,E,abc,10,181226,,,A") +  // malformed SOG
                          rmc("120001", 10, "10", "310226") +                            // 31 February
                          nmea("GPZDA,120001,1e123,12,2026,00,00") +                     // a day past long's range
                          nmea("GPRMC,120001,A,6000.0,N,00500.0,E,10,10,181226,,,S") +   // mode S: a simulator
                          nmea("GPVTG,10.0,T,,M,5.0,N,,K,E") +                           // mode E: dead reckoning
                          nmea("GPGGA,120001,6000.0,N,00500.0,E,7,00,,,M,,M,,") +        // quality 7: manual
                          "$GPRMC,120001,A,6000.0,N,00500.0,E,10,10,181226,,,A*00\n" +   // bad checksum
                          "$GPRMC,120001,A,6000.0,N,00500.0,E,10,10,181226,,,A\n" +      // no checksum
                          nmea("GPGSV,1,1,01,05,45,120,40") + nmea("PGRME,1.0,M,2.0,M,3.0,M") + rmc("120002", 10, "10");
  const auto t = read(log);
  EXPECT_EQ(t.samples.size(), 2u);
  const auto& d = t.summary.dropped;
  EXPECT_EQ(d.at("before the first time"), 1u);
  EXPECT_EQ(d.at("no fix (status V or mode N)"), 5u);
  EXPECT_EQ(d.at("empty field"), 2u);
  EXPECT_EQ(d.at("malformed field"), 3u);
  EXPECT_EQ(d.at("not measured (mode E, M or S)"), 3u);
  EXPECT_EQ(d.at("bad checksum"), 1u);
  EXPECT_EQ(d.at("no checksum"), 1u);
  EXPECT_EQ(d.size(), 7u);
  EXPECT_EQ(t.summary.skipped.at("GSV"), 1u);
  EXPECT_EQ(t.summary.skipped.at("PGRME"), 1u);
}

// A checksum of 00 is a checksum: an RMC whose bytes XOR to 0 is read (some parsers take *00 as
// "no checksum").  The magnetic variation, which the reader does not use, is chosen to make it so.
TEST(Nmea, ChecksumZeroIsValid) {
  std::string body;
  for (int v = 0; v < 1000 && body.empty(); ++v)
    for (const char* h : {"E", "W"}) {
      const std::string b = fmt::format("GPRMC,120001,A,6000.0,N,00500.0,E,10,10,181226,{}.{},{},A", v / 10, v % 10, h);
      unsigned x = 0;
      for (char c : b) x ^= static_cast<unsigned char>(c);
      if (x == 0 && body.empty()) body = b;
    }
  ASSERT_FALSE(body.empty());
  const auto t = read(rmc("120000", 10, "10") + "$" + body + "*00\n");
  EXPECT_EQ(t.samples.size(), 2u);
  EXPECT_TRUE(t.summary.dropped.empty());
}

// Framing the field's receivers use, every checksum right: lines ended CR CR LF (Telit PLS83-W
// in gpsd's test/daemon suite), a doubled '$' (ST Teseo LIV4F), and for contrast a CR inside the
// checksum's digits, which is no checksum.
TEST(Nmea, CrCrLfAndDoubledDollarAreRead) {
  std::string crcrlf = rmc("120000", 10, "10") + rmc("120001", 10, "11");
  for (std::size_t i = crcrlf.find('\n'); i != std::string::npos; i = crcrlf.find('\n', i + 3))
    crcrlf.insert(i, "\r\r");
  const auto a = read(crcrlf);
  EXPECT_EQ(a.samples.size(), 2u);
  EXPECT_TRUE(a.summary.dropped.empty());
  const auto b = read("$" + rmc("120000", 10, "10") + "$$" + rmc("120001", 10, "11"));
  ASSERT_EQ(b.samples.size(), 2u);
  EXPECT_EQ(b.samples[1].course, 11 * kDeg);
  EXPECT_TRUE(b.summary.dropped.empty());
  std::string split = rmc("120001", 10, "11");
  split.insert(split.size() - 2, "\r");  // "*4\r5": the checksum's second digit after a CR
  const auto c = read(rmc("120000", 10, "10") + split + rmc("120002", 10, "12"));
  EXPECT_EQ(c.samples.size(), 2u);
  EXPECT_EQ(c.summary.dropped.at("no checksum"), 1u);
}

// Midnight: the date from RMC or ZDA where present; a time-only GGA or GLL after 23:59:59 is the
// next day; without any date the clock still rolls over.  A time-only sentence at 23:59:59 read
// after a date sentence of the new day must not jump a day ahead (23:59:59 of the new day, a
// known failure of parsers that join the last date with the time): it is before the previous
// time, and refused naming its line.
TEST(Nmea, MidnightRollsOverWithAndWithoutDates) {
  const std::string with_dates = rmc("235958", 10, "10", "181226") + rmc("235959", 10, "10", "181226") +
                                 nmea("GPGGA,000000,6000.0,N,00500.0,E,1,08,,,M,,M,,") +
                                 nmea("GPVTG,10.0,T,,M,10.0,N,,K,A") + nmea("GPGLL,6000.0,N,00500.0,E,000001,A,A") +
                                 rmc("000002", 10, "10", "191226");
  const auto a = read(with_dates);
  ASSERT_EQ(a.samples.size(), 3u);  // the clock is RMC's: the VTG is its 23:59:59 epoch's
  EXPECT_EQ(a.samples[2].t, 4);
  // The RMCs of 00:00:00 and 00:00:01 are missing: the GGA's and the GLL's times, one sentence
  // each between two RMC times, may be a lost RMC's epoch or a skewed clock; they are counted.
  EXPECT_EQ(a.summary.clock_disagreements.at("GGA").sentences, 1u);
  EXPECT_EQ(a.summary.clock_disagreements.at("GLL").largest_s, 1);
  EXPECT_EQ(a.summary.clock_start, "2026-12-18T23:59:58Z");
  const std::string no_dates =
      nmea("GPGGA,235959,6000.0,N,00500.0,E,1,08,,,M,,M,,") + nmea("GPVTG,10.0,T,,M,10.0,N,,K,A") +
      nmea("GPGGA,000001,6000.0,N,00500.0,E,1,08,,,M,,M,,") + nmea("GPVTG,10.0,T,,M,10.0,N,,K,A");
  const auto b = read(no_dates);
  ASSERT_EQ(b.samples.size(), 2u);
  EXPECT_EQ(b.samples[1].t, 2);
  EXPECT_EQ(b.summary.clock_start, "23:59:59.000000 (a time of day: the log has no date)");
  // A receiver that rolls its date one sentence late: 00:00:00 still dated the 18th is the 19th.
  const auto late =
      read(rmc("235959", 10, "10", "181226") + rmc("000000", 10, "10", "181226") + rmc("000001", 10, "10", "191226"));
  ASSERT_EQ(late.samples.size(), 3u);
  EXPECT_EQ(late.samples[1].t, 1);
  EXPECT_EQ(late.samples[2].t, 2);
  EXPECT_EQ(late.summary.late_dates, 1u);
}

// The refusals: a time going backwards names its line; a log with nothing usable says what it
// needed and what was dropped.
TEST(Nmea, RefusalsNameTheLine) {
  EXPECT_EQ(refusal(rmc("120010", 10, "10") + rmc("120005", 10, "10")),
            "log.nmea:2: time 2026-12-18T12:00:05Z goes back before the previous epoch's 2026-12-18T12:00:10Z "
            "(a log is in time order)");
  EXPECT_EQ(refusal("$IIHDT,,T*0C\n" + nmea("GPGSV,1,1,01,05,45,120,40")),
            "log.nmea: no usable sentence (a velocity from RMC or VTG, with a time from RMC, GGA, GNS, GLL or ZDA); "
            "dropped: 1 empty field");
  EXPECT_EQ(refusal(rmc("120000", 10, "10")), "log.nmea: 1 sample(s); a track needs at least two");
}

// At rest a receiver gives no course: an empty COG below the hold speed is read (the course held),
// a stop of several minutes is one stop, and the ship moves on on its old course.
TEST(Nmea, AStopWithoutCourseIsHeld) {
  std::string log = rmc("120000", 10, "90");
  for (int s = 1; s <= 300; ++s) log += rmc(fmt::format("12{:02d}{:02d}", s / 60, s % 60), 0, "");
  log += rmc("120501", 10, "90");
  const auto t = read(log);
  ASSERT_EQ(t.samples.size(), 302u);
  EXPECT_EQ(t.summary.stops, 1u);
  EXPECT_EQ(t.summary.stopped_s, 300);
  for (const auto& s : t.samples) EXPECT_EQ(s.course, 90 * kDeg);
}
