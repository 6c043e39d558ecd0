// The exact propagator for piecewise-constant-coefficient systems.
//
// On a segment, x' = A x + G z with z' = F z (z generates the inputs: constants, ramps,
// sinusoids).  The augmented state y = (x, z) obeys y' = M y with the block-triangular
//   M = [ A  G ]
//       [ 0  F ],
// so y(t + h) = exp(M h) y(t) exactly (Van Loan, "Computing integrals involving the matrix
// exponential", IEEE TAC 23, 1978).  One matrix exponential per segment and distinct output
// step; each output is then a matrix–vector product x ← Φ x + Γ z, z ← Ψ z.
//
// Its segments, their balancing and the workspace that holds them: expm_segment.hpp.
//
// Where the segment is two complex equations with constant, ramp and rotating inputs (the
// vertical's real and complex forms), the step's Φ, Γ, Ψ come in closed form instead
// (solvers/closed_form_step.hpp): no augmented matrix, no Padé, no balancing.
#include "expm_segment.hpp"

#include "closed_form_step.hpp"
#include "gyrobench/solvers/timeline.hpp"
#include "solver_impl.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace gyro::detail {

using namespace expm;

template <int N>
SolveResult<N> solve_expm(const Problem<N>& p, const SolverOptions& /*opt*/) {
  SolveResult<N> res;
  if (!p.lti) {
    res.status = SolveStatus::not_applicable;
    res.message = p.lti_absent_reason;
    return res;
  }
  // Segments are built and prepared one at a time, in order: memory does not grow with their
  // number.  Consecutive segments with the same coefficients (a track's straight stretch at
  // constant speed: the same A, G, F and start of the generators) share their exponentials.
  const PiecewiseLti<N>& lti = *p.lti;
  const std::size_t nseg = lti.size();
  if (nseg == 0) throw SolverUsageError("lti form has no segments");
  const double t_last = p.times.empty() ? p.t0 : p.times.back();

  // Two slots, the current segment and the next, prepared in place and swapped: a segment's
  // matrices are never copied.  They live in the thread's workspace, kept from one solve to the
  // next with the capacity of their buffers: a solve of few outputs pays no allocation for them
  // (a nested solve on the same thread, should a segment's builder run one, gets its own).
  thread_local Workspace<N> shared;
  std::unique_ptr<Workspace<N>> own;
  Workspace<N>& ws = shared.busy ? *(own = std::make_unique<Workspace<N>>()) : shared;
  const BusyFlag busy(ws.busy);
  LtiSegment<N>(&seg_slot)[2] = ws.seg_slot;
  PreparedSegment<N>(&prep_slot)[2] = ws.prep_slot;
  int slot = 0;
  std::size_t si = 0;
  bool loaded = false;
  auto load = [&](std::size_t i) {
    const int nx = loaded ? 1 - slot : 0;
    LtiSegment<N>& s = seg_slot[nx];
    s.~LtiSegment<N>();
    try {
      ::new (static_cast<void*>(&s)) LtiSegment<N>(lti.at(i));  // built in the slot, not copied into it
    } catch (...) {  // the builder threw: the slot holds a segment again before the error goes on
      ::new (static_cast<void*>(&s)) LtiSegment<N>();
      throw;
    }
    if (loaded && s.t_begin != seg_slot[slot].t_end) throw SolverUsageError("lti segments must be contiguous");
    PreparedSegment<N>& ps = prep_slot[nx];
    prepare<N>(s, ps);
    // The same coefficients give the same exponentials (M and the closed form are functions of them).
    const LtiSegment<N>& o = seg_slot[slot];
    if (loaded && s.A == o.A && s.G.cols() == o.G.cols() && s.G == o.G && s.F == o.F && s.z0 == o.z0 &&
        s.scale_group == o.scale_group)
      ps.cache.swap(prep_slot[slot].cache);
    slot = nx;
    si = i;
    loaded = true;
  };
  load(0);
  if (seg_slot[slot].t_begin > p.t0 || (nseg == 1 ? seg_slot[slot].t_end : lti.at(nseg - 1).t_end) < t_last)
    throw SolverUsageError("lti segments do not cover the output interval");
  while (si + 1 < nseg && seg_slot[slot].t_end <= p.t0) load(si + 1);
  PhiCache phi_cache;  // the closed form's functions, shared by segments with the same (μ, d)
  // z~ at the current time; generators restart at each segment's t_begin.
  GenVector z;
  auto enter = [&](std::size_t i, double t) {
    if (i != si) load(i);
    const auto& ps = prep_slot[slot];
    const LtiSegment<N>& cur_seg = seg_slot[slot];
    z = initial_generators<N>(ps);
    if (t != cur_seg.t_begin) {  // started inside the segment: advance the generators
      const Eigen::Index q = z.size();
      if (ps.closed) {
        ClosedFormPsi Psi;
        closed_form_generators(ps.cf, t - cur_seg.t_begin, Psi, phi_cache);
        z = (Psi * z).eval();
      } else {
        const AugMatrix<N> Fh = ps.M.bottomRightCorner(q, q) * (t - cur_seg.t_begin);
        z = (Fh.exp() * z).eval();
      }
      ++res.counters.matrix_exponentials;
    }
  };
  enter(si, p.t0);

  Eigen::Matrix<double, N, 1> xv, xn;
  GenVector zn;
  // Two step lengths are "the same" within the rounding of the times they are differences of.
  auto same_step = [](double h1, double h2, double t_ref) {
    return std::abs(h1 - h2) <= 8 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t_ref), h1);
  };
  // The step matrices of length h on the current segment, from the cache or computed.
  auto step_matrices = [&](double h, double t_ref) -> const StepMatrices<N>& {
    auto& ps = prep_slot[slot];
    for (const auto& c : ps.cache)
      if (same_step(c.h, h, t_ref)) return c;
    if (ps.cache.size() >= 8) ps.cache.erase(ps.cache.begin());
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
    const Eigen::Index q = z.size();
    StepMatrices<N>& sm = ps.cache.emplace_back();  // computed in place: no copy of its blocks
    sm.h = h;
    if constexpr (N == 4) {
      if (ps.closed) closed_form_step(ps.cf, h, sm.Phi, sm.Gamma, sm.Psi, phi_cache);
    }
    if (!ps.closed) {
      const AugMatrix<N> Ex = (ps.M * h).exp();
      sm.Phi = Ex.topLeftCorner(N, N);
      sm.Gamma = Ex.topRightCorner(N, q);
      sm.Psi = Ex.bottomRightCorner(q, q);
    }
    sm.constant_inputs = ps.closed ? ps.cf.constant_inputs : ps.M.bottomRightCorner(q, q).isZero(0.0);
    if (sm.constant_inputs) sm.c = sm.Gamma * z;
    ++res.counters.matrix_exponentials;
    return sm;
  };
  auto apply = [&](const StepMatrices<N>& E) {
    if (E.constant_inputs) {
      xn.noalias() = E.Phi * xv;
      xv = xn + E.c;
    } else {
      // x <- Φ x + Γ z, z <- Ψ z: fixed-size and fixed-capacity products, no temporaries.  Γ and
      // Ψ have a run-time column count, for which Eigen calls its general gemv kernel (4% of a
      // Monte Carlo sample of r6-schuler); the coefficient-wise lazy product of at most 8 terms
      // is cheaper and gives the same bits (verify's results unchanged).
      xn.noalias() = E.Phi * xv;
      xn.noalias() += E.Gamma.lazyProduct(z);
      zn.noalias() = E.Psi.lazyProduct(z);
      z = zn;
      xv = xn;
    }
    ++res.counters.steps_accepted;
  };
  auto store = [](const Eigen::Matrix<double, N, 1>& v, State<N>& o) {
    Eigen::Map<Eigen::Matrix<double, N, 1>>(o.data()) = v;
  };

  walk_timeline<N>(
      p, res.states,
      [&](State<N>& x, double a, double b, const double* ot, std::size_t n_out, State<N>* ox) {
        for (int i = 0; i < N; ++i) xv[i] = x[i];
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
            if (t >= seg_slot[slot].t_end && si + 1 < nseg) enter(si + 1, t);
            const double stop = std::min(target, seg_slot[slot].t_end);
            if (stop <= t) throw SolveFailure("lti segments do not cover the time line");
            if (stop > tau) {  // else the state is already at stop within rounding
              last = &step_matrices(stop - tau, stop);
              apply(*last);
              tau += last->h;
            }
            t = stop;
          }
          if (k == n_out) break;
          store(xv, ox[k]);
          if (!last) continue;
          // A run of equally spaced outputs inside the segment (the usual output grid): the same
          // step for each, without the per-output segment and cache look-ups above.
          const LtiSegment<N>& cur_seg = seg_slot[slot];
          const double seg_end = cur_seg.t_end, h = last->h;
          // same_step's tolerance at the segment's largest |t|: one interval test per output.
          const double tol =
              8 * std::numeric_limits<double>::epsilon() * std::max({std::abs(cur_seg.t_begin), std::abs(seg_end), h});
          // The run's own clock, ot[k] + n h, must stay within tol of each output time: comparing
          // neighbouring spacings alone would let a step h one rounding off the grid's mean spacing
          // drift by an ulp per output (400 outputs at t ~ 2e4 s: 1e-9 s, an error of 3e-12 rad in
          // r6-schuler), so the run ends when the drift reaches tol and a fresh step resynchronises.
          const double t_run = tau;
          // The run's length first, from the times alone (a streaming scan: no state in it), then
          // the products without a time check between them: the loop the hand-written baseline is.
          // The run ends before the first output past the segment's end (times are sorted: one
          // binary search) or at the first time off the run's clock.  The clock test sits in the
          // product loop: it depends on the times only, so it runs in the shadow of the products'
          // latency chain, and the times are read once.  As |t - expected| <= tol, one compare: the
          // two-sided form (t >= expected - tol && t <= expected + tol) costs 1.4x the baseline loop
          // at 1e5 outputs against 1.05x for this one (GCC 12, same run); the two differ only where
          // a time sits within rounding of the run's edge (r7-worst-case's expm error 4.17e-15 ->
          // 3.99e-15).
          const std::size_t end = static_cast<std::size_t>(std::upper_bound(ot + k + 1, ot + n_out, seg_end) - ot);
          auto on_clock = [t_run, h, tol, ot, k](std::size_t jj) {
            return std::abs(ot[jj] - (t_run + static_cast<double>(jj - k) * h)) <= tol;
          };
          std::size_t j = k;  // the run is ot[k+1 .. j]
          if (last->constant_inputs) {
            // Local copies, and the stores element by element: copying through xl.data() would take
            // xl's address and keep it in memory, and each product would then wait on a
            // store-to-load forward.
            const Eigen::Matrix<double, N, N> Phi = last->Phi;
            const Eigen::Matrix<double, N, 1> c = last->c;
            Eigen::Matrix<double, N, 1> xl = xv;
            while (j + 1 < end && on_clock(j + 1)) {
              xl = Phi * xl + c;
              State<N>& o = ox[++j];
              for (int i = 0; i < N; ++i) o[i] = xl[i];
            }
            xv = xl;
            res.counters.steps_accepted += static_cast<long>(j - k);
          } else {
            while (j + 1 < end && on_clock(j + 1)) {
              apply(*last);
              store(xv, ox[++j]);
            }
          }
          if (j == k) continue;
          t = ot[j];
          tau = t_run + static_cast<double>(j - k) * h;
          k = j;
        }
        for (int i = 0; i < N; ++i) x[i] = xv[i];
      },
      &res.counters);
  return res;
}

#define GYRO_INST(n) template SolveResult<n> solve_expm<n>(const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro::detail
