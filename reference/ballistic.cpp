#include "ballistic.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gyro::roitenberg {

double ballistic_a(const Ballistic& p) { return (p.k * p.r - p.nu * p.nu) / (p.r * p.g); }  // (7.17)
double ballistic_b(const Ballistic& p) { return p.s * p.nu * p.nu / (p.k * p.r * p.g); }    // (7.17)

WorstCase worst_case(const Ballistic& p) {
  const double kr = p.k * p.r, nu2 = p.nu * p.nu;
  if (!(kr > 0.25 * p.s * p.s))
    throw std::domain_error("the worst-case analysis (7.20)-(7.38) needs kr > s^2/4 (q real)");
  WorstCase w;
  const double a = ballistic_a(p), b = ballistic_b(p);
  w.q = std::sqrt(kr - 0.25 * p.s * p.s);                                // (3.6)
  w.A = std::sqrt(b * b * kr + a * p.r * (a * p.r + b * p.s)) / w.q;     // (7.20)
  w.sin_eps = (2 * a * p.r + b * p.s) / (2 * w.q * w.A);                 // (7.20)
  w.cos_eps = -b / w.A;                                                  // (7.20), < 0 by (7.32)
  w.eps = std::atan2(w.sin_eps, w.cos_eps);
  if (w.eps < 0) w.eps += 2 * std::numbers::pi;
  // (7.39): sin ε = [2(kr/ν² − 1) + s²/kr] / [2 sqrt((1 − kr/ν²)² + s²/ν²)]
  w.sin_eps_739 = (2 * (kr / nu2 - 1) + p.s * p.s / kr) /
                  (2 * std::sqrt((1 - kr / nu2) * (1 - kr / nu2) + p.s * p.s / nu2));
  w.lambda = std::atan2(p.s / (2 * std::sqrt(kr)), w.q / std::sqrt(kr));  // (7.23)
  w.D = std::exp(-std::numbers::pi * p.s / (2 * w.q));                    // (7.34)
  w.f1 = std::sqrt((nu2 / kr) * (1 - kr / nu2) * (1 - kr / nu2) + p.s * p.s / kr);  // (7.38)
  w.f2 = std::exp(-(std::numbers::pi - w.eps - w.lambda) * std::tan(w.lambda));    // (7.38)
  w.B = w.f1 * w.f2 / (1 - w.D);                                                     // (7.38)
  w.A_cos_lambda_736 = std::sqrt((nu2 - kr) * (nu2 - kr) / kr + p.s * p.s * nu2 / kr) / p.g;  // (7.36)
  w.C1 = w.f1 * w.f2;                                                    // (8.14)
  w.C0 = p.s * p.nu / kr;                                                // (8.7)
  w.t1 = (std::numbers::pi - (w.lambda + w.eps)) / w.q;                 // (8.11)
  return w;
}

double worst_case_deviation(const Ballistic& p, double vm) {
  return 2 * worst_case(p).B * vm * p.nu / p.g;  // (7.37), 1/sqrt(gR) = ν/g
}

cplx kernel_W(const Ballistic& p, double sigma) {
  if (sigma < 0) return 0.0;
  const double a = ballistic_a(p), b = ballistic_b(p);
  const double q = std::sqrt(p.k * p.r - 0.25 * p.s * p.s);
  const double e = std::exp(-0.5 * p.s * sigma);
  // (7.19), first line: b cos qσ + (2ar + bs)/(2q) sin qσ
  return e * (b * std::cos(q * sigma) + (2 * a * p.r + b * p.s) / (2 * q) * std::sin(q * sigma));
}

cplx kernel_Theta(const Ballistic& p, double sigma) {
  if (sigma < 0) return 0.0;
  const double a = ballistic_a(p), b = ballistic_b(p);
  const double q = std::sqrt(p.k * p.r - 0.25 * p.s * p.s);
  const double e = std::exp(-0.5 * p.s * sigma);
  // (7.19), second line: i [a cos qσ − (as + 2bk)/(2q) sin qσ]
  return cplx{0, 1} * e * (a * std::cos(q * sigma) - (a * p.s + 2 * b * p.k) / (2 * q) * std::sin(q * sigma));
}

double reversal_sigma(const WorstCase& w, int n) {
  return (n * std::numbers::pi - w.eps - w.lambda) / w.q;  // (7.28)
}

}  // namespace gyro::roitenberg
