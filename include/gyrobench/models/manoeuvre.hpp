// The ship's motion as seen by Roitenberg's model: speed v(t) along the track, turn rate ω(t),
// course ψ(t) with dψ/dt = −ω (6.4), and rolling (orbital motion of the centre of mass, §4).
//
// A SegmentManoeuvre is a sequence of segments of constant turn rate, constant acceleration and
// rolling at a fixed frequency: the exact propagator can fold such inputs in exactly.  A general
// smooth manoeuvre (any callable) is accepted by the other solvers.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace gyro {

// Inputs at one instant, with the time derivatives the Jacobian's ∂f/∂t needs.
struct InputSample {
  double v = 0, v_dot = 0, v_ddot = 0;                         // speed along the track, m/s, m/s², m/s³
  double omega = 0, omega_dot = 0;                             // turn rate, rad/s, rad/s²
  double psi = 0;                                              // course, rad (dψ/dt = −ω)
  double roll = 0, roll_dot = 0;                               // (ϑ/g) sin(m t) of (4.1), and its derivative
  double latitude = std::numeric_limits<double>::quiet_NaN();  // rad, the segment's; NaN: the instrument's
};

struct ManoeuvreSegment {
  double duration = std::numeric_limits<double>::infinity();  // s
  double turn_rate = 0;                                       // ω, rad/s
  double accel = 0;                                           // dv/dt, m/s²
  double roll_freq = 0;                                       // m, rad/s
  double roll_amp = 0;                                        // ϑ/g, dimensionless
  // An instantaneous change of speed at the segment's start, m/s (the limit q t1 → 0 of a short
  // acceleration, Roitenberg §5): the speed steps, the state jumps (make_problem).
  double speed_jump = 0;
  // The latitude of the Earth-rate term c = U cos φ over this segment, rad (a recorded voyage's,
  // held constant over the segment so that it stays LTI); NaN: the instrument's φ.
  double latitude = std::numeric_limits<double>::quiet_NaN();
};

class SegmentManoeuvre {
 public:
  SegmentManoeuvre(double t0, double v0, double psi0, std::vector<ManoeuvreSegment> segments);
  // With each segment's start speed given (a track's samples), not summed from the accelerations:
  // a speed the samples bring to 0 is 0, not the -1e-16 that a sum over thousands of segments leaves.
  SegmentManoeuvre(double t0, double psi0, std::vector<ManoeuvreSegment> segments, std::vector<double> start_speeds);

  InputSample at(double t) const;
  // The inputs of the segment that contains `hint`, extended to time t (t at the segment's
  // end points gives its one-sided limits).
  InputSample at(double t, double hint) const;
  // at(t[i]) for i < n, the same bits, walking the segments along times in ascending order
  // instead of searching for each (a reference evaluated at every output).
  void at_sorted(const double* t, std::size_t n, InputSample* out) const;
  // The speed and the course of at(t[i]) for i < n, the same bits, and nothing else (a reference
  // that needs only these, at every output).
  void speed_course_sorted(const double* t, std::size_t n, double* v, double* psi) const;
  // Start of segment i, and speed and course there.
  double segment_start(std::size_t i) const { return start_[i]; }
  double speed_at_start(std::size_t i) const { return v_start_[i]; }
  double course_at_start(std::size_t i) const { return psi_start_[i]; }
  const std::vector<ManoeuvreSegment>& segments() const { return segs_; }
  // Interior segment boundaries (the instants where inputs have kinks).
  std::vector<double> boundaries() const;
  // The instants of the speed jumps and their sizes Δv (m/s), in time order.
  std::vector<std::pair<double, double>> speed_jumps() const;
  double t0() const { return t0_; }

 private:
  std::size_t index(double t) const;
  InputSample at_segment(double t, std::size_t i) const;
  // f(k, j) for k < n, j the segment of t[k] (the last starting at or before it).
  template <class F>
  void walk_sorted(const double* t, std::size_t n, F&& f) const;
  double speed(double tau, std::size_t i) const { return v_start_[i] + segs_[i].accel * tau; }
  double course(double tau, std::size_t i) const { return psi_start_[i] - segs_[i].turn_rate * tau; }
  double t0_;
  std::vector<ManoeuvreSegment> segs_;
  std::vector<double> start_, v_start_, psi_start_;
};

using SmoothManoeuvre = std::function<InputSample(double t)>;

// A recorded track as Roitenberg's inputs: samples of time (s), speed (m/s) and course (rad,
// clockwise from north), speed and course linear between samples — on each interval a constant
// acceleration and a constant turn rate ω = −Δψ/Δt (6.4), the course change taken the short way
// round (|Δψ| ≤ π) — and after the last sample a straight run at the last speed.  So the
// model stays piecewise LTI with polynomial inputs and the exact propagator folds the track in
// exactly.  With `latitude` (rad per sample, NaN where unknown; empty: none) each segment's
// Earth-rate latitude is the mean of its ends' (the one known where only one is), the run after
// the last sample the last's.  Throws InputError for fewer than two samples or times not increasing.
std::shared_ptr<const SegmentManoeuvre> track_manoeuvre(const std::vector<double>& t, const std::vector<double>& speed,
                                                        const std::vector<double>& course,
                                                        const std::vector<double>& latitude = {});

// The same manoeuvre built as the samples arrive (a reader's callback): each sample becomes the
// segment from the one before it at once, so a voyage is held once, as its segments and start
// speeds, never as the samples too.  track_manoeuvre is add() for each sample, then finish().
// What finish() makes of the samples' latitudes.
enum class TrackLatitude {
  none,                // every segment the instrument's latitude (NaN)
  recorded,            // each segment's from its ends', as track_manoeuvre takes them
  recorded_from_start  // the same, and the segments before the first known one take it (a log
                       // whose first positions come after its first velocities)
};
class TrackManoeuvreBuilder {
 public:
  // Throws InputError for a time that does not increase.
  void add(double t, double speed, double course, double latitude = std::numeric_limits<double>::quiet_NaN());
  std::size_t samples() const { return n_; }
  double first_time() const { return t0_; }
  double last_time() const { return t_; }
  double first_latitude() const { return first_latitude_; }  // NaN: none known
  // Throws InputError for fewer than two samples.  The builder is spent after it.
  std::shared_ptr<const SegmentManoeuvre> finish(TrackLatitude latitude);

 private:
  std::vector<ManoeuvreSegment> segs_;
  std::vector<double> speeds_;  // the speed at each segment's start
  std::size_t n_ = 0;
  double t0_ = 0, psi0_ = 0, t_ = 0, v_ = 0, psi_ = 0, lat_ = std::numeric_limits<double>::quiet_NaN();
  double first_latitude_ = std::numeric_limits<double>::quiet_NaN();
  std::size_t leading_unknown_ = 0;  // segments before the first known latitude
};

}  // namespace gyro
