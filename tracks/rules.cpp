// The rules every track format shares (rules.hpp; stated in docs/tracks.md).
#include "rules.hpp"

#include <algorithm>
#include <numbers>

namespace gyro::tracks::detail {

namespace {

// Samples closer than this are refused: 1 µs (a GPS log is sampled at 1 to 20 Hz), or the
// timeline's resolution 1e-12 |t| where that is coarser (a piece shorter is below any step
// control, timeline.hpp): a 90° turn in 1e-15 s would otherwise be lost by every solver alike.
double resolution(double t) { return std::max(1e-6, 1e-12 * std::abs(t)); }

// The course change from a to b the short way round, in (−π, π].
double turn(double a, double b) {
  double d = std::remainder(b - a, 2 * std::numbers::pi);
  return d == -std::numbers::pi ? std::numbers::pi : d;
}

}  // namespace

Rules::Rules(const Options& o, std::string name, Summary& summary, const SampleSink& sink)
    : o_(o), name_(std::move(name)), sum_(summary), sink_(sink) {}

void Rules::fail(std::size_t line, const std::string& what) const {
  throw TrackError(line ? fmt::format("{}:{}: {}", name_, line, what) : fmt::format("{}: {}", name_, what));
}

std::string Rules::clock(double t) const { return clock_ ? clock_(t) : fmt::format("{} s", t); }

void Rules::add(const RawSample& raw) {
  if (!t0_) t0_ = raw.t;
  const double t = raw.t - *t0_;
  if (have_prev_) {
    const double tp = prev_raw_.t - *t0_;
    if (!(t > tp))
      fail(raw.line, fmt::format("time {} is not after the previous sample's {}{}", clock(raw.t), clock(prev_raw_.t),
                                 t == tp ? " (a duplicate time)" : ""));
    if (!std::isfinite(t))
      fail(raw.line, fmt::format("time {:g} s is too far after the previous sample's {:g} s (the interval is beyond "
                                 "double's range)",
                                 raw.t, prev_raw_.t));
    if (t - tp < resolution(t))
      fail(raw.line, fmt::format("time {:.17g} s is {:.3g} s after the previous sample's, closer than the {:.3g} s a "
                                 "track resolves; merge the two samples (a step in speed is a "
                                 "[[manoeuvre.segment]] speed_jump)",
                                 raw.t, t - tp, resolution(t)));
    if (t - tp > sum_.longest_interval_s) {
      sum_.longest_interval_s = t - tp;
      sum_.longest_interval_at_s = tp;
    }
    if (t - tp > o_.max_gap_s) {
      ++sum_.gaps;
      if (o_.gaps == GapRule::refuse)
        fail(raw.line, fmt::format("a gap in the log: no sample from {} to {} ({:g} s, longer than {:g} s, the "
                                   "limit); {} raises the limit, {} holds the velocity through it, {} "
                                   "interpolates across it",
                                   clock(prev_raw_.t), clock(raw.t), t - tp, o_.max_gap_s, o_.names.max_gap_s,
                                   o_.names.gaps_straight, o_.names.gaps_linear));
      if (o_.gaps == GapRule::straight) {
        // The velocity held until a second before the next sample (a GPS's own interval), then
        // linear to it: the gap is a straight run at the last speed.
        Sample held = last_;
        held.t = t - std::min(1.0, 0.5 * (t - tp));
        ++sum_.inserted;
        emit(held);
      }
    }
  }
  Sample s;
  s.t = t;
  s.latitude = raw.latitude;
  s.longitude = raw.longitude;
  if (std::isnan(raw.speed)) {
    s.speed = std::hypot(raw.v_north, raw.v_east);
    s.course = s.speed > 0 ? std::atan2(raw.v_east, raw.v_north) : kNaN;  // clockwise from north: east is +90°
    // Components linear between samples: a direction change over 90° (a reversal) passes close to
    // rest, so two samples go in at the instant of least speed t* ± Δ/2 (Δ a thousandth of the
    // interval) with the interpolated velocities' own speed and course, and the turn is taken at
    // that least speed, not at the ends' speed.
    const RawSample& p = prev_raw_;
    if (have_prev_ && std::isnan(p.speed) && std::hypot(p.v_north, p.v_east) > 0 && s.speed > 0 &&
        p.v_north * raw.v_north + p.v_east * raw.v_east < 0) {
      const double dn = raw.v_north - p.v_north, de = raw.v_east - p.v_east;
      // The least speed's place in (0, 1), kept a whole Δ inside so the samples stay in order.
      const double x = std::clamp(-(p.v_north * dn + p.v_east * de) / (dn * dn + de * de), 1e-3, 1 - 1e-3);
      const double tp = p.t - *t0_, T = t - tp, half = T * 5e-4;
      if (half >= resolution(t))
        for (const double dx : {-half / T, half / T}) {
          const double n = p.v_north + (x + dx) * dn, e = p.v_east + (x + dx) * de;
          const bool here = !std::isnan(raw.latitude);
          Sample in{tp + (x + dx) * T, std::hypot(n, e), kNaN, here ? raw.latitude : p.latitude,
                    here ? raw.longitude : p.longitude};
          if (in.speed > 0) in.course = std::atan2(e, n);
          ++sum_.inserted;
          emit(in);
        }
    }
  } else {
    if (!(s.speed = raw.speed, s.speed >= 0) || !std::isfinite(s.speed))
      fail(raw.line, fmt::format("speed {} m/s is not a speed (a speed over ground is finite and >= 0)", raw.speed));
    s.course = raw.course;
  }
  prev_raw_ = raw;
  have_prev_ = true;
  emit(s);
}

// The course held while stopped, the stops counted, the samples before the first course held back.
void Rules::emit(Sample s) {
  const double hold = o_.hold_course_below_speed;
  const bool slow = hold > 0 ? s.speed < hold : s.speed == 0;
  if ((hold > 0 && slow) || std::isnan(s.course))
    s.course = held_;
  else
    held_ = s.course;
  if (slow && !stopped_) {
    stopped_ = true;
    stop_from_ = s.t;
    ++sum_.stops;
  } else if (!slow && stopped_) {
    stopped_ = false;
    sum_.stopped_s += s.t - stop_from_;
    sum_.longest_stop_s = std::max(sum_.longest_stop_s, s.t - stop_from_);
  }
  last_ = s;
  if (std::isnan(s.course)) {
    pending_.push_back(s);
    return;
  }
  for (Sample& p : pending_) {
    p.course = s.course;
    deliver(p);
  }
  pending_.clear();
  deliver(s);
}

void Rules::deliver(const Sample& s) {
  if (sum_.samples > 0) {
    const double dt = s.t - prev_.t;
    const double w = std::abs(turn(prev_.course, s.course)) / dt;
    const double along = (s.speed - prev_.speed) / dt, across = 0.5 * (s.speed + prev_.speed) * w;
    const double a = std::hypot(along, across);
    if (w > sum_.max_turn_rate) sum_.max_turn_rate = w, sum_.max_turn_rate_at_s = prev_.t;
    if (a > sum_.max_accel) sum_.max_accel = a, sum_.max_accel_at_s = prev_.t;
  }
  if (!std::isnan(s.latitude)) {
    sum_.latitude_min = sum_.has_latitude ? std::min(sum_.latitude_min, s.latitude) : s.latitude;
    sum_.latitude_max = sum_.has_latitude ? std::max(sum_.latitude_max, s.latitude) : s.latitude;
    sum_.has_latitude = true;
  }
  ++sum_.samples;
  sum_.span_s = s.t;
  prev_ = s;
  if (sink_) sink_(s);
}

void Rules::finish() {
  // Never faster than the hold speed: the course is meaningless throughout, taken as north.
  for (Sample& p : pending_) {
    p.course = 0;
    deliver(p);
  }
  pending_.clear();
  if (stopped_) {
    sum_.stopped_s += last_.t - stop_from_;
    sum_.longest_stop_s = std::max(sum_.longest_stop_s, last_.t - stop_from_);
  }
  sum_.implausible = sum_.max_accel > kImplausibleAccel;
  if (sum_.samples < 2) fail(0, fmt::format("{} sample(s); a track needs at least two", sum_.samples));
}

}  // namespace gyro::tracks::detail
