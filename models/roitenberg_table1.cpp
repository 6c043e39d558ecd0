#include "gyrobench/models/roitenberg_table1.hpp"

#include "gyrobench/models/ballistic.hpp"

#include <cmath>

namespace gyro::roitenberg {

// The computed row at kr/ν² = x, s/ν = sn (units of ν: set ν = 1, g = 1).
std::vector<double> table1_row(double x, double sn) {
  const double root = std::sqrt(x);
  const Ballistic b{sn, root, root, 1.0, 1.0};
  const WorstCase w = worst_case(b);
  return {x, w.q, w.lambda, std::tan(w.lambda), w.sin_eps_739, w.eps, w.D, 1 / (1 - w.D), w.f2, w.f1, w.B, w.C1, w.C0};
}

}  // namespace gyro::roitenberg
