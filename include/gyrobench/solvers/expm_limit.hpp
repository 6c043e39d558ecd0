// The limit of the exact propagator on a problem: the work no implementation of it can skip.
//
// On a piecewise-LTI problem of two complex equations (every segment carries its complex form) it
// is each segment's coefficients built (the problem's own PiecewiseLti::at) and read as two
// complex equations, and the closed-form step for every distinct step length the propagator
// takes on it (to each output inside it, the output spacing, to its end); the benchmarks add one
// bare x <- Φ x + c product per output (benchmarks/expm_limit.hpp).  It does less than any solve:
// no generators carried, no result beyond the states.  Its parts are the propagator's own
// (the closed form stays private to this layer), so the limit moves with them.
#pragma once

#include "gyrobench/ode/problem.hpp"

#include <Eigen/Dense>

#include <cstddef>
#include <vector>

namespace gyro {

struct ExpmLimit {
  const PiecewiseLti<4>* lti = nullptr;  // the problem's: it outlives the limit
  std::vector<std::size_t> first_step;   // steps of segment i: step_h[first_step[i] .. first_step[i + 1])
  std::vector<double> step_h;
  std::size_t outputs = 0;
};

// Throws std::logic_error when the problem has no piecewise-LTI form or a segment carries no
// complex form.
ExpmLimit expm_limit(const Problem<4>& p);

// The segments' work once: a checksum of every step (it keeps the work from being optimised
// away), and the last step's Φ and input vector for the caller's per-output products.
struct LimitSteps {
  double sink = 0;
  Eigen::Matrix4d Phi = Eigen::Matrix4d::Identity();
  Eigen::Vector4d c = Eigen::Vector4d::Zero();
};
LimitSteps run_limit_steps(const ExpmLimit& w);

}  // namespace gyro
