// The exact propagator's segments (solve_expm.cpp): what one constant-coefficient segment is
// prepared into before it is stepped, the matrices of one step, and the per-thread workspace
// that keeps them between solves.
//
// Balancing (the general path): the input columns of G can be orders of magnitude larger or
// smaller than A (a speed of 15 m/s beside rates of 1e-2 1/s), which inflates ||M|| and costs
// digits in the x block.  We use z = D z~ with D diagonal, constant within a generator group (a
// cos/sin pair shares a scale so that F's rotation block stays a rotation), chosen so that every
// scaled column G D has the norm of A.  The similarity is exact: exp(M~ h) = diag(I, D^-1)
// exp(M h) diag(I, D).  A segment of two complex equations takes the closed form instead
// (solvers/closed_form_step.hpp): no augmented matrix, no balancing.
#pragma once

#include "closed_form_step.hpp"
#include "gyrobench/ode/problem.hpp"
#include "solver_impl.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace gyro::detail::expm {

// At most this many input generators after pruning (the models use up to 6): the stepping
// blocks then live in fixed-capacity storage, with no heap traffic and small-size kernels.
constexpr int kMaxGenerators = kMaxLtiGenerators;
using GenVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxGenerators, 1>;
// The augmented matrix [[A, G D], [0, D^-1 F D]] in fixed-capacity storage: its exponential
// (once per segment of a recorded track) then allocates nothing — 1.5x faster than MatrixXd's
// at the 8 x 8 of a turning, accelerating segment.
template <int N>
using AugMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N + kMaxGenerators, N + kMaxGenerators>;

template <int N>
struct StepMatrices {
  // User-provided, so that the cache's emplace_back() leaves the blocks as Eigen leaves them:
  // value-initialising the implicit constructor would first zero all of them (1 kB a step).
  StepMatrices() {}
  double h = 0;
  Eigen::Matrix<double, N, N> Phi;                                                               // x <- Φ x
  Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, kMaxGenerators> Gamma;                          //    + Γ z
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxGenerators, kMaxGenerators> Psi;  // z <- Ψ z
  // Constant inputs only (Ψ = I: F = 0 on every kept generator): z never changes within the
  // segment, so Γ z is one fixed vector and a step is x <- Φ x + c.
  bool constant_inputs = false;
  Eigen::Matrix<double, N, 1> c;
};

template <int N>
struct PreparedSegment {
  const LtiSegment<N>* seg = nullptr;
  AugMatrix<N> M;                      // scaled augmented matrix, (N+p) x (N+p)
  std::vector<Eigen::Index> kept;      // generators that drive x
  GenVector scale;                     // D (diagonal), one entry per kept generator
  std::vector<StepMatrices<N>> cache;  // exponentials, keyed by step length
  bool closed = false;                 // the closed form applies: cf holds it, M is unused
  ClosedFormSegment cf;
};

template <int N>
void prepare(const LtiSegment<N>& s, PreparedSegment<N>& ps) {
  const Eigen::Index p = s.z0.size();
  if (s.G.rows() != N || s.G.cols() != p || s.F.rows() != p || s.F.cols() != p)
    throw SolverUsageError("lti segment: inconsistent dimensions of G, F, z0");
  ps.seg = &s;
  ps.kept.clear();
  ps.cache.clear();
  ps.closed = false;
  if constexpr (N == 4) {
    if (closed_form(s, ps.cf)) {  // the used generators kept, unscaled
      ps.closed = true;
      for (Eigen::Index j = 0; j < p; ++j)
        if (ps.cf.gen[static_cast<std::size_t>(j)].used) ps.kept.push_back(j);
      ps.scale = GenVector::Ones(ps.cf.q);
      return;
    }
  }
  // Keep only the generators that drive x, directly (a non-zero column of G) or through
  // another kept generator (z_i' = F_ij z_j).  An idle ramp would otherwise add its coupling
  // to ||M|| for nothing.
  std::vector<bool> keep(static_cast<std::size_t>(p), false);
  for (Eigen::Index j = 0; j < p; ++j) keep[j] = s.G.col(j).cwiseAbs().maxCoeff() > 0;
  for (bool grew = true; grew;) {
    grew = false;
    for (Eigen::Index i = 0; i < p; ++i)
      for (Eigen::Index j = 0; j < p; ++j)
        if (keep[i] && !keep[j] && s.F(i, j) != 0) keep[j] = grew = true;
  }
  for (Eigen::Index j = 0; j < p; ++j)
    if (keep[j]) ps.kept.push_back(j);
  const Eigen::Index q = static_cast<Eigen::Index>(ps.kept.size());
  if (q > kMaxGenerators) throw SolverUsageError("lti segment: more than 8 input generators");

  // Column balancing: every kept group's columns of G D get the norm of A.  Groups by slot in
  // small arrays (no allocation: a recorded track prepares 10^6 segments).
  const double a = s.A.cwiseAbs().rowwise().sum().maxCoeff();
  const double target = a > 0 ? a : 1.0;
  std::array<int, kMaxGenerators> ids{};
  std::array<double, kMaxGenerators> group_norm{}, group_scale{};
  std::array<int, kMaxGenerators> slot_of{};  // kept generator c -> its group's slot
  int groups = 0;
  for (Eigen::Index c = 0; c < q; ++c) {
    const int id = s.scale_group[ps.kept[c]];
    int k = 0;
    while (k < groups && ids[k] != id) ++k;
    if (k == groups) ids[groups++] = id;
    slot_of[c] = k;
    group_norm[k] = std::max(group_norm[k], s.G.col(ps.kept[c]).cwiseAbs().maxCoeff());
  }
  for (int k = 0; k < groups; ++k) group_scale[k] = group_norm[k] > 0 ? target / group_norm[k] : 0.0;
  // Groups that only feed others (a constant feeding a ramp) take their scale from the
  // coupling: D_i^-1 F_ij D_j must stay <= target, else exp(M h) loses digits to ||F||.
  for (int pass = 0; pass < 4; ++pass)
    for (Eigen::Index ci = 0; ci < q; ++ci)
      for (Eigen::Index cj = 0; cj < q; ++cj) {
        const Eigen::Index i = ps.kept[ci], j = ps.kept[cj];
        const int gi = slot_of[ci], gj = slot_of[cj];
        if (gi == gj || s.F(i, j) == 0) continue;
        double& di = group_scale[gi];
        double& dj = group_scale[gj];
        if (dj == 0 && di > 0) dj = di * target / std::abs(s.F(i, j));
        if (di == 0 && dj > 0) di = dj * std::abs(s.F(i, j)) / target;
        if (di > 0 && dj > 0) di = std::max(di, dj * std::abs(s.F(i, j)) / target);
      }
  ps.scale = GenVector::Ones(q);
  for (Eigen::Index c = 0; c < q; ++c) {
    const double d = group_scale[slot_of[c]];
    ps.scale[c] = d > 0 ? d : 1.0;
  }
  ps.M = AugMatrix<N>::Zero(N + q, N + q);
  ps.M.topLeftCorner(N, N) = s.A;
  for (Eigen::Index c = 0; c < q; ++c) {
    ps.M.block(0, N + c, N, 1) = s.G.col(ps.kept[c]) * ps.scale[c];
    for (Eigen::Index r = 0; r < q; ++r)
      ps.M(N + r, N + c) = (1.0 / ps.scale[r]) * s.F(ps.kept[r], ps.kept[c]) * ps.scale[c];
  }
}

// What a solve builds before its first step, kept by the thread between solves.
template <int N>
struct Workspace {
  LtiSegment<N> seg_slot[2];
  PreparedSegment<N> prep_slot[2];
  bool busy = false;
};

// Marks a workspace in use for the lifetime of a solve, exceptions included.
class BusyFlag {
 public:
  explicit BusyFlag(bool& b) : b_(b) { b_ = true; }
  ~BusyFlag() { b_ = false; }
  BusyFlag(const BusyFlag&) = delete;
  BusyFlag& operator=(const BusyFlag&) = delete;

 private:
  bool& b_;
};

// z~ of the kept generators at the segment start, written into z (resized in its own storage:
// a returned vector would be copied, a call to memcpy per segment of a recorded track).
template <int N>
void initial_generators(const PreparedSegment<N>& ps, GenVector& z) {
  z.resize(static_cast<Eigen::Index>(ps.kept.size()));
  for (std::size_t c = 0; c < ps.kept.size(); ++c)
    z[static_cast<Eigen::Index>(c)] = ps.seg->z0[ps.kept[c]] / ps.scale[c];
}

}  // namespace gyro::detail::expm
