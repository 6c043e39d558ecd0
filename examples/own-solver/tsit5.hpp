// Tsitouras' 5(4) Runge–Kutta pair (Ch. Tsitouras, "Runge–Kutta pairs of order 5(4) satisfying
// only the first column simplifying assumption", Comput. Math. Appl. 62 (2011) 770–775), as a
// gyrobench solver: adaptive, FSAL, output times hit exactly.
#pragma once

#include <gyrobench/solvers/solvers.hpp>

namespace own {

gyro::Solver make_tsit5_solver();

}  // namespace own
