#include "gyrobench/models/ballistic.hpp"

#include <boost/math/tools/minima.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gyro::roitenberg {

double ballistic_a(const Ballistic& p) { return (p.k * p.r - p.nu * p.nu) / (p.r * p.g); }  // (7.17)
double ballistic_b(const Ballistic& p) { return p.s * p.nu * p.nu / (p.k * p.r * p.g); }    // (7.17)

WorstCase worst_case(const Ballistic& p) {
  const double kr = p.k * p.r, nu2 = p.nu * p.nu;
  const double disc = kr - 0.25 * p.s * p.s;  // q² (3.6)
  // kr = s²/4 within rounding is the aperiodic limit q = 0, taken as the limit of the formulas.
  if (!(disc >= -4 * std::numeric_limits<double>::epsilon() * kr))
    throw ClosedFormDomainError("the worst-case analysis (7.20)-(7.38) needs kr >= s^2/4 (q real)");
  WorstCase w;
  const double a = ballistic_a(p), b = ballistic_b(p);
  w.q = disc > 0 ? std::sqrt(disc) : 0.0;  // (3.6)
  // (7.20) with both sides multiplied by q A > 0: q A = M, 2 q A sin ε = h, A cos ε = −b.
  const double M = std::sqrt(b * b * kr + a * p.r * (a * p.r + b * p.s)), h = 2 * a * p.r + b * p.s;
  w.A = w.q > 0 ? M / w.q : std::numeric_limits<double>::infinity();  // (7.20)
  w.sin_eps = h / (2 * M);                                            // (7.20)
  w.cos_eps = -b * w.q / M;                                           // (7.20), < 0 by (7.32)
  // ε − π/2 turns (cos ε, sin ε) into (sin ε, −cos ε): δε = atan2(b q, h/2), and ε = π/2 + δε
  // lies in (π/2, 3π/2) for b > 0, as (7.32) requires.
  const double d_eps = std::atan2(b * w.q, 0.5 * h);
  w.eps = std::numbers::pi / 2 + d_eps;
  // (7.39): sin ε = [2(kr/ν² − 1) + s²/kr] / [2 sqrt((1 − kr/ν²)² + s²/ν²)]
  w.sin_eps_739 =
      (2 * (kr / nu2 - 1) + p.s * p.s / kr) / (2 * std::sqrt((1 - kr / nu2) * (1 - kr / nu2) + p.s * p.s / nu2));
  w.lambda = std::atan2(p.s / (2 * std::sqrt(kr)), w.q / std::sqrt(kr));  // (7.23), tg λ = s/(2q)
  // (π − ε − λ)/q = (δλ − δε)/q with δλ = π/2 − λ = atan2(q, s/2): no cancellation of nearly
  // equal angles near the aperiodic limit, and as q → 0 (atan2(x q, y)/q → x/y) its limit
  // 2/s − 2b/h, so that every quantity below is continuous up to and at q = 0.
  double rate = 0;
  if (w.q > 0) {
    rate = (std::atan2(w.q, 0.5 * p.s) - d_eps) / w.q;
  } else {
    if (!(h > 0 && p.s > 0)) throw ClosedFormDomainError("the aperiodic limit of (7.38) needs s > 0 and 2ar + bs > 0");
    rate = 2 / p.s - 2 * b / h;
  }
  const double x = std::numbers::pi * p.s / (2 * w.q);                              // π tg λ, +inf at q = 0
  w.D = std::exp(-x);                                                               // (7.34)
  w.f1 = std::sqrt((nu2 / kr) * (1 - kr / nu2) * (1 - kr / nu2) + p.s * p.s / kr);  // (7.38)
  w.f2 = std::exp(-rate * 0.5 * p.s);   // (7.38): (π − ε − λ) tg λ = rate · s/2
  w.B = w.f1 * w.f2 / -std::expm1(-x);  // (7.38), 1 − D kept accurate for small s
  w.A_cos_lambda_736 = std::sqrt((nu2 - kr) * (nu2 - kr) / kr + p.s * p.s * nu2 / kr) / p.g;  // (7.36)
  w.C1 = w.f1 * w.f2;                                                                         // (8.14)
  w.C0 = p.s * p.nu / kr;                                                                     // (8.7)
  w.t1 = rate;  // (8.11): (π − (λ + ε))/q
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

double brent_min(const std::function<double(double)>& f, double lo, double hi) {
  const int bits = std::numeric_limits<double>::digits / 2;
  std::uintmax_t max_iter = 200;  // Brent needs ~50 here; a cap, so that no f can hang it
  const auto r = boost::math::tools::brent_find_minima(f, lo, hi, bits, max_iter);
  if (max_iter >= 200) throw InternalError("brent_min: no convergence in 200 iterations");
  return r.first;
}

double reversal_sigma(const WorstCase& w, int n) {
  // (7.28): (nπ − ε − λ)/q = (n − 1)π/q + (π − ε − λ)/q, the second term as t1 (no cancellation).
  return n == 1 ? w.t1 : (n - 1) * std::numbers::pi / w.q + w.t1;
}

}  // namespace gyro::roitenberg
