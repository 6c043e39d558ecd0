// One sample of a Monte Carlo sweep over a case's seeds (gyrobench sweep monte-carlo): the case
// built with seed = index + 1 and solved by one solver under verify's settings — adaptive at
// rtol kAdaptiveRtol with atol = rtol × the state's scale, fixed step at the finest rung of the
// order ladder, exact as it is — and its relative linf error against the case's reference.
// The sweep and its benchmark (mc/sample) run this one function.
#pragma once

#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"

namespace gyro {

// Verify's settings for one solve of `run` by `solver`: adaptive at rtol kAdaptiveRtol with atol =
// rtol × the state's scale, fixed step at the finest rung of the order ladder, exact as it is.
SolverOptions sample_options(const CaseRun& run, const SolverInfo& solver);

// Throws CaseInputError if the case has no 'seed' parameter.  A solver that does not apply or
// fails is the result's status and message.
ErrorRun monte_carlo_sample(const Case& c, const Solver& solver, long index);

}  // namespace gyro
