// The closed-form step of a segment that is two complex equations (see the header for the
// formulas, their sources and their accuracy).
#include "closed_form_step.hpp"

#include <cmath>

namespace gyro {

namespace {

using cd = std::complex<double>;
using Elem = AlgebraElement;

// (a I + b N)(c I + e N) with N² = d I.
inline Elem mul(const Elem& x, const Elem& y, cd d) { return {x.a * y.a + x.b * y.b * d, x.a * y.b + x.b * y.a}; }

// 1/n!, n = 0..24.
constexpr std::array<double, 25> kInvFactorial = [] {
  std::array<double, 25> f{};
  double v = 1;
  for (int n = 0; n < 25; ++n) {
    if (n > 0) v /= n;
    f[static_cast<std::size_t>(n)] = v;
  }
  return f;
}();

using C2 = ClosedFormSegment::C2;

// (a I + b N) v with N = h N0, given N0 v.
inline C2 apply(const Elem& e, double h, const C2& v, const C2& Nv) {
  const cd bh = e.b * h;
  return {e.a * v[0] + bh * Nv[0], e.a * v[1] + bh * Nv[1]};
}

inline void realify_into(const C2& u, ClosedFormGamma& G, int col) {
  G(0, col) += u[0].real();
  G(1, col) += u[0].imag();
  G(2, col) += u[1].real();
  G(3, col) += u[1].imag();
}

}  // namespace

PhiFunctions phi_functions(cd mu, cd d) {
  // |μ| + |d|^½ without hypot's care for overflow (the step's norm is below 1e12 here).
  const double r = std::sqrt(std::norm(mu)) + std::sqrt(std::sqrt(std::norm(d)));
  int s = 0;
  if (r > 0.5) s = std::ilogb(r) + 2;  // r 2^-s <= 1/2
  const double f = std::ldexp(1.0, -s);
  const Elem z{mu * f, cd(f)};
  const double rs = r * f;
  // Terms of φ2 = Σ z^n/(n+2)! until rs^n/(n+2)! < 1e-17 (at rs = 1/2: 14 terms).
  int K = 0;
  for (double term = 0.5; term >= 1e-17 && K < 22; term *= rs / (K + 2)) ++K;
  // Horner in the algebra; z's N-part f is real, so a product by z is three complex products.
  const cd fd = f * d;
  Elem p2{cd(kInvFactorial[static_cast<std::size_t>(K + 2)]), cd(0)};
  for (int n = K - 1; n >= 0; --n) {
    const cd a = p2.a * z.a + p2.b * fd + kInvFactorial[static_cast<std::size_t>(n + 2)];
    p2.b = f * p2.a + p2.b * z.a;
    p2.a = a;
  }
  Elem p1 = mul(z, p2, d);
  p1.a += 1.0;
  Elem p0 = mul(z, p1, d);
  p0.a += 1.0;
  for (int i = 0; i < s; ++i) {
    Elem n2 = mul(p0, p2, d);
    n2 = {0.25 * (n2.a + p1.a + p2.a), 0.25 * (n2.b + p1.b + p2.b)};
    Elem n1 = mul(Elem{p0.a + 1.0, p0.b}, p1, d);
    n1 = {0.5 * n1.a, 0.5 * n1.b};
    p0 = mul(p0, p0, d);
    p1 = n1;
    p2 = n2;
  }
  return {p0, p1, p2};
}

bool closed_form(const LtiSegment<4>& s, ClosedFormSegment& c) {
  if (!s.complex) return false;
  const ComplexLtiSegment& cs = *s.complex;
  const Eigen::Index p = s.z0.size();
  if (cs.p != p || s.G.rows() != 4 || s.G.cols() != p || s.F.rows() != p || s.F.cols() != p || p > kMaxLtiGenerators)
    return false;
  const auto& C = cs.C;
  c.half_trace = 0.5 * (C[0][0] + C[1][1]);
  c.n00 = 0.5 * (C[0][0] - C[1][1]);
  c.n01 = C[0][1];
  c.n10 = C[1][0];
  // N0² = (n00² + n01 n10) I, n00 = −n11: no cancellation between the diagonal and the trace.
  c.d0 = c.n00 * c.n00 + c.n01 * c.n10;
  c.p = static_cast<int>(p);
  using Kind = ComplexLtiSegment::Kind;
  for (Eigen::Index i = 0; i < p; ++i) {
    const auto& in = cs.gen[static_cast<std::size_t>(i)];
    auto& g = c.gen[static_cast<std::size_t>(i)];
    g.g = in.column;
    g.Ng = {c.n00 * g.g[0] + c.n01 * g.g[1], c.n10 * g.g[0] - c.n00 * g.g[1]};
    g.partner = in.kind == Kind::constant ? -1 : in.partner;
    g.slope = in.kind == Kind::ramp ? in.rate : 0.0;
    g.W = in.kind == Kind::rotation_cos || in.kind == Kind::rotation_sin ? in.rate : 0.0;
    g.kind = in.kind == Kind::constant       ? ClosedFormSegment::Kind::constant
             : in.kind == Kind::ramp         ? ClosedFormSegment::Kind::ramp
             : in.kind == Kind::rotation_cos ? ClosedFormSegment::Kind::rotation_cos
                                             : ClosedFormSegment::Kind::rotation_sin;
  }
  // A generator is used when its column is not zero or a used one reads it (a ramp its constant,
  // a rotation its other half); the inputs are constant when every used one is.
  for (Eigen::Index i = 0; i < p; ++i) {
    const auto& col = cs.gen[static_cast<std::size_t>(i)].column;
    c.gen[static_cast<std::size_t>(i)].used = col[0] != 0.0 || col[1] != 0.0;
  }
  for (int pass = 0; pass < 2; ++pass)  // a read is at most two deep: a ramp's constant, a rotation's half
    for (Eigen::Index i = 0; i < p; ++i) {
      const auto& g = c.gen[static_cast<std::size_t>(i)];
      if (g.used && g.partner >= 0) c.gen[static_cast<std::size_t>(g.partner)].used = true;
    }
  c.constant_inputs = true;
  c.q = 0;
  const cd I(0, 1);
  for (Eigen::Index i = 0; i < p; ++i) {
    auto& g = c.gen[static_cast<std::size_t>(i)];
    g.index = g.used ? c.q++ : -1;
    if (g.used && g.kind != ClosedFormSegment::Kind::constant) c.constant_inputs = false;
    if (g.kind == ClosedFormSegment::Kind::rotation_cos) {
      const auto& gs = c.gen[static_cast<std::size_t>(g.partner)];
      for (std::size_t k = 0; k < 2; ++k) {
        g.plus[k] = 0.5 * (g.g[k] - I * gs.g[k]);
        g.Nplus[k] = 0.5 * (g.Ng[k] - I * gs.Ng[k]);
        g.minus[k] = 0.5 * (g.g[k] + I * gs.g[k]);
        g.Nminus[k] = 0.5 * (g.Ng[k] + I * gs.Ng[k]);
      }
      g.has_plus = g.plus[0] != 0.0 || g.plus[1] != 0.0;
      g.has_minus = g.minus[0] != 0.0 || g.minus[1] != 0.0;
    }
  }
  c.norm = s.A.cwiseAbs().colwise().sum().maxCoeff() + (p > 0 ? s.F.cwiseAbs().colwise().sum().maxCoeff() : 0.0);
  return true;
}

void closed_form_generators(const ClosedFormSegment& c, double h, ClosedFormPsi& Psi, PhiCache& cache) {
  Psi.setZero(c.q, c.q);
  for (int i = 0; i < c.p; ++i) {
    const auto& g = c.gen[static_cast<std::size_t>(i)];
    if (!g.used) continue;
    const int r = g.index, o = g.partner >= 0 ? c.gen[static_cast<std::size_t>(g.partner)].index : -1;
    switch (g.kind) {
      case ClosedFormSegment::Kind::constant:
        Psi(r, r) = 1;
        break;
      case ClosedFormSegment::Kind::ramp:
        Psi(r, r) = 1;
        Psi(r, o) = g.slope * h;
        break;
      case ClosedFormSegment::Kind::rotation_cos: {
        // z_c(h) = z_c cos Wh − z_s sin Wh, z_s(h) = z_s cos Wh + z_c sin Wh.
        const cd e = cache.cis(g.W * h);
        Psi(r, r) = e.real();
        Psi(r, o) = -e.imag();
        Psi(o, r) = e.imag();
        Psi(o, o) = e.real();
        break;
      }
      case ClosedFormSegment::Kind::rotation_sin:
        break;
    }
  }
}

void closed_form_step(const ClosedFormSegment& c, double h, Eigen::Matrix4d& Phi, ClosedFormGamma& Gamma,
                      ClosedFormPsi& Psi, PhiCache& cache) {
  const cd d = c.d0 * (h * h);  // (N0 h)² = d I
  const PhiFunctions f = cache.get(c.half_trace * h, d);
  // Φ = e^{Ch} = a I + b h N0, realified.
  const cd bh = f.phi0.b * h;
  const std::array<cd, 4> E{f.phi0.a + bh * c.n00, bh * c.n01, bh * c.n10, f.phi0.a - bh * c.n00};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const cd e = E[static_cast<std::size_t>(2 * a + b)];
      Phi(2 * a, 2 * b) = e.real();
      Phi(2 * a, 2 * b + 1) = -e.imag();
      Phi(2 * a + 1, 2 * b) = e.imag();
      Phi(2 * a + 1, 2 * b + 1) = e.real();
    }
  Gamma.setZero(4, c.q);
  closed_form_generators(c, h, Psi, cache);
  const Elem hphi1{h * f.phi1.a, h * f.phi1.b};
  const Elem h2phi2{h * h * f.phi2.a, h * h * f.phi2.b};
  const cd I(0, 1);
  for (int i = 0; i < c.p; ++i) {
    const auto& g = c.gen[static_cast<std::size_t>(i)];
    if (!g.used) continue;  // no column: it drives nothing
    const int r = g.index, o = g.partner >= 0 ? c.gen[static_cast<std::size_t>(g.partner)].index : -1;
    switch (g.kind) {
      case ClosedFormSegment::Kind::constant:
        realify_into(apply(hphi1, h, g.g, g.Ng), Gamma, r);
        break;
      case ClosedFormSegment::Kind::ramp: {
        realify_into(apply(hphi1, h, g.g, g.Ng), Gamma, r);
        const C2 u = apply(h2phi2, h, g.g, g.Ng);
        realify_into({g.slope * u[0], g.slope * u[1]}, Gamma, o);
        break;
      }
      case ClosedFormSegment::Kind::rotation_cos: {
        // g_c z_c + g_s z_s = e^{iWτ} Z (g_c − i g_s)/2 + e^{−iWτ} Z̄ (g_c + i g_s)/2, Z = z_c + i z_s:
        // the column of z_c is P⁺ + P⁻, that of z_s is i (P⁺ − P⁻).
        C2 Pp{}, Pm{};
        const cd e(Psi(r, r), Psi(o, r));  // e^{iWh}, from Ψ's rotation
        if (g.has_plus) {
          const AlgebraElement f1 = cache.get((c.half_trace - I * g.W) * h, d).phi1;
          const C2 u = apply(f1, h, g.plus, g.Nplus);
          Pp = {(e * h) * u[0], (e * h) * u[1]};
        }
        if (g.has_minus) {
          const AlgebraElement f1 = cache.get((c.half_trace + I * g.W) * h, d).phi1;
          const C2 u = apply(f1, h, g.minus, g.Nminus);
          Pm = {(std::conj(e) * h) * u[0], (std::conj(e) * h) * u[1]};
        }
        realify_into({Pp[0] + Pm[0], Pp[1] + Pm[1]}, Gamma, r);
        realify_into({I * (Pp[0] - Pm[0]), I * (Pp[1] - Pm[1])}, Gamma, o);
        break;
      }
      case ClosedFormSegment::Kind::rotation_sin:
        break;
    }
  }
}

}  // namespace gyro
