// A second-order jet in one variable (value, first and second derivative), for exact time
// derivatives of kinematic expressions without finite differences.
#pragma once

#include <cmath>

namespace gyro {

struct Jet {
  double v = 0, d = 0, dd = 0;
};

inline Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline Jet operator-(Jet a) { return {-a.v, -a.d, -a.dd}; }
inline Jet operator*(Jet a, Jet b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2 * a.d * b.d + a.v * b.dd};
}
inline Jet operator*(double k, Jet a) { return {k * a.v, k * a.d, k * a.dd}; }
inline Jet operator+(double k, Jet a) { return {k + a.v, a.d, a.dd}; }
inline Jet chain(Jet a, double f, double f1, double f2) { return {f, f1 * a.d, f2 * a.d * a.d + f1 * a.dd}; }
inline Jet inv(Jet a) {
  const double r = 1 / a.v;
  return chain(a, r, -r * r, 2 * r * r * r);
}
inline Jet operator/(Jet a, Jet b) { return a * inv(b); }
inline Jet sin(Jet a) { return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v)); }
inline Jet cos(Jet a) { return chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v)); }
inline Jet sqrt(Jet a) {
  const double r = std::sqrt(a.v);
  return chain(a, r, 0.5 / r, -0.25 / (r * a.v));
}
inline Jet pow_m(Jet a, double p) {  // a^p
  return chain(a, std::pow(a.v, p), p * std::pow(a.v, p - 1), p * (p - 1) * std::pow(a.v, p - 2));
}
// atan2(y, x) with its derivatives: θ' = (x y' − y x')/(x² + y²), and θ'' from that quotient.
inline Jet atan2(Jet y, Jet x) {
  const double r2 = x.v * x.v + y.v * y.v;
  const double n1 = x.v * y.d - y.v * x.d;     // x y' − y x'
  const double n1d = x.v * y.dd - y.v * x.dd;  // its derivative (x' y' terms cancel)
  const double r2d = 2 * (x.v * x.d + y.v * y.d);
  return {std::atan2(y.v, x.v), n1 / r2, n1d / r2 - n1 * r2d / (r2 * r2)};
}

}  // namespace gyro
