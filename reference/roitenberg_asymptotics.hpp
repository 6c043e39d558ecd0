// Roitenberg (1943): the printed approximations, valid in a limit.  The harness measures their
// error against the exact solution of the model and how fast it shrinks with the small
// parameter; nothing here is taken as true.
#pragma once

#include <array>

namespace gyro::roitenberg {

// (4.4): the forced rolling response (4.3) for m ≫ k, r, s:
//   α = −(kr/m²)(ϑ/g) sin mt,   δ = −(k/m)(ϑ/g) cos mt.   Returns (α, δ).
std::array<double, 2> rolling_fast(double k, double r, double m, double amp, double t);

}  // namespace gyro::roitenberg
