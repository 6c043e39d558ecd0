// Roitenberg (1943) §6: the second-order forms of (6.3), checked at random points.  With s = 0
// (§6), (6.3) gives w' and theta' from the state and the inputs; differentiating it once more
// (psi' = -omega (6.4), phi constant as in the model) gives w'' and theta'':
//
//   w'  = -i omega w - i r theta - U cos phi e^{i psi} - i v/R
//   th' = -i omega theta - i k w - (k/g)(v' + i v omega)
//   w'' = -i omega' w - i omega w' - i r th' + i omega U cos phi e^{i psi} - i v'/R
//   th''= -i omega' theta - i omega th' - i k w' - (k/g)(v'' + i v' omega + i v omega')
//
// Each printed form is then an identity in those numbers; its residual, |sum of its terms| over
// its largest term, is rounding where the form is right.
#include "schuler_forms.hpp"

#include "case_common.hpp"
#include "gyrobench/models/constants.hpp"
#include "gyrobench/verify/claim_ladder.hpp"

#include <fmt/format.h>

#include <complex>
#include <initializer_list>
#include <random>

namespace gyro::rcases {

namespace {

using cplx = std::complex<double>;
constexpr cplx I{0, 1};

// |sum of the terms| over the largest of them: 0 for an identity, up to rounding.
double residual(const std::vector<cplx>& terms) {
  cplx sum = 0;
  double largest = 0;
  for (const cplx& t : terms) {
    sum += t;
    largest = std::max(largest, std::abs(t));
  }
  return largest > 0 ? std::abs(sum) / largest : 0.0;
}

struct Point {
  double k, r, g, R, U, phi, psi, v, v1, v2, om, om1;  // v1 = v', v2 = v'', om1 = omega'
  cplx w, th, w1, th1, w2, th2;                        // the state and its derivatives
};

// A random point: the model's parameters and inputs of a ship's size, and a random state.
Point random_point(std::mt19937& rng, bool schuler) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Point p{};
  p.g = constants::roitenberg_g;
  p.R = constants::roitenberg_R;
  p.U = constants::roitenberg_U;
  p.k = 0.01 * (1.5 + u(rng));
  p.r = schuler ? p.g / (p.R * p.k) : 0.01 * (1.5 + u(rng));  // kr = g/R (6.6)
  p.phi = 1.2 * u(rng);
  p.psi = 3.1 * u(rng);
  p.v = 10 + 10 * u(rng);
  p.v1 = 0.1 * u(rng);
  p.v2 = 1e-3 * u(rng);
  p.om = 0.02 * u(rng);
  p.om1 = 1e-4 * u(rng);
  p.w = 1e-3 * cplx{u(rng), u(rng)};
  p.th = 1e-3 * cplx{u(rng), u(rng)};
  const cplx e = std::exp(I * p.psi), Uc = p.U * std::cos(p.phi) * e;
  p.w1 = -I * p.om * p.w - I * p.r * p.th - Uc - I * p.v / p.R;
  p.th1 = -I * p.om * p.th - I * p.k * p.w - (p.k / p.g) * (p.v1 + I * p.v * p.om);
  p.w2 = -I * p.om1 * p.w - I * p.om * p.w1 - I * p.r * p.th1 + I * p.om * Uc - I * p.v1 / p.R;
  p.th2 =
      -I * p.om1 * p.th - I * p.om * p.th1 - I * p.k * p.w1 - (p.k / p.g) * (p.v2 + I * p.v1 * p.om + I * p.v * p.om1);
  return p;
}

// The left side shared by (6.5), (6.7), (6.11), (6.13), term by term:
// x'' + 2 i omega x' + (kr - omega^2 + i omega') x.
std::vector<cplx> lhs(const Point& p, cplx x, cplx x1, cplx x2) {
  return {x2, 2.0 * I * p.om * x1, (p.k * p.r - p.om * p.om + I * p.om1) * x};
}

// The terms of a, then those of b times f, then the extra ones.
std::vector<cplx> terms_of(const std::vector<cplx>& a, const std::vector<cplx>& b, cplx f,
                           std::initializer_list<cplx> extra = {}) {
  std::vector<cplx> out = a;
  for (const cplx& t : b) out.push_back(f * t);
  out.insert(out.end(), extra);
  return out;
}

}  // namespace

std::vector<ClaimRecord> schuler_form_claims(unsigned seed, int samples) {
  std::mt19937 rng(seed);
  double forms = 0, printed = 0, fixed = 0, printed_610 = 0, fixed_610 = 0;
  for (int n = 0; n < samples; ++n) {
    const Point a = random_point(rng, false), b = random_point(rng, true);
    const cplx Ua = a.U * std::cos(a.phi) * std::exp(I * a.psi), Ub = b.U * std::cos(b.phi) * std::exp(I * b.psi);
    // (6.5), any kr: the right sides moved to the left.
    const cplx va = a.v1 + I * a.v * a.om;
    forms = std::max(forms, residual(terms_of(lhs(a, a.w, a.w1, a.w2), {}, 0, {I * (1 / a.R - a.k * a.r / a.g) * va})));
    forms =
        std::max(forms, residual(terms_of(lhs(a, a.th, a.th1, a.th2),
                                          {a.v2, 2.0 * I * a.om * a.v1, (a.g / a.R - a.om * a.om + I * a.om1) * a.v},
                                          a.k / a.g, {-I * a.k * Ua})));
    // (6.7), kr = g/R (6.6).
    forms = std::max(forms, residual(lhs(b, b.w, b.w1, b.w2)));
    forms = std::max(forms, residual(terms_of(lhs(b, b.th, b.th1, b.th2), lhs(b, b.v, b.v1, b.v2), 1 / (b.r * b.R),
                                              {-I * b.k * Ub})));
    // (6.8)-(6.11): v1 = -i R U cos phi e^{i psi}; its derivatives by psi' = -omega (phi constant).
    const cplx v1 = -I * b.R * Ub, v1d = -b.om * b.R * Ub, v1dd = -I * b.om1 * v1 - I * b.om * v1d;
    forms = std::max(forms, residual({v1d, I * b.om * v1}));                                                // (6.9)
    forms = std::max(forms, residual(terms_of(lhs(b, v1, v1d, v1dd), {}, 0, {I * b.k * b.r * b.R * Ub})));  // (6.11)
    // (6.10) as read: v1'' = -omega^2 v1 - i omega v1' (= -2 omega^2 v1); its sense, v1'' = -omega^2 v1
    // - i omega' v1 (the dot on omega, not on v1).
    printed_610 = std::max(printed_610, residual({v1dd, b.om * b.om * v1, I * b.om * v1d}));
    fixed_610 = std::max(fixed_610, residual({v1dd, b.om * b.om * v1, I * b.om1 * v1}));
    // (6.13): V = v + v1 (6.12); as read the bracket starts with V' where V'' belongs.
    const cplx V = b.v + v1, V1 = b.v1 + v1d, V2 = b.v2 + v1dd;
    const auto th = lhs(b, b.th, b.th1, b.th2);
    fixed = std::max(fixed, residual(terms_of(th, lhs(b, V, V1, V2), 1 / (b.r * b.R))));
    printed = std::max(printed, residual(terms_of(th, lhs(b, V, V1, V1), 1 / (b.r * b.R))));
  }
  std::vector<ClaimRecord> out;
  // A handful of products of O(1)-scaled terms each: 1e-12 of the largest term is ~4500
  // roundings, far below what a wrong sign or factor (O(1)) leaves.
  ClaimRecord c =
      check_claim({.claim = "forms-6.5-6.11",
                   .source = roitenberg_1943({cite::eq(6, 5), cite::eq(6, 7), cite::eq(6, 9), cite::eq(6, 11)}),
                   .statement = "(6.3) in the second-order forms (6.5) and, at kr = g/R, (6.7); v1' (6.9) and (6.11)",
                   .truth = fmt::format("(6.3) and its derivative (s = 0) at {} random states and inputs", samples)},
                  {.printed = "(6.5), (6.7), (6.9), (6.11)",
                   .measured = forms,
                   .bound = 1e-12,
                   .computed = fmt::format("largest residual {:.1e}", forms)});
  c.detail = fmt::format("largest residual over the forms' largest term {:.1e} (bound 1e-12)", forms);
  out.push_back(c);
  ClaimRecord e610 =
      erratum_claim({.claim = "6.10-omega-dot",
                     .source = roitenberg_1943({cite::eq(6, 10)}),
                     .statement = "(6.10): v1'' = -i omega v1' - i omega v1' = -omega^2 v1 - i omega v1'"},
                    {.printed = "v1'' = -omega^2 v1 - i omega v1'",
                     .corrected = "v1'' = -omega^2 v1 - i omega' v1 (the dot on omega: a misreading or "
                                  "misprint)",
                     .residual_printed = printed_610,
                     .residual_fixed = fixed_610});
  // Not the model's residual: the exact derivative of (6.8) along psi' = -omega.
  e610.truth = "the exact second derivative of (6.8) with psi' = -omega (6.4)";
  e610.detail.replace(0, e610.detail.find(':'), "residual against that derivative");
  out.push_back(e610);
  out.push_back(erratum_claim({.claim = "6.13-V-ddot",
                               .source = roitenberg_1943({cite::eq(6, 13)}),
                               .statement = "(6.13): the bracket -(1/rR)[V-dot + 2 i omega V-dot + ...]"},
                              {.printed = "-(1/rR)[V' + 2i omega V' + (kr - omega^2 + i omega')V]",
                               .corrected = "-(1/rR)[V'' + 2i omega V' + (kr - omega^2 + i omega')V] (a misreading "
                                            "or misprint)",
                               .residual_printed = printed,
                               .residual_fixed = fixed}));
  return out;
}

}  // namespace gyro::rcases
