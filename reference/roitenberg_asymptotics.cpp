#include "roitenberg_asymptotics.hpp"

#include <cmath>

namespace gyro::roitenberg {

std::array<double, 2> rolling_fast(double k, double r, double m, double amp, double t) {
  return {-(k * r / (m * m)) * amp * std::sin(m * t), -(k / m) * amp * std::cos(m * t)};  // (4.4)
}

}  // namespace gyro::roitenberg
