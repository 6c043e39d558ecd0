#include "gyrobench/models/manoeuvre.hpp"
#include "gyrobench/ode/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gyro {

SegmentManoeuvre::SegmentManoeuvre(double t0, double v0, double psi0, std::vector<ManoeuvreSegment> segments)
    : t0_(t0), segs_(std::move(segments)) {
  if (segs_.empty()) throw InputError("a manoeuvre needs at least one segment");
  start_.reserve(segs_.size());
  v_start_.reserve(segs_.size());
  psi_start_.reserve(segs_.size());
  double t = t0, v = v0, psi = psi0;
  for (std::size_t i = 0; i < segs_.size(); ++i) {
    const auto& s = segs_[i];
    if (!(s.duration > 0)) throw InputError("manoeuvre segment durations must be > 0");
    if (!std::isfinite(s.duration) && i + 1 != segs_.size())
      throw InputError("only the last manoeuvre segment may be unbounded");
    if (!std::isfinite(s.speed_jump)) throw InputError("a manoeuvre's speed jump must be finite");
    v += s.speed_jump;
    start_.push_back(t);
    v_start_.push_back(v);
    psi_start_.push_back(psi);
    if (std::isfinite(s.duration)) {
      t += s.duration;
      const double dv = s.accel * s.duration;
      // A speed brought to 0 (a track's stop, a segment decelerating to rest) may come out as
      // -1e-17 by rounding: that is 0.  A speed the data take below 0 stays, for the caller to refuse.
      v = v + dv < 0 && -(v + dv) <= 8 * std::numeric_limits<double>::epsilon() * (std::abs(v) + std::abs(dv)) ? 0.0
                                                                                                               : v + dv;
      psi -= s.turn_rate * s.duration;  // Roitenberg (6.4): dψ/dt = −ω
    }
  }
}

SegmentManoeuvre::SegmentManoeuvre(double t0, double psi0, std::vector<ManoeuvreSegment> segments,
                                   std::vector<double> start_speeds)
    : SegmentManoeuvre(t0, start_speeds.empty() ? 0.0 : start_speeds.front(), psi0, std::move(segments)) {
  if (start_speeds.size() != segs_.size()) throw InputError("a manoeuvre needs one start speed per segment");
  for (const auto& s : segs_)
    if (s.speed_jump != 0) throw InputError("a manoeuvre with given start speeds has no speed jumps");
  v_start_ = std::move(start_speeds);
}

std::size_t SegmentManoeuvre::index(double t) const {
  // The last segment extends to +∞ and the first to −∞.
  auto it = std::upper_bound(start_.begin(), start_.end(), t);
  return it == start_.begin() ? 0 : static_cast<std::size_t>(it - start_.begin()) - 1;
}

InputSample SegmentManoeuvre::at(double t) const { return at(t, t); }

InputSample SegmentManoeuvre::at(double t, double hint) const { return at_segment(t, index(hint)); }

template <class F>
void SegmentManoeuvre::walk_sorted(const double* t, std::size_t n, F&& f) const {
  std::size_t j = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // index(t) is the last segment starting at or before t (the first for t before it).
    if (k == 0 || t[k] < t[k - 1]) j = index(t[k]);
    while (j + 1 < start_.size() && start_[j + 1] <= t[k]) ++j;
    f(k, j);
  }
}

void SegmentManoeuvre::at_sorted(const double* t, std::size_t n, InputSample* out) const {
  walk_sorted(t, n, [&](std::size_t k, std::size_t j) { out[k] = at_segment(t[k], j); });
}

void SegmentManoeuvre::speed_course_sorted(const double* t, std::size_t n, double* v, double* psi) const {
  walk_sorted(t, n, [&](std::size_t k, std::size_t j) {
    const double tau = t[k] - start_[j];
    v[k] = speed(tau, j);
    psi[k] = course(tau, j);
  });
}

InputSample SegmentManoeuvre::at_segment(double t, std::size_t i) const {
  const auto& s = segs_[i];
  const double tau = t - start_[i];
  InputSample in;
  in.v = speed(tau, i);
  in.v_dot = s.accel;
  in.omega = s.turn_rate;
  in.psi = course(tau, i);
  in.latitude = s.latitude;
  if (s.roll_amp != 0) {  // no rolling: no trigonometry (a reference evaluates this per output)
    in.roll = s.roll_amp * std::sin(s.roll_freq * t);
    in.roll_dot = s.roll_amp * s.roll_freq * std::cos(s.roll_freq * t);
  }
  return in;
}

std::vector<double> SegmentManoeuvre::boundaries() const {
  return std::vector<double>(start_.begin() + 1, start_.end());
}

std::vector<std::pair<double, double>> SegmentManoeuvre::speed_jumps() const {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < segs_.size(); ++i)
    if (segs_[i].speed_jump != 0) out.emplace_back(start_[i], segs_[i].speed_jump);
  return out;
}

void TrackManoeuvreBuilder::add(double t, double speed, double course, double latitude) {
  if (n_ == 0) {
    t0_ = t;
    psi0_ = course;
  } else {
    const double dt = t - t_;
    if (!(dt > 0)) throw InputError("track times must increase");
    // The short way round: Δψ in [−π, π).
    const double dpsi = std::remainder(course - psi_, 2 * std::numbers::pi);
    ManoeuvreSegment seg;
    seg.duration = dt;
    seg.accel = (speed - v_) / dt;
    seg.turn_rate = -dpsi / dt;  // Roitenberg (6.4): dψ/dt = −ω
    // The mean of its ends' latitudes, the one known where only one is.  Where neither is, it
    // can only be before the first known one, which it takes at finish().
    const double a = lat_, b = latitude;
    seg.latitude = std::isnan(a) ? b : std::isnan(b) ? a : 0.5 * (a + b);
    if (std::isnan(first_latitude_) && std::isnan(seg.latitude)) ++leading_unknown_;
    segs_.push_back(seg);
    speeds_.push_back(v_);
  }
  if (std::isnan(first_latitude_) && !std::isnan(latitude)) first_latitude_ = latitude;
  t_ = t;
  v_ = speed;
  psi_ = course;
  lat_ = latitude;
  ++n_;
}

std::shared_ptr<const SegmentManoeuvre> TrackManoeuvreBuilder::finish(TrackLatitude latitude) {
  if (n_ < 2) throw InputError("a track needs at least two samples of time, speed and course (and latitude, if any)");
  ManoeuvreSegment last;  // straight on at the last speed
  last.latitude = lat_;
  segs_.push_back(last);
  speeds_.push_back(v_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (latitude == TrackLatitude::none)
    for (ManoeuvreSegment& s : segs_) s.latitude = nan;
  if (latitude == TrackLatitude::recorded_from_start)
    for (std::size_t i = 0; i < leading_unknown_; ++i) segs_[i].latitude = first_latitude_;
  return std::make_shared<const SegmentManoeuvre>(t0_, psi0_, std::move(segs_), std::move(speeds_));
}

std::shared_ptr<const SegmentManoeuvre> track_manoeuvre(const std::vector<double>& t, const std::vector<double>& speed,
                                                        const std::vector<double>& course,
                                                        const std::vector<double>& latitude) {
  if (t.size() < 2 || speed.size() != t.size() || course.size() != t.size() ||
      (!latitude.empty() && latitude.size() != t.size()))
    throw InputError("a track needs at least two samples of time, speed and course (and latitude, if any)");
  TrackManoeuvreBuilder b;
  for (std::size_t i = 0; i < t.size(); ++i)
    b.add(t[i], speed[i], course[i], latitude.empty() ? std::numeric_limits<double>::quiet_NaN() : latitude[i]);
  return b.finish(latitude.empty() ? TrackLatitude::none : TrackLatitude::recorded);
}

}  // namespace gyro
