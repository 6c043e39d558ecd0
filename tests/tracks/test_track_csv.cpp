// The CSV track reader (gyrobench/tracks/track.hpp): the shipped headers, any columns through a
// map, and the rules every format shares — times from the first sample, stops, gaps, reversals —
// each refusal with its file and line.  Exact expectations: the rules move no number but the ones
// they state (a held course is the held sample's bits, a unit conversion one multiplication).
#include "gyrobench/tracks/track.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace {

using gyro::tracks::GapRule;
using gyro::tracks::Options;
using gyro::tracks::Sample;

// The samples of a CSV text under the default rules, but with gaps interpolated (the legacy
// tests' intervals are long) and the hold speed given.
std::vector<Sample> samples(const std::string& text, const std::string& name, double hold = 0.2) {
  Options o;
  o.gaps = GapRule::linear;
  o.hold_course_below_speed = hold;
  return gyro::tracks::parse_track(text, name, o).samples;
}

std::string refusal(const std::string& text, const Options& o, const std::string& name = "t.csv") {
  try {
    gyro::tracks::parse_track(text, name, o);
  } catch (const gyro::tracks::TrackError& e) {
    return e.what();
  }
  return "";
}

const Options linear = [] {
  Options o;
  o.gaps = GapRule::linear;
  return o;
}();

// `linear` with a column map: time, speed and course in the named columns, degrees and m/s.
Options mapped(const std::string& time, const std::string& speed, const std::string& course) {
  Options o = linear;
  gyro::tracks::CsvColumns c;
  c.time = time;
  c.speed = speed;
  c.course = course;
  o.columns = c;
  return o;
}

}  // namespace

// Tracks that cannot be interpolated: each refused with its line.
TEST(TrackCsv, BadTracksAreRefused) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"t_s,speed,course_deg\n0,5,0\n10,5,0\n10,6,0\n",
       "t.csv:4: time 10 s is not after the previous sample's 10 s (a duplicate time)"},
      {"t_s,speed,course_deg\n0,5,0\n10,5,0\n5,6,0\n", "t.csv:4: time 5 s is not after the previous sample's 10 s"},
      {"t_s,speed,course_deg\n0,5,0\n10,nan,0\n", "t.csv:3: field 2 'nan' is not a finite decimal number"},
      {"t_s,speed,course_deg\n0,5,0\n10,-3,0\n", "t.csv:3: speed -3 m/s is negative"},
      {"t_s,speed,course_deg\n0,5,0\n", "t.csv: 1 sample(s); a track needs at least two"},
      {"time,speed,course\n0,5,0\n", "t.csv:1: the header must be 't_s,speed,course_deg' or 't_s,v_north,v_east'"},
      {"t_s,speed,course_deg\n0,5\n", "t.csv:2: 2 fields, expected 3"},
      {"", "t.csv: no header"},
      // Why each is here: a hex float and a cell cut by a NUL were read as numbers (strtod), a
      // number below double's range as 0, samples 1 ulp apart reached the propagator as a piece
      // no solver resolves, and a span beyond double's range as an unbounded segment.
      {"t_s,speed,course_deg\n0,5,0\n0x10,6,0\n", "t.csv:3: field 1 '0x10' is not a finite decimal number"},
      {std::string("t_s,speed,course_deg\n0,5,0\n10,5\0"
                   "9,0\n",
                   36),
       "t.csv:3: field 2 '5\\x009'"},
      {"t_s,speed,course_deg\n0,5,0\n10,1e-400,0\n", "t.csv:3: field 2 '1e-400' is outside double's range"},
      {"t_s,speed,course_deg\n0,5,0\n100,5,0\n100.00000000000001,5,0\n", "closer than the 1e-06 s a track resolves"},
      {"t_s,speed,course_deg\n-1e308,5,0\n1e308,5,0\n", "t.csv:3: time 1e+308 s is too far after"},
  };
  for (const auto& [text, want] : bad) {
    std::string got;
    try {
      gyro::tracks::parse_track(text, "t.csv", linear);
    } catch (const gyro::tracks::TrackError& e) {
      got = e.what();
    }
    EXPECT_NE(got.find(want), std::string::npos) << "want '" << want << "', got '" << got << "'";
  }
}

// Component tracks: a sample at rest keeps the course of the moving sample before it (so a stop
// is no turn), and a reversal passes through its least speed (two samples inserted at 5 s +- 5 ms
// of the 0-10 s interval, speed 0.008 m/s, courses 0 and 180 deg) instead of a turn at 8 m/s.
TEST(TrackCsv, ComponentTracksStopAndReverseWithoutInventedTurns) {
  const auto stop = samples("t_s,v_north,v_east\n0,0,5\n10,0,0\n20,0,5\n", "t.csv");
  ASSERT_EQ(stop.size(), 3u);
  EXPECT_EQ(stop[1].speed, 0);
  EXPECT_EQ(stop[1].course, stop[0].course);  // was atan2(0, 0) = 0: north, two 90-degree turns
  const auto leading = samples("t_s,v_north,v_east\n0,0,0\n10,0,5\n", "t.csv");
  EXPECT_EQ(leading[0].course, leading[1].course);  // before any motion: the first moving course
  const auto rev = samples("t_s,v_north,v_east\n0,8,0\n10,-8,0\n", "t.csv", 0.0);  // no hold: the turn itself
  ASSERT_EQ(rev.size(), 4u);
  EXPECT_NEAR(rev[1].t, 4.995, 1e-12);
  EXPECT_NEAR(rev[2].t, 5.005, 1e-12);
  EXPECT_NEAR(rev[1].speed, 0.008, 1e-12);  // |8 - 16 (0.4995)| = 0.008
  EXPECT_NEAR(rev[2].speed, 0.008, 1e-12);
  EXPECT_EQ(rev[1].course, 0);
  EXPECT_NEAR(std::abs(rev[2].course), std::numbers::pi, 1e-15);
}

// A spreadsheet's UTF-8 byte-order mark before the header is no part of it.
TEST(TrackCsv, TrackHeaderAfterAByteOrderMark) {
  const auto t = samples("\xEF\xBB\xBFt_s,speed,course_deg\n0,5,0\n10,5,0\n", "t.csv");
  EXPECT_EQ(t.size(), 2u);
}

// The reversal under the default hold speed: the inserted samples are below 0.2 m/s, so they keep
// the course before the reversal, and the turn is taken between the second of them and the next
// sample.
TEST(TrackCsv, ReversalUnderTheHoldSpeedKeepsTheCourseUntilMoving) {
  const auto rev = samples("t_s,v_north,v_east\n0,8,0\n10,-8,0\n", "t.csv");
  ASSERT_EQ(rev.size(), 4u);
  EXPECT_EQ(rev[2].course, 0);
  EXPECT_NEAR(std::abs(rev[3].course), std::numbers::pi, 1e-15);
}

// Stops are normal input: a speed falling linearly to 0.000000 (six decimals), an hour at rest,
// then moving again.  Below the hold speed the course is the last course above it, so a drifting
// GPS's random courses invent no turns; with the hold at 0 the courses are kept as given.
TEST(TrackCsv, AStopHoldsTheCourseAndIsCounted) {
  const std::string text =
      "t_s,speed,course_deg\n0,5.000000,90\n10,0.150000,170\n20,0.000000,250\n3620,0.000000,10\n"
      "3630,0.100000,300\n3640,4.000000,100\n";
  Options o;
  o.max_gap_s = 3600;  // the hour at rest is one interval of 3600 s
  const auto t = gyro::tracks::parse_track(text, "stop.csv", o);
  ASSERT_EQ(t.samples.size(), 6u);
  for (std::size_t i = 1; i <= 4; ++i) EXPECT_EQ(t.samples[i].course, 90 * (std::numbers::pi / 180)) << i;
  EXPECT_EQ(t.samples[5].course, 100 * (std::numbers::pi / 180));
  EXPECT_EQ(t.summary.stops, 1u);
  EXPECT_EQ(t.summary.stopped_s, 3630.0);  // from the first sample below 0.2 m/s (10 s) to the next above (3640 s)
  o.hold_course_below_speed = 0;
  const auto given = gyro::tracks::parse_track(text, "stop.csv", o);
  EXPECT_EQ(given.samples[2].course, 250 * (std::numbers::pi / 180));
  EXPECT_EQ(given.summary.stops, 1u);  // at rest: 20 s to 3630 s
  EXPECT_EQ(given.summary.stopped_s, 3610.0);
}

// Gaps: refused by default naming both times and the keys that allow it; held straight (a sample
// at the last velocity a second before the next) or interpolated when the file says so.
TEST(TrackCsv, GapsAreRefusedHeldOrInterpolated) {
  const std::string text = "t_s,speed,course_deg\n0,5,0\n10,5,0\n130,6,90\n140,6,90\n";
  EXPECT_EQ(refusal(text, Options{}),
            "t.csv:4: a gap in the log: no sample from 10 s to 130 s (120 s, longer than 60 s, the limit); "
            "[manoeuvre] max_gap_s raises the limit, gaps = \"straight\" holds the velocity through it, gaps = "
            "\"linear\" interpolates across it");
  Options straight;
  straight.gaps = GapRule::straight;
  const auto s = gyro::tracks::parse_track(text, "t.csv", straight);
  ASSERT_EQ(s.samples.size(), 5u);
  EXPECT_EQ(s.samples[2].t, 129);
  EXPECT_EQ(s.samples[2].speed, 5);
  EXPECT_EQ(s.samples[2].course, 0);
  EXPECT_EQ(s.summary.gaps, 1u);
  EXPECT_EQ(s.summary.inserted, 1u);
  EXPECT_EQ(gyro::tracks::parse_track(text, "t.csv", linear).samples.size(), 4u);
  Options wide;
  wide.max_gap_s = 120;  // exactly the interval: not longer, not a gap
  EXPECT_EQ(refusal(text, wide), "");
}

// Any CSV: named columns in any order, knots, ISO 8601 times with fractions and an offset, a
// semicolon and quoted cells; times count from the first sample, whose clock time is kept.
TEST(TrackCsv, AColumnMapReadsAnExport) {
  Options o;
  gyro::tracks::CsvColumns c;
  c.time = "timestamp";
  c.speed = "sog_kn";
  c.course = "cog";
  c.latitude = "lat";
  c.speed_unit = gyro::tracks::SpeedUnit::knots;
  c.delimiter = ';';
  o.columns = c;
  const std::string text =
      "cog;\"note; free text\";sog_kn;timestamp;lat\n"
      "10;\"a \"\"quoted\"\" cell\";6;2026-12-18T01:46:46.25+01:00;60.5\n"
      "20;;7;2026-12-18T00:46:56.25Z;60.5001\n";
  const auto t = gyro::tracks::parse_track(text, "export.csv", o);
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.samples[0].t, 0);
  EXPECT_EQ(t.samples[1].t, 10);
  EXPECT_EQ(t.samples[0].speed, 6 * (1852.0 / 3600.0));
  EXPECT_EQ(t.samples[1].course, 20 * (std::numbers::pi / 180));
  EXPECT_EQ(t.samples[0].latitude, 60.5 * (std::numbers::pi / 180));
  EXPECT_EQ(t.summary.clock_start, "2026-12-18T00:46:46.25Z");
  c.speed = "speed";
  o.columns = c;
  EXPECT_EQ(refusal(text, o, "export.csv"),
            "export.csv:1: no column 'speed' ([track] speed); the header has 'cog', 'note; free text', 'sog_kn', "
            "'timestamp', 'lat'");
}

// RFC 4180 in full: a quoted cell may hold a line break (a spreadsheet's note typed over two
// lines), and the record goes on on the next line; an error after it names the record's first
// line.  An empty course is a receiver's "no course" at rest: held, counted, as NMEA's empty COG.
TEST(TrackCsv, AQuotedLineBreakAndAnEmptyCourse) {
  const Options o = mapped("t", "sog", "cog");
  const std::string text = "t,note,sog,cog\n0,\"moored,\nwaiting\",0.01,\n1,,2,90\n2,\"two\nlines\",2,91\n";
  const auto t = gyro::tracks::parse_track(text, "export.csv", o);
  ASSERT_EQ(t.samples.size(), 3u);
  EXPECT_EQ(t.samples[0].course, 90 * (std::numbers::pi / 180));  // held back to the first course
  EXPECT_EQ(t.samples[2].t, 2);
  EXPECT_EQ(t.summary.course_not_given, 1u);
  EXPECT_EQ(refusal(text + "3,\"open,2,92\n", o, "export.csv"),
            "export.csv:7: a quoted cell is not closed before the end of the file");
  EXPECT_EQ(refusal("t,note,sog,cog\n0,\"a\nb\",x,1\n", o, "export.csv"),
            "export.csv:2: field 3 'x' is not a finite decimal number");
}

// The shipped CSV's times count from its first sample too: a log starting at 100 s starts at 0.
TEST(TrackCsv, TimesCountFromTheFirstSample) {
  const auto s = samples("t_s,speed,course_deg\n100,5,0\n110,5,10\n", "t.csv");
  EXPECT_EQ(s[0].t, 0);
  EXPECT_EQ(s[1].t, 10);
}

// A track's digest is of its bytes, however they were read: a file of 2.3 MiB read in blocks of
// 1 MiB (a word of the digest split across blocks) has the digest of its text read whole, and one
// changed byte changes it.
TEST(TrackCsv, TheDigestIsOfTheBytesHoweverRead) {
  std::string text = "t_s,speed,course_deg\n";
  for (int i = 0; i < 120000; ++i) text += std::to_string(i) + ",5.0000001,12.0000001\n";
  const auto dir = std::filesystem::temp_directory_path() / ("gyro-digest-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "t.csv") << text; }
  Options o;
  const auto file = gyro::tracks::read_track(dir / "t.csv", o);
  const auto memory = gyro::tracks::parse_track(text, "t.csv", o);
  EXPECT_GT(text.size(), std::size_t{2} << 20);
  EXPECT_EQ(file.summary.digest, memory.summary.digest);
  EXPECT_EQ(file.summary.digest.rfind("fnv1a64w:", 0), 0u);
  text[text.find("5.0000001", text.size() / 2) + 8] = '2';  // one speed's last digit
  EXPECT_NE(gyro::tracks::parse_track(text, "t.csv", o).summary.digest, memory.summary.digest);
  std::filesystem::remove_all(dir);
}

// A leap second (2016-12-31T23:59:60Z, the last one UTC had) is the second after 23:59:59, and
// the times after it run on: four rows a second apart are t = 0, 1, 2, 3 (Unix time has no leap
// second, so 23:59:60 and 00:00:00 would be one time, refused as a duplicate).  RFC 3339's
// lower-case t and z and ISO 8601's hours-only offset are times.
TEST(TrackCsv, ALeapSecondIsASecond) {
  const Options o = mapped("time", "sog", "cog");
  const auto t = gyro::tracks::parse_track(
      "time,sog,cog\n2016-12-31T23:59:59Z,5,10\n2016-12-31T23:59:60Z,5,10\n2017-01-01t00:00:00z,5,10\n"
      "2017-01-01T01:00:01+01,5,10\n",
      "leap.csv", o);
  ASSERT_EQ(t.samples.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(t.samples[i].t, static_cast<double>(i));
  EXPECT_EQ(refusal("time,sog,cog\n2027-02-29T00:00:00Z,5,10\n2027-02-29T00:00:01Z,5,10\n", o, "leap.csv"),
            "leap.csv:2: field 1 '2027-02-29T00:00:00Z' is not an ISO 8601 time (no such date or time)");
}
