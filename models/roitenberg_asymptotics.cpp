#include "gyrobench/models/roitenberg_asymptotics.hpp"

#include <cmath>

namespace gyro::roitenberg {

std::array<double, 2> rolling_fast(double k, double r, double m, double amp, double t) {
  return {-(k * r / (m * m)) * amp * std::sin(m * t), -(k / m) * amp * std::cos(m * t)};  // (4.4)
}

std::array<double, 2> short_acceleration_end(double s, double k, double dv, double g) {
  return {-s * dv / (2 * g), -k * dv / g};  // Roitenberg (5.8)
}

std::array<double, 2> short_acceleration_after_s0(double k, double r, double dv, double g, double tau) {
  const double q = std::sqrt(k * r);                                                                // (3.6) with s = 0
  return {std::sqrt(r / k) * (k * dv / g) * std::sin(q * tau), -(k * dv / g) * std::cos(q * tau)};  // (5.12)
}

double short_acceleration_beta_max(double k, double r, double dv, double g) {
  return std::sqrt(k * r) * dv / g;  // (5.13)
}

std::array<double, 4> fast_circulation(double k, double r, double v, double w, double g, double t) {
  const double kr = k * r, c = v * w / g;
  // Roitenberg (5.23), state order (α, β, γ, δ)
  return {-kr / (kr - w * w) * c * (1 - std::cos(w * t)), -kr / (kr - w * w) * c * std::sin(w * t),
          k * w / (kr - w * w) * c * (1 - std::cos(w * t)), k * w / (kr - w * w) * c * std::sin(w * t)};
}

std::array<double, 2> fast_circulation_moduli(double k, double r, double v, double w, double g, double t) {
  const double n = std::sqrt(k * r), sn = std::abs(std::sin(0.5 * w * t));
  return {2 * std::abs(n / w * n * v / g) * sn, 2 * std::abs(k * v / g) * sn};  // (5.28)
}

std::array<double, 4> reversal_state(double k, double v, double g) {
  return {0.0, 0.0, -2 * k * v / g, 0.0};  // (5.32)
}

double reversal_beta_max(double k, double r, double v, double g) {
  return 2 * std::sqrt(k * r) * v / g;  // (5.34)
}

}  // namespace gyro::roitenberg
