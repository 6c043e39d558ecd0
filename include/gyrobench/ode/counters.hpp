// The work of one solve, counted by the solver: one vocabulary for every solver, the verification
// rows, the benchmarks and the stored results.
#pragma once

namespace gyro {

struct Counters {
  long rhs_evals = 0;
  long jacobian_evals = 0;
  long steps_accepted = 0;
  long steps_rejected = 0;
  long matrix_exponentials = 0;
};

}  // namespace gyro
