// The ode layer: the one interface between a model (a "system", in Boost.Odeint's sense) and the
// integrators.  Models (models/) and solvers (solvers/) both depend on it, and on nothing of
// each other.
//
// A Problem<N> is what a case hands to a solver: an ODE x' = f(x, t) on R^N, an initial state,
// the output times, and the instants where the right-hand side is not smooth (segment
// boundaries of a manoeuvre) or where the state jumps.  Optional extras let a solver do more:
//   * jacobian  — df/dx and df/dt, required by rosenbrock4;
//   * piece     — for piecewise inputs, the functions of one smooth piece (see PieceFunctions);
//   * lti       — the same system written as piecewise-constant-coefficient x' = A x + G z,
//                 z' = F z (an exosystem generating constant, ramp and sinusoidal inputs),
//                 required by the exact propagator `expm`; a segment of two complex equations
//                 says so with its typed complex form (ComplexLtiSegment).
// Solvers know nothing about gyroscopes; models know nothing about steppers.
#pragma once

#include <Eigen/Dense>
#include "gyrobench/ode/error.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gyro {

template <int N>
using State = std::array<double, N>;

template <int N>
using Jacobian = Eigen::Matrix<double, N, N>;

// f(x, t) → dxdt.
template <int N>
using RhsFunction = std::function<void(const State<N>& x, State<N>& dxdt, double t)>;
// J = df/dx and dfdt = ∂f/∂t at (x, t).
template <int N>
using JacobianFunction = std::function<void(const State<N>& x, Jacobian<N>& J, double t, State<N>& dfdt)>;

// The right-hand side (and Jacobian) of one smooth piece [a, b] of the time line, the piece
// bound in: a Runge–Kutta stage at t = b must see the segment that ends at b, not the next one
// (else every segment boundary costs an O(h) error and the method's order drops to 1).  A
// solver that integrates one piece at a time with these functions keeps its order; no model
// reads any state of the solve.
template <int N>
struct PieceFunctions {
  RhsFunction<N> rhs;
  JacobianFunction<N> jacobian;  // empty if the model has none
};

// One interval [t_begin, t_end] on which the coefficients are constant:
//   x' = A x + G z,   z' = F z,   z(t_begin) = z0.
// z holds the input generators (1, t - t_begin, cos Ωτ, sin Ωτ, ...); b(t) = G z(t).
// At most this many input generators per segment (the models use up to 6): the matrices live in
// fixed-capacity storage, so building a segment allocates little (a recorded track builds 10^6).
inline constexpr int kMaxLtiGenerators = 8;

// A segment of two complex equations, as a model whose system is complex states it (the vertical's
// (2.12) in the pairing (α + iβ, γ + iδ), and (6.3)/(7.1)/(7.7) as written):
//   u' = C u + Σ_j g_j z_j,   u = (x0 + i x1, x2 + i x3),
// with the generators z by kind: a constant (z' = 0), a ramp of a constant (z_j' = rate ·
// z_partner), or a rotation pair (z_cos' = −W z_sin, z_sin' = W z_cos, W the pair's rate).  The
// real segment it is, x' = A x + G z, z' = F z, is realified() below; the exact propagator
// steps this form in closed form (solvers/closed_form_step.cpp).
struct ComplexLtiSegment {
  using cd = std::complex<double>;
  enum class Kind : unsigned char { constant, ramp, rotation_cos, rotation_sin };
  struct Generator {
    Kind kind = Kind::constant;
    int partner = -1;            // ramp: the constant it integrates; rotation: the pair's other half
    double rate = 0;             // ramp: its slope; rotation: W (the same in both halves)
    double z0 = 0;               // the generator at t_begin
    int scale_group = 0;         // LtiSegment::scale_group's
    std::array<cd, 2> column{};  // its column of G, as (x0 + i x1, x2 + i x3)
  };
  double t_begin = 0.0;
  double t_end = 0.0;
  std::array<std::array<cd, 2>, 2> C{};  // C[row][column]
  int p = 0;                             // generators
  std::array<Generator, kMaxLtiGenerators> gen{};
};

template <int N>
struct LtiSegment {
  double t_begin = 0.0;
  double t_end = 0.0;
  Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Zero();
  Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, kMaxLtiGenerators> G;                               // N x p
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLtiGenerators, kMaxLtiGenerators> F;  // p x p
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLtiGenerators, 1> z0;                              // p
  // Generators that share a scale when the propagator balances columns (a cos/sin pair must
  // keep one scale, else the rotation block of F is distorted).  The first z0.size() entries
  // count; entries with equal values form one group.  Fixed-size: building a segment allocates
  // nothing.
  std::array<int, kMaxLtiGenerators> scale_group{};
  // N = 4 only: the same segment as two complex equations, when the model states it so (the
  // real members above are then its realification); the exact propagator takes its closed form.
  std::optional<ComplexLtiSegment> complex;
};

// The real segment of two complex equations: A realifies C (a + ib ↦ [[a, −b], [b, a]]), G's
// columns are the generators' columns (Re, Im of each equation), F their kinds' couplings; the
// complex form is kept in it.  Throws std::invalid_argument for more than kMaxLtiGenerators
// generators or a partner out of range.
inline LtiSegment<4> realified(const ComplexLtiSegment& c) {
  using Kind = ComplexLtiSegment::Kind;
  if (c.p < 0 || c.p > kMaxLtiGenerators) throw std::invalid_argument("complex lti segment: bad generator count");
  LtiSegment<4> s;
  s.t_begin = c.t_begin;
  s.t_end = c.t_end;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const std::complex<double> e = c.C[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
      s.A(2 * a, 2 * b) = e.real();
      s.A(2 * a, 2 * b + 1) = -e.imag();
      s.A(2 * a + 1, 2 * b) = e.imag();
      s.A(2 * a + 1, 2 * b + 1) = e.real();
    }
  s.G.setZero(4, c.p);
  s.F.setZero(c.p, c.p);
  s.z0.setZero(c.p);
  for (int j = 0; j < c.p; ++j) {
    const auto& g = c.gen[static_cast<std::size_t>(j)];
    for (int r = 0; r < 2; ++r) {
      s.G(2 * r, j) = g.column[static_cast<std::size_t>(r)].real();
      s.G(2 * r + 1, j) = g.column[static_cast<std::size_t>(r)].imag();
    }
    s.z0[j] = g.z0;
    s.scale_group[static_cast<std::size_t>(j)] = g.scale_group;
    if (g.kind == Kind::constant) continue;
    if (g.partner < 0 || g.partner >= c.p || g.partner == j)
      throw std::invalid_argument("complex lti segment: a generator's partner is out of range");
    if (g.kind == Kind::ramp) s.F(j, g.partner) = g.rate;
    if (g.kind == Kind::rotation_cos) s.F(j, g.partner) = -g.rate;  // (cos Wτ)' = −W sin Wτ
    if (g.kind == Kind::rotation_sin) s.F(j, g.partner) = g.rate;   // (sin Wτ)' = W cos Wτ
  }
  s.complex = c;
  return s;
}

// The segments, stored, or built one at a time on demand (a recorded track of 10^6 samples has
// 10^6 segments: stored, their matrices would take a gigabyte).  A solver walks them in order.
template <int N>
struct PiecewiseLti {
  std::vector<LtiSegment<N>> segments;  // contiguous, sorted, covering [t0, last output]
  // Instead of `segments`: their number and segment i built on demand (same contract).
  std::size_t count = 0;
  std::function<LtiSegment<N>(std::size_t)> segment;

  std::size_t size() const { return segment ? count : segments.size(); }
  LtiSegment<N> at(std::size_t i) const { return segment ? segment(i) : segments.at(i); }
};

// The complex form of a real segment whose model builds it as two complex equations realified
// in the pairing (x0 + i x1, x2 + i x3): C and the generators' columns are its entries paired,
// z0 and the scale groups copied, every generator a constant until the model names its kind
// (set_ramp, set_rotation), as its F couples them.
inline ComplexLtiSegment paired(const LtiSegment<4>& s) {
  ComplexLtiSegment c;
  c.t_begin = s.t_begin;
  c.t_end = s.t_end;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      c.C[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = {s.A(2 * a, 2 * b), s.A(2 * a + 1, 2 * b)};
  c.p = static_cast<int>(s.z0.size());
  if (c.p > kMaxLtiGenerators || s.G.cols() != c.p)
    throw std::invalid_argument("lti segment: inconsistent generator count");
  for (int j = 0; j < c.p; ++j) {
    auto& g = c.gen[static_cast<std::size_t>(j)];
    g.column = {std::complex<double>(s.G(0, j), s.G(1, j)), std::complex<double>(s.G(2, j), s.G(3, j))};
    g.z0 = s.z0[j];
    g.scale_group = s.scale_group[static_cast<std::size_t>(j)];
  }
  return c;
}
// Generator j a ramp of the constant `of` (z_j' = rate · z_of).
inline void set_ramp(ComplexLtiSegment& c, int j, int of, double rate) {
  c.gen[static_cast<std::size_t>(j)].kind = ComplexLtiSegment::Kind::ramp;
  c.gen[static_cast<std::size_t>(j)].partner = of;
  c.gen[static_cast<std::size_t>(j)].rate = rate;
}
// Generators cos_j, sin_j a rotation pair of rate W (z_cos' = −W z_sin, z_sin' = W z_cos).
inline void set_rotation(ComplexLtiSegment& c, int cos_j, int sin_j, double W) {
  auto& gc = c.gen[static_cast<std::size_t>(cos_j)];
  auto& gs = c.gen[static_cast<std::size_t>(sin_j)];
  gc.kind = ComplexLtiSegment::Kind::rotation_cos;
  gs.kind = ComplexLtiSegment::Kind::rotation_sin;
  gc.partner = sin_j;
  gs.partner = cos_j;
  gc.rate = gs.rate = W;
}

// A malformed problem (output times not finite and non-decreasing).  One line, for stderr.
class ProblemError : public InputError {
 public:
  using InputError::InputError;
};

// The output times of a problem: finite and non-decreasing, checked once, when they are set
// (construction or assignment throws ProblemError), so that no solve pays a pass over them.
// Reads as a const std::vector<double>.
class OutputTimes {
 public:
  OutputTimes() = default;
  OutputTimes(std::vector<double> t) : t_(std::move(t)) { check(); }  // implicit: p.times = v
  OutputTimes(std::initializer_list<double> t) : t_(t) { check(); }
  operator const std::vector<double>&() const { return t_; }
  const std::vector<double>& values() const { return t_; }
  std::size_t size() const { return t_.size(); }
  bool empty() const { return t_.empty(); }
  double front() const { return t_.front(); }
  double back() const { return t_.back(); }
  double operator[](std::size_t i) const { return t_[i]; }
  const double* data() const { return t_.data(); }
  std::vector<double>::const_iterator begin() const { return t_.begin(); }
  std::vector<double>::const_iterator end() const { return t_.end(); }

 private:
  // Non-decreasing with a finite first and last time means every time is finite (a NaN fails
  // its comparison).  Eigen's vectorised count: GCC leaves the plain loop scalar.
  void check() const {
    bool ok = t_.empty() || (std::isfinite(t_.front()) && std::isfinite(t_.back()));
    if (ok && t_.size() > 1) {
      const auto n = static_cast<Eigen::Index>(t_.size()) - 1;
      const Eigen::Map<const Eigen::ArrayXd> prev(t_.data(), n), next(t_.data() + 1, n);
      ok = (next >= prev).count() == n;
    }
    if (!ok) throw ProblemError("output times must be finite and non-decreasing");
  }
  std::vector<double> t_;
};

// An instant where the state jumps by a fixed increment (applied after arriving at t).
template <int N>
struct Jump {
  double t = 0.0;
  State<N> delta{};
};

template <int N>
struct Problem {
  using StateType = State<N>;
  // f on the whole time line (at a segment boundary, the segment that holds t).
  RhsFunction<N> rhs;
  // Empty if the model cannot give it.
  JacobianFunction<N> jacobian;
  // Models with piecewise inputs: the functions of the piece [a, b] (see PieceFunctions).
  // Empty: rhs and jacobian serve every piece (the model is smooth between breakpoints by itself).
  std::function<PieceFunctions<N>(double a, double b)> piece;
  std::optional<PiecewiseLti<N>> lti;
  // Why `lti` is absent, for the "not applicable" message of the exact propagator.
  std::string lti_absent_reason = "the system has no piecewise-constant-coefficient form";

  double t0 = 0.0;
  StateType x0{};
  OutputTimes times;                // output times, finite, non-decreasing (checked when set), each >= t0
  std::vector<double> breakpoints;  // kinks of f in t: every solver restarts there
  std::vector<Jump<N>> jumps;       // state increments; every solver restarts there
};

// The piece factory of a model written as f(x, t; mid) (and J(x, t; mid)): a time `mid` inside
// the piece selects its segment, and the factory binds mid = (a + b)/2.  `jac` may be nullptr
// (the model has no Jacobian).
template <int N, class Rhs, class Jac>
std::function<PieceFunctions<N>(double, double)> pieces_by_midpoint(Rhs rhs, Jac jac) {
  return [rhs, jac](double a, double b) {
    const double mid = 0.5 * (a + b);
    PieceFunctions<N> f;
    f.rhs = [rhs, mid](const State<N>& x, State<N>& dx, double t) { rhs(x, dx, t, mid); };
    if constexpr (!std::is_same_v<Jac, std::nullptr_t>)
      f.jacobian = [jac, mid](const State<N>& x, Jacobian<N>& J, double t, State<N>& dfdt) { jac(x, J, t, dfdt, mid); };
    else
      (void)jac;  // no Jacobian: captured for the one lambda both branches share
    return f;
  };
}

// The functions a solver uses on the piece [a, b]: the model's own piece functions, else its
// whole-line ones.
template <int N>
PieceFunctions<N> piece_functions(const Problem<N>& p, double a, double b) {
  if (p.piece) return p.piece(a, b);
  return {p.rhs, p.jacobian};
}

}  // namespace gyro
