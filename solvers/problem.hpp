// The one interface between a model (a "system", in Boost.Odeint's sense) and the integrators.
//
// A Problem<N> is what a case hands to a solver: an ODE x' = f(x, t) on R^N, an initial state,
// the output times, and the instants where the right-hand side is not smooth (segment
// boundaries of a manoeuvre) or where the state jumps.  Optional extras let a solver do more:
//   * jacobian  — df/dx and df/dt, required by rosenbrock4;
//   * lti       — the same system written as piecewise-constant-coefficient x' = A x + G z,
//                 z' = F z (an exosystem generating constant, ramp and sinusoidal inputs),
//                 required by the exact propagator `expm`.
// Solvers know nothing about gyroscopes; models know nothing about steppers.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gyro {

template <int N>
using State = std::array<double, N>;

template <int N>
using Jacobian = Eigen::Matrix<double, N, N>;

// One interval [t_begin, t_end] on which the coefficients are constant:
//   x' = A x + G z,   z' = F z,   z(t_begin) = z0.
// z holds the input generators (1, t - t_begin, cos Ωτ, sin Ωτ, ...); b(t) = G z(t).
template <int N>
struct LtiSegment {
  double t_begin = 0.0;
  double t_end = 0.0;
  Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Zero();
  Eigen::MatrixXd G;   // N x p
  Eigen::MatrixXd F;   // p x p
  Eigen::VectorXd z0;  // p
  // Generators that share a scale when the propagator balances columns (a cos/sin pair must
  // keep one scale, else the rotation block of F is distorted).  Same size as z0; entries with
  // equal values form one group.
  std::vector<int> scale_group;
};

template <int N>
struct PiecewiseLti {
  std::vector<LtiSegment<N>> segments;  // contiguous, sorted, covering [t0, last output]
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
  std::function<void(const StateType& x, StateType& dxdt, double t)> rhs;
  // J = df/dx at (x, t) and dfdt = ∂f/∂t at (x, t).  Empty if the model cannot give them.
  std::function<void(const StateType& x, Jacobian<N>& J, double t, StateType& dfdt)> jacobian;
  std::optional<PiecewiseLti<N>> lti;
  // Why `lti` is absent, for the "not applicable" message of the exact propagator.
  std::string lti_absent_reason = "the system has no piecewise-constant-coefficient form";

  double t0 = 0.0;
  StateType x0{};
  std::vector<double> times;        // output times, non-decreasing, each >= t0
  std::vector<double> breakpoints;  // kinks of f in t: every solver restarts there
  std::vector<Jump<N>> jumps;       // state increments; every solver restarts there
};

// The midpoint of the piece [a, b] (between restart instants) that a solver on this thread is
// integrating, NaN outside a solve.  A model with piecewise inputs evaluates the segment that
// contains it: a Runge–Kutta stage at t = b must see the segment that ends at b, not the next one
// (else every segment boundary costs an O(h) error and the method's order drops to 1).  Set by
// every solver (solvers/timeline.hpp); thread-local, so a model holds no state of the solve and
// one Problem may be solved on several threads at once.
double current_piece_midpoint();

struct SolverOptions {
  double rtol = 1e-10;
  double atol = 1e-14;
  double dt = 0.0;          // fixed-step solvers: step size (required > 0)
  double dt_initial = 0.0;  // adaptive solvers: first trial step; 0 means "choose"
  // Bound on accepted + rejected steps of one solve: 70x the most any verification run takes
  // (13,643, rosenbrock4 on r4-rolling), and reached in about a second (~1-2 us a step on the
  // gyroframe), so a hopeless tolerance fails fast instead of hanging.
  long max_steps = 1'000'000;
};

struct Counters {
  long rhs_evals = 0;
  long jacobian_evals = 0;
  long steps_accepted = 0;
  long steps_rejected = 0;
  long matrix_exponentials = 0;
};

enum class SolveStatus { ok, not_applicable, failed };

template <int N>
struct SolveResult {
  SolveStatus status = SolveStatus::ok;
  std::string message;  // reason when not ok
  std::vector<State<N>> states;  // one per output time
  Counters counters;
};

// Thrown for invalid options (bad dt, tolerance out of range): a usage error, not a failure of
// the method.
class SolverUsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace gyro
