#include "gyrobench/models/roitenberg_closed_forms.hpp"

#include <cmath>

namespace gyro::roitenberg {

using cd = std::complex<double>;
static constexpr cd I{0.0, 1.0};

Damping damping_regime(double s, double kr) {
  const double disc = kr - 0.25 * s * s;
  if (disc > 0) return Damping::under;
  if (disc < 0) return Damping::over;
  return Damping::critical;
}

double q_of(double s, double kr) {
  const double disc = kr - 0.25 * s * s;
  if (!(disc > 0)) throw ClosedFormDomainError("q = sqrt(kr - s^2/4) of (3.6) needs kr > s^2/4 (under-damped)");
  return std::sqrt(disc);  // Roitenberg (3.6)
}

State4 speed_deviation(const VerticalParams& p, double psi, double v) {
  const double kr = p.k * p.r;
  const double c = p.U * std::cos(p.phi);
  const double east = c * std::cos(psi);
  const double north = c * std::sin(psi) + v / p.R;  // (3.8) adds v/R to U cos φ sin ψ
  State4 x{};
  x[ALPHA] = -(p.s / kr) * east;  // Roitenberg (3.7)
  x[DELTA] = (1.0 / p.r) * east;
  x[BETA] = -(p.s / kr) * north;  // (3.7), (3.8)
  x[GAMMA] = -(1.0 / p.r) * north;
  return x;
}

namespace {

// e^{-st/2} C(t) and e^{-st/2} S(t), with C = cos qt, cosh q~t or 1 and S = sin(qt)/q,
// sinh(q~t)/q~ or t, for the three damping regimes of x'' + s x' + kr x = 0.
struct Modes {
  double c, sn;
};

Modes modes(double s, double kr, double t) {
  const double disc = kr - 0.25 * s * s;
  const double h = -0.5 * s * t;
  if (disc > 0) {
    const double q = std::sqrt(disc);  // (3.6)
    const double e = std::exp(h);
    return {e * std::cos(q * t), e * std::sin(q * t) / q};
  }
  if (disc == 0) {
    const double e = std::exp(h);
    return {e, e * t};
  }
  // Over-damped: write the hyperbolic functions as exponentials so that large t neither
  // overflows cosh nor cancels in sinh (expm1 keeps sinh(q~t)/q~ accurate as q~ → 0).
  const double qt = std::sqrt(-disc);
  const double grow = std::exp(h + qt * t);  // e^{(q~ - s/2)t}, q~ < s/2 so it decays
  const double ratio = std::exp(-2 * qt * t);
  return {0.5 * grow * (1 + ratio), grow * (-std::expm1(-2 * qt * t)) / (2 * qt)};
}

}  // namespace

template <class T>
std::array<T, 2> damped_pair(T a0, T d0, double s, double k, double r, double t) {
  const Modes m = modes(s, k * r, t);
  // Roitenberg (3.4) about the equilibrium:
  //   a = e^{-st/2} { a0 cos qt + [ (r/q) d0 + (s/2q) a0 ] sin qt }
  //   d = e^{-st/2} { d0 cos qt − [ (s/2q) d0 + (k/q) a0 ] sin qt }
  const T a = a0 * m.c + (r * d0 + 0.5 * s * a0) * m.sn;
  const T d = d0 * m.c - (0.5 * s * d0 + k * a0) * m.sn;
  return {a, d};
}

template std::array<double, 2> damped_pair<double>(double, double, double, double, double, double);
template std::array<cd, 2> damped_pair<cd>(cd, cd, double, double, double, double);

namespace {

// Free motion of (3.2)–(3.3) (v = ω = 0 in (2.12)) from the deviation x0 − equilibrium.
State4 free_motion(const VerticalParams& p, const State4& dev, double t) {
  State4 x{};
  // α–δ: (3.2) about (3.7).
  const auto ad = damped_pair<double>(dev[ALPHA], dev[DELTA], p.s, p.k, p.r, t);
  // β–γ: (3.3) maps onto the α–δ form with a = β, d = −γ; (3.5) is the result.
  const auto bg = damped_pair<double>(dev[BETA], -dev[GAMMA], p.s, p.k, p.r, t);
  x[ALPHA] = ad[0];
  x[DELTA] = ad[1];
  x[BETA] = bg[0];
  x[GAMMA] = -bg[1];
  return x;
}

State4 minus(const State4& a, const State4& b) {
  State4 c;
  for (int i = 0; i < 4; ++i) c[i] = a[i] - b[i];
  return c;
}

State4 plus(const State4& a, const State4& b) {
  State4 c;
  for (int i = 0; i < 4; ++i) c[i] = a[i] + b[i];
  return c;
}

}  // namespace

State4 fixed_base_solution(const VerticalParams& p, double psi, double v, const State4& x0, double t) {
  const State4 eq = speed_deviation(p, psi, v);  // (3.7)/(3.8)
  return plus(eq, free_motion(p, minus(x0, eq), t));
}

std::array<double, 2> rolling_particular(double s, double k, double r, double m, double amp, double t) {
  const double kr = k * r;
  // (4.3)'s m⁴ + m²(s² − 2kr) + k²r², written (m² − kr)² + m² s² so that it does not cancel
  // near the free frequency (the expanded sum is 0 or negative in rounding at a relative
  // detuning of 1e-9 with s = 0, although its true value is positive).
  const double den = (m * m - kr) * (m * m - kr) + m * m * s * s;
  if (!(den > 0)) throw ClosedFormDomainError("(4.3): denominator vanishes (m^2 = kr, s = 0)");
  const double sn = std::sin(m * t), cs = std::cos(m * t);
  const double alpha = (kr * kr - m * m * kr) / den * amp * sn - m * s * kr / den * amp * cs;
  // Corrected coefficient of cos mt: m k² r − m³ k (the text prints m k² r − m² k).
  const double delta = m * m * s * k / den * amp * sn + (m * k * k * r - m * m * m * k) / den * amp * cs;
  return {alpha, delta};
}

std::array<double, 2> rolling_particular_as_printed(double s, double k, double r, double m, double amp, double t) {
  const double kr = k * r;
  const double den = (m * m - kr) * (m * m - kr) + m * m * s * s;  // (4.3), as above
  if (!(den > 0)) throw ClosedFormDomainError("(4.3): denominator vanishes (m^2 = kr, s = 0)");
  const double sn = std::sin(m * t), cs = std::cos(m * t);
  const double alpha = (kr * kr - m * m * kr) / den * amp * sn - m * s * kr / den * amp * cs;
  const double delta = m * m * s * k / den * amp * sn + (m * k * k * r - m * m * k) / den * amp * cs;
  return {alpha, delta};
}

State4 rolling_solution(const VerticalParams& p, double psi, double v, double m, double amp, const State4& x0,
                        double t) {
  const State4 eq = speed_deviation(p, psi, v);
  auto forced = [&](double tt) {
    State4 f{};
    const auto ad = rolling_particular(p.s, p.k, p.r, m, amp, tt);
    f[ALPHA] = ad[0];
    f[DELTA] = ad[1];
    return f;
  };
  const State4 dev0 = minus(minus(x0, eq), forced(0.0));
  return plus(plus(eq, forced(t)), free_motion(p, dev0, t));
}

std::array<double, 2> acceleration_from_rest(double s, double k, double r, double j, double g, double t) {
  const double q = q_of(s, k * r);
  const double e = std::exp(-0.5 * s * t);
  // Roitenberg (5.5)
  const double beta = -e * ((s / (2 * q)) * (j / g) * std::sin(q * t) + (j / g) * std::cos(q * t)) + j / g;
  const double gamma = -e * (k / q) * (j / g) * std::sin(q * t);
  return {beta, gamma};
}

State4 acceleration_solution(const VerticalParams& p, double j, const State4& x0, double t) {
  // (5.2): equilibrium β* = j/g, γ* = 0; (5.3): α* = δ* = 0.
  State4 eq{};
  eq[BETA] = j / p.g;
  return plus(eq, free_motion(p, minus(x0, eq), t));
}

std::array<double, 5> characteristic_polynomial(double s, double kr, double w) {
  // Roitenberg (5.15)
  return {1.0, 2 * s, 2 * (kr + w * w) + s * s, 2 * s * (kr + w * w), (kr - w * w) * (kr - w * w) + w * w * s * s};
}

double hurwitz_expression(const std::array<double, 5>& a) {
  return a[1] * a[2] * a[3] - a[0] * a[3] * a[3] - a[1] * a[1] * a[4];  // (5.17)
}

double hurwitz_closed_form(double s, double kr, double w) {
  return 4 * s * s * kr * (4 * w * w + s * s);  // (5.18) times 4s²
}

State4 circulation_particular(double s, double k, double r, double v, double w, double g) {
  const double kr = k * r;
  const double den = (kr - w * w) * (kr - w * w) + s * s * w * w;  // (5.36)
  if (!(den > 0)) throw ClosedFormDomainError("(5.36): no steady solution at omega^2 = kr with s = 0 (resonance)");
  const double c = v * w / g;  // vω/g (the text prints rω/g in β and γ)
  State4 x{};
  x[ALPHA] = -kr * (kr - w * w) / den * c;
  x[BETA] = s * kr * w / den * c;
  x[GAMMA] = k * w * (kr - w * w) / den * c;
  x[DELTA] = -s * k * w * w / den * c;
  return x;
}

State4 circulation_resonance(double s, double k, double r, double v, double w, double g) {
  if (s == 0) throw ClosedFormDomainError("(5.37) needs s != 0");
  (void)r;
  State4 x{};
  x[ALPHA] = 0;  // Roitenberg (5.37)
  x[GAMMA] = 0;
  x[BETA] = (k * r / s) * (v / g);
  x[DELTA] = -(k / s) * (v * w / g);  // the text prints rω/g for vω/g
  return x;
}

State4 circulation_from_rest_s0(double k, double r, double v, double w, double g, double t) {
  const double kr = k * r;
  if (kr == w * w) throw ClosedFormDomainError("(5.20) needs omega^2 != kr");
  const double n = std::sqrt(kr);
  const double c = v * w / g;
  const double sp = std::sin((w + n) * t), sm = std::sin((w - n) * t);
  const double cp = std::cos((w + n) * t), cm = std::cos((w - n) * t);
  State4 x{};
  // Roitenberg (5.20)
  x[BETA] = -0.5 * n / (n + w) * c * sp - 0.5 * n / (n - w) * c * sm;
  x[ALPHA] = 0.5 * n / (n + w) * c * cp + 0.5 * n / (n - w) * c * cm - kr / (kr - w * w) * c;
  x[GAMMA] = 0.5 * k / (n + w) * c * cp - 0.5 * k / (n - w) * c * cm + k * w / (kr - w * w) * c;
  x[DELTA] = -0.5 * k / (n + w) * c * sp + 0.5 * k / (n - w) * c * sm;
  return x;
}

State4 circulation_solution(const VerticalParams& p, double v, double w, const State4& x0, double t) {
  const State4 xp = circulation_particular(p.s, p.k, p.r, v, w, p.g);  // (5.36)
  const State4 dev = minus(x0, xp);
  const cd w0{dev[ALPHA], dev[BETA]}, th0{dev[GAMMA], dev[DELTA]};
  const auto ad = damped_pair<cd>(w0, -I * th0, p.s, p.k, p.r, t);
  const cd rot = std::exp(-I * w * t);
  const cd wt = ad[0] * rot, tht = I * ad[1] * rot;
  State4 x = xp;
  x[ALPHA] += wt.real();
  x[BETA] += wt.imag();
  x[GAMMA] += tht.real();
  x[DELTA] += tht.imag();
  return x;
}

}  // namespace gyro::roitenberg
