// A recorded track as Roitenberg's inputs, built as its samples arrive (TrackManoeuvreBuilder)
// against the same samples held first and filled in (what a case file's reader did before it
// streamed: the latitudes before the first known one set to it, then track_manoeuvre): the same
// segments, bit for bit, on random voyages and named edge cases.
#include "gyrobench/models/manoeuvre.hpp"
#include "gyrobench/ode/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace gyro;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Samples {
  std::vector<double> t, v, c, lat;
};

// NaN latitudes: the first `leading` samples, and one in the middle (a position missing).
Samples random_voyage(std::mt19937& rng, std::size_t n, std::size_t leading) {
  std::uniform_real_distribution<double> u(0, 1);
  Samples s;
  double t = 100 * u(rng);
  for (std::size_t i = 0; i < n; ++i) {
    t += 0.2 + 2 * u(rng);
    s.t.push_back(t);
    s.v.push_back(15 * u(rng));
    s.c.push_back(7 * u(rng) - 0.5);  // beyond [0, 2π): the short way round must still be taken
    s.lat.push_back(i < leading || i == n / 2 ? kNaN : 0.9 + 0.01 * u(rng));
  }
  return s;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void expect_same(const SegmentManoeuvre& a, const SegmentManoeuvre& b) {
  ASSERT_EQ(a.segments().size(), b.segments().size());
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    const ManoeuvreSegment &x = a.segments()[i], &y = b.segments()[i];
    EXPECT_TRUE(same(x.duration, y.duration)) << "segment " << i;
    EXPECT_EQ(x.accel, y.accel) << "segment " << i;
    EXPECT_EQ(x.turn_rate, y.turn_rate) << "segment " << i;
    EXPECT_TRUE(same(x.latitude, y.latitude)) << "segment " << i << ": " << x.latitude << " " << y.latitude;
    EXPECT_EQ(a.speed_at_start(i), b.speed_at_start(i)) << i;
    EXPECT_EQ(a.course_at_start(i), b.course_at_start(i)) << i;
    EXPECT_EQ(a.segment_start(i), b.segment_start(i)) << i;
  }
}

std::shared_ptr<const SegmentManoeuvre> streamed(const Samples& s, TrackLatitude how) {
  TrackManoeuvreBuilder b;
  for (std::size_t i = 0; i < s.t.size(); ++i) b.add(s.t[i], s.v[i], s.c[i], s.lat[i]);
  EXPECT_EQ(b.samples(), s.t.size());
  EXPECT_EQ(b.first_time(), s.t.front());
  EXPECT_EQ(b.last_time(), s.t.back());
  return b.finish(how);
}

}  // namespace

TEST(TrackManoeuvre, StreamedEqualsHeldAndFilled) {
  std::mt19937 rng(20261224);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 2 + rng() % 60, leading = rng() % (n - 1);  // at least one latitude known
    const Samples s = random_voyage(rng, n, leading);
    std::size_t first = 0;  // the first known latitude (the middle NaN may follow the leading ones)
    while (first < n && std::isnan(s.lat[first])) ++first;
    if (first == n) continue;  // none known: the reader has no latitude to use
    Samples filled = s;
    for (std::size_t i = 0; i < first; ++i) filled.lat[i] = s.lat[first];
    expect_same(*streamed(s, TrackLatitude::recorded_from_start),
                *track_manoeuvre(filled.t, filled.v, filled.c, filled.lat));
    expect_same(*streamed(s, TrackLatitude::recorded), *track_manoeuvre(s.t, s.v, s.c, s.lat));
    expect_same(*streamed(s, TrackLatitude::none), *track_manoeuvre(s.t, s.v, s.c));
  }
}

// Named edge cases: two samples, the fewest a track has; one sample refused at finish; a time
// that does not increase refused where it arrives.
TEST(TrackManoeuvre, EdgeCases) {
  const Samples two{{0.0, 1.0}, {5.0, 6.0}, {0.0, 0.1}, {kNaN, 1.0}};
  expect_same(*streamed(two, TrackLatitude::recorded_from_start), *track_manoeuvre(two.t, two.v, two.c, {1.0, 1.0}));
  TrackManoeuvreBuilder one;
  one.add(0.0, 5.0, 0.0);
  EXPECT_THROW(one.finish(TrackLatitude::none), InputError);
  TrackManoeuvreBuilder back;
  back.add(1.0, 5.0, 0.0);
  EXPECT_THROW(back.add(1.0, 5.0, 0.0), InputError);
}
