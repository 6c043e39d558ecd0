// The exact propagator's march over one problem's segments (private to the solvers layer; the
// solver is solve_expm.cpp, the segments' preparation expm_segment.hpp).  Its parts, each tested
// on its own (tests/solvers/test_expm_propagator.cpp):
//
//   load(i)          build segment i in the free slot and prepare it; a segment with the current
//                    one's coefficients takes over its exponentials
//   start(t0)        the segment holding t0 entered (segments must begin by t0)
//   enter(i, t)      segment i made current, its generators advanced to t
//   step_matrices(h) Φ, Γ, Ψ of one step of length h on the current segment, cached by length
//   apply(E)         one step x <- Φ x + Γ z, z <- Ψ z
//   advance(...)     the state from a to b with the outputs between, as walk_timeline asks; a run
//                    of equally spaced outputs inside a segment reuses one step (equal_steps)
//
// Segments are built one at a time and in order (a recorded track's builder is never asked for
// one out of order); an output past the last segment's end is refused when the march reaches it.
#pragma once

#include "expm_segment.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <sstream>

namespace gyro::detail::expm {

template <int N>
class ExpmPropagator {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  // Work is counted into `counters` (exponentials, steps); `ws` holds the two slots.
  ExpmPropagator(const PiecewiseLti<N>& lti, Workspace<N>& ws, Counters& counters)
      : lti_(lti), nseg_(lti.size()), seg_(ws.seg_slot), prep_(ws.prep_slot), counters_(counters) {
    if (nseg_ == 0) throw SolverUsageError("lti form has no segments");
  }

  void start(double t0) {
    load(0);
    if (segment().t_begin > t0) throw SolverUsageError(kNotCovered);
    while (si_ + 1 < nseg_ && segment().t_end <= t0) load(si_ + 1);
    if (segment().t_end < t0) throw SolverUsageError(kNotCovered);
    enter(si_, t0);
  }

  void load(std::size_t i) {
    const int nx = loaded_ ? 1 - slot_ : 0;
    LtiSegment<N>& s = seg_[nx];
    s.~LtiSegment<N>();
    try {
      ::new (static_cast<void*>(&s)) LtiSegment<N>(lti_.at(i));  // built in the slot, not copied into it
    } catch (...) {  // the builder threw: the slot holds a segment again before the error goes on
      ::new (static_cast<void*>(&s)) LtiSegment<N>();
      throw;
    }
    if (loaded_ && s.t_begin != seg_[slot_].t_end) throw SolverUsageError("lti segments must be contiguous");
    PreparedSegment<N>& ps = prep_[nx];
    prepare<N>(s, ps);
    // The same coefficients give the same exponentials (M and the closed form are functions of them).
    const LtiSegment<N>& o = seg_[slot_];
    if (loaded_ && s.A == o.A && s.G.cols() == o.G.cols() && s.G == o.G && s.F == o.F && s.z0 == o.z0 &&
        s.scale_group == o.scale_group)
      ps.cache.swap(prep_[slot_].cache);
    slot_ = nx;
    si_ = i;
    loaded_ = true;
  }

  // z~ restarts at each segment's t_begin; entered at a later t, it is advanced to t.
  void enter(std::size_t i, double t) {
    if (i != si_) load(i);
    const auto& ps = prep_[slot_];
    const LtiSegment<N>& cur = seg_[slot_];
    initial_generators<N>(ps, z_);
    if (t != cur.t_begin) {
      const Eigen::Index q = z_.size();
      if (ps.closed) {
        ClosedFormPsi Psi;
        closed_form_generators(ps.cf, t - cur.t_begin, Psi, phi_cache_);
        z_ = (Psi * z_).eval();
      } else {
        const AugMatrix<N> Fh = ps.M.bottomRightCorner(q, q) * (t - cur.t_begin);
        z_ = (Fh.exp() * z_).eval();
      }
      ++counters_.matrix_exponentials;
    }
  }

  // Two step lengths are "the same" within the rounding of the times they are differences of.
  static bool same_step(double h1, double h2, double t_ref) {
    return std::abs(h1 - h2) <= 8 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t_ref), h1);
  }

  const StepMatrices<N>& step_matrices(double h, double t_ref) {
    auto& ps = prep_[slot_];
    for (const auto& c : ps.cache)
      if (same_step(c.h, h, t_ref)) return c;
    if (ps.cache.size() >= kCachedSteps) ps.cache.erase(ps.cache.begin());
    // Eigen scales M h by 2^-s with s ~ log2 |M h|_1 and squares back: beyond |M h|_1 ~ 1e12
    // (40 squarings) the result is no longer the exponential (at 1e300 it is garbage), so such a
    // step is refused, never returned.
    const double norm = ps.closed ? ps.cf.norm * h : (ps.M * h).cwiseAbs().colwise().sum().maxCoeff();
    if (!(norm <= 1e12)) {
      std::ostringstream msg;
      msg << "a step of " << h << " s gives |M h|_1 = " << norm
          << ", beyond 1e12: too long for one matrix exponential (a shorter interval, or more output times)";
      throw SolverUsageError(msg.str());
    }
    const Eigen::Index q = z_.size();
    StepMatrices<N>& sm = ps.cache.emplace_back();  // computed in place: no copy of its blocks
    sm.h = h;
    if constexpr (N == 4) {
      if (ps.closed) closed_form_step(ps.cf, h, sm.Phi, sm.Gamma, sm.Psi, phi_cache_);
    }
    if (!ps.closed) {
      const AugMatrix<N> Ex = (ps.M * h).exp();
      sm.Phi = Ex.topLeftCorner(N, N);
      sm.Gamma = Ex.topRightCorner(N, q);
      sm.Psi = Ex.bottomRightCorner(q, q);
    }
    sm.constant_inputs = ps.closed ? ps.cf.constant_inputs : ps.M.bottomRightCorner(q, q).isZero(0.0);
    if (sm.constant_inputs) sm.c = sm.Gamma * z_;
    ++counters_.matrix_exponentials;
    return sm;
  }

  void apply(const StepMatrices<N>& E) {
    if (E.constant_inputs) {
      xn_.noalias() = E.Phi * x_;
      x_ = xn_ + E.c;
    } else {
      // x <- Φ x + Γ z, z <- Ψ z: fixed-size and fixed-capacity products, no temporaries.  Γ and
      // Ψ have a run-time column count, for which Eigen calls its general gemv kernel (4% of a
      // Monte Carlo sample of r6-schuler); the coefficient-wise lazy product of at most 8 terms
      // is cheaper and gives the same bits.
      xn_.noalias() = E.Phi * x_;
      xn_.noalias() += E.Gamma.lazyProduct(z_);
      zn_.noalias() = E.Psi.lazyProduct(z_);
      z_.swap(zn_);  // the storage exchanged: no copy of a run-time size (a call to memcpy)
      x_ = xn_;
    }
    ++counters_.steps_accepted;
  }

  // The state from a to b (walk_timeline's piece), storing the outputs ot[0..n_out) in ox.
  void advance(State<N>& x, double a, double b, const double* ot, std::size_t n_out, State<N>* ox) {
    for (int i = 0; i < N; ++i) x_[i] = x[i];
    // t: the time line's time; tau: the time the state is at.  A cached step is reused for a
    // length within rounding of the one wanted (same_step), so the state moves by the cached h,
    // not by stop - t; aiming every step at stop from tau keeps |tau - t| within that rounding
    // instead of letting the differences add up over the outputs (they did: 3e-12 rad over 400
    // outputs of r6-schuler, against 5e-14 with exact steps).
    double t = a, tau = a;
    for (std::size_t k = 0; k <= n_out; ++k) {
      const double target = k < n_out ? ot[k] : b;
      const StepMatrices<N>* last = nullptr;  // the step that reached target, if one did
      while (t < target) {
        if (t >= seg_[slot_].t_end && si_ + 1 < nseg_) enter(si_ + 1, t);
        const double stop = std::min(target, seg_[slot_].t_end);
        if (stop <= t) throw SolverUsageError(kNotCovered);  // past the last segment's end
        if (stop > tau) {                                    // else the state is already at stop within rounding
          last = &step_matrices(stop - tau, stop);
          apply(*last);
          tau += last->h;
        }
        t = stop;
      }
      if (k == n_out) break;
      store(x_, ox[k]);
      if (!last) continue;
      const std::size_t j = equal_steps(*last, tau, ot, k, n_out, ox);
      if (j == k) continue;
      t = ot[j];
      tau = tau + static_cast<double>(j - k) * last->h;
      k = j;
    }
    for (int i = 0; i < N; ++i) x[i] = x_[i];
  }

  // A run of equally spaced outputs after ot[k] inside the segment (the usual output grid): the
  // step `last` for each, without the per-output segment and cache look-ups.  Returns the last
  // output of the run (k: none); the state is then at t_run + (j - k) h.
  std::size_t equal_steps(const StepMatrices<N>& last, double t_run, const double* ot, std::size_t k, std::size_t n_out,
                          State<N>* ox) {
    const LtiSegment<N>& cur = seg_[slot_];
    const double seg_end = cur.t_end, h = last.h;
    // same_step's tolerance at the segment's largest |t|: one interval test per output.
    const double tol =
        8 * std::numeric_limits<double>::epsilon() * std::max({std::abs(cur.t_begin), std::abs(seg_end), h});
    // The run's own clock, ot[k] + n h, must stay within tol of each output time: comparing
    // neighbouring spacings alone would let a step h one rounding off the grid's mean spacing
    // drift by an ulp per output (400 outputs at t ~ 2e4 s: 1e-9 s, an error of 3e-12 rad in
    // r6-schuler), so the run ends when the drift reaches tol and a fresh step resynchronises.
    // The run's length comes from the times alone: it ends before the first output past the
    // segment's end (times are sorted: one binary search) or at the first time off the run's
    // clock.  The clock test sits in the product loop: it depends on the times only, so it runs in
    // the shadow of the products' latency chain, and the times are read once.  As
    // |t - expected| <= tol, one compare: the two-sided form costs 1.4x the baseline loop at 1e5
    // outputs against 1.05x for this one (GCC 12, same run); the two differ only where a time sits
    // within rounding of the run's edge (r7-worst-case's expm error 4.17e-15 -> 3.99e-15).
    auto on_clock = [t_run, h, tol, ot, k](std::size_t jj) {
      return std::abs(ot[jj] - (t_run + static_cast<double>(jj - k) * h)) <= tol;
    };
    // No run (a recorded track's segment of one or two outputs): nothing searched or copied.
    if (!(k + 1 < n_out && ot[k + 1] <= seg_end && on_clock(k + 1))) return k;
    const std::size_t end = static_cast<std::size_t>(std::upper_bound(ot + k + 1, ot + n_out, seg_end) - ot);
    std::size_t j = k;  // the run is ot[k+1 .. j]
    if (last.constant_inputs) {
      // Local copies, and the stores element by element: copying through xl.data() would take
      // xl's address and keep it in memory, and each product would then wait on a
      // store-to-load forward.
      const Eigen::Matrix<double, N, N> Phi = last.Phi;
      const Vector c = last.c;
      Vector xl = x_;
      while (j + 1 < end && on_clock(j + 1)) {
        xl = Phi * xl + c;
        State<N>& o = ox[++j];
        for (int i = 0; i < N; ++i) o[i] = xl[i];
      }
      x_ = xl;
      counters_.steps_accepted += static_cast<long>(j - k);
    } else {
      // The generators carried, apply's products on local copies, two steps per turn so that
      // each step writes the other pair of vectors: a copy of z (its size known at run time) is a
      // call to memcpy per output, 3% of a Monte Carlo sample of r6-schuler.
      const Eigen::Matrix<double, N, N> Phi = last.Phi;
      const auto Gamma = last.Gamma;
      const auto Psi = last.Psi;
      Vector xa = x_, xb;
      GenVector za = z_, zb;
      auto step = [&](const Vector& x, const GenVector& z, Vector& xn, GenVector& zn) {
        xn.noalias() = Phi * x;
        xn.noalias() += Gamma.lazyProduct(z);
        zn.noalias() = Psi.lazyProduct(z);
      };
      for (;;) {
        if (!(j + 1 < end && on_clock(j + 1))) break;
        step(xa, za, xb, zb);
        State<N>& o = ox[++j];
        for (int i = 0; i < N; ++i) o[i] = xb[i];
        if (!(j + 1 < end && on_clock(j + 1))) {
          xa = xb;
          za = zb;
          break;
        }
        step(xb, zb, xa, za);
        State<N>& p = ox[++j];
        for (int i = 0; i < N; ++i) p[i] = xa[i];
      }
      x_ = xa;
      z_ = za;
      counters_.steps_accepted += static_cast<long>(j - k);
    }
    return j;
  }

  const LtiSegment<N>& segment() const { return seg_[slot_]; }
  std::size_t index() const { return si_; }
  const GenVector& generators() const { return z_; }  // z~ of the kept generators
  const PreparedSegment<N>& prepared() const { return prep_[slot_]; }
  Vector& state() { return x_; }

  static constexpr std::size_t kCachedSteps = 8;  // step lengths kept per segment
  static constexpr const char* kNotCovered = "lti segments do not cover the output interval";

 private:
  static void store(const Vector& v, State<N>& o) { Eigen::Map<Vector>(o.data()) = v; }

  const PiecewiseLti<N>& lti_;
  std::size_t nseg_;
  // Two slots, the current segment and the next, prepared in place and swapped: a segment's
  // matrices are never copied.
  LtiSegment<N> (&seg_)[2];
  PreparedSegment<N> (&prep_)[2];
  Counters& counters_;
  int slot_ = 0;
  std::size_t si_ = 0;
  bool loaded_ = false;
  PhiCache phi_cache_;  // the closed form's functions, shared by segments with the same (μ, d)
  GenVector z_;
  Vector x_, xn_;
  GenVector zn_;
};

}  // namespace gyro::detail::expm
