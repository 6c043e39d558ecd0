// The limit of the exact propagator on a problem: the work no implementation of it can skip.
//
// On a piecewise-LTI problem of two complex equations (every segment carries its complex form) it
// is each segment's coefficients built (the problem's own PiecewiseLti::at) and read as two
// complex equations, and the closed-form step for every distinct step length the propagator
// takes on it (to each output inside it, the output spacing, to its end), and one bare product
// per step on fixed-capacity types: x <- Φ x + c where the segment's inputs are constant, and
// x <- Φ x + Γ z, z <- Ψ z where they ramp or rotate (the generators z are the inputs' own state:
// no exact step of a rotating input can skip carrying them).  A step is taken to every output
// and to every segment's end (the state crosses each segment: on a recorded track of 10^6
// samples and 10^3 outputs that is 10^6 products, not 10^3).  It does less than any solve: no
// time line walked, no segment or step looked up per output, no result beyond the states.  Its
// parts are the propagator's own (the closed form stays private to this layer), so the limit
// moves with them.
#pragma once

#include "gyrobench/ode/problem.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace gyro {

struct ExpmLimit {
  const PiecewiseLti<4>* lti = nullptr;  // the problem's: it outlives the limit
  std::vector<std::size_t> first_step;   // steps of segment i: step_h[first_step[i] .. first_step[i + 1])
  std::vector<double> step_h;
  std::vector<std::size_t> outputs_in;  // outputs inside segment i
  std::vector<std::size_t> steps_in;    // steps the solve takes in segment i (one product each)
  std::size_t outputs = 0;
};

// Throws std::logic_error when the problem has no piecewise-LTI form or a segment carries no
// complex form.
ExpmLimit expm_limit(const Problem<4>& p);

// The limit's work once, the state at each output stored in out[0 .. w.outputs); returns a
// checksum of every step (it keeps the work from being optimised away).
double run_expm_limit(const ExpmLimit& w, std::array<double, 4>* out);

}  // namespace gyro
