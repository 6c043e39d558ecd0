// The exact step of a segment that is two complex equations, in closed form.
//
// A segment x' = A x + G z, z' = F z on R^4 (gyrobench/ode/problem.hpp) that its model states as
// two complex equations (ComplexLtiSegment: A the realification of a complex 2 x 2 matrix C, in
// the pairing u = (x0 + i x1, x2 + i x3), its generators constants, ramps of constants and
// rotation pairs, z_c' = −W z_s, z_s' = W z_c) is
//   u' = C u + Σ_λ e^{λτ} (p_λ + q_λ τ),   λ ∈ {0, ±iW},
// and its step of length h is, with φ0 = exp, φ1(Y) = Σ Y^n/(n+1)!, φ2(Y) = Σ Y^n/(n+2)!
// (Hochbruck & Ostermann, "Exponential integrators", Acta Numerica 19, 2010, eq. (2.10)):
//   Φ = e^{Ch},
//   Γ: a constant's column h φ1(Ch) g, a ramp's h² φ2(Ch) g on its constant's column,
//      a rotation pair's e^{±iWh} h φ1((C ∓ iW)h) (g_c ∓ i g_s)/2,
//   Ψ: the generators' own rotations and shifts,
// the same Φ, Γ, Ψ as the Van Loan exponential of [[A h, G h], [0, F h]], without it.
//
// Every function of a 2 x 2 matrix Y = μI + N (N traceless, N² = d I) is a I + b N.  The three
// φ are evaluated in that two-dimensional commutative algebra: a Taylor series where
// |μ| + |d|^½ <= 1/2, else on Y/2^s followed by s doublings (φ0(2Y) = φ0(Y)², φ1(2Y) =
// (φ0 + 1) φ1 / 2, φ2(2Y) = (φ0 φ2 + φ1 + φ2)/4; Skaflestad & Wright, "The scaling and
// modified squaring method for matrix functions related to the exponential", Appl. Numer.
// Math. 59, 2009).  No eigenvectors and no divided differences enter, so the result is as
// accurate at confluent eigenvalues (the vertical's aperiodic limit s² = 4kr, a step short
// against the periods) as anywhere.
//
// Accuracy: the series is truncated below 1e-17 of φ2(0) = 1/2; each doubling adds a few
// rounding errors relative to the norm of the functions.  Against the Van Loan exponential of
// the same segment (Eigen's scaled Padé, itself accurate to about eps·||M h||): within
// 64 eps · max(1, ||M h||_1) of the larger entry of each block over 10^4 random segments
// (tests/solvers/test_closed_form_step.cpp).
#pragma once

#include "gyrobench/ode/problem.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>

namespace gyro {

// A segment recognised as two complex equations; built once per segment by closed_form.
// Plain std::complex arrays, not Eigen's complex vectors: Eigen's packets of a complex written
// as two halves stall on store forwarding (a third of the step's time, perf).
struct ClosedFormSegment {
  using cd = std::complex<double>;
  using C2 = std::array<cd, 2>;
  enum class Kind : unsigned char { constant, ramp, rotation_cos, rotation_sin };
  struct Generator {
    Kind kind = Kind::constant;
    int partner = -1;  // ramp: its constant; rotation: the other of the pair
    double slope = 0;  // ramp: z_i' = slope · z_partner
    double W = 0;      // rotation: the pair's angular frequency
    bool used = true;  // its column of G is not zero, or a used generator reads it
    int index = -1;    // a used one's row and column in Γ and Ψ (used ones in order)
    C2 g{}, Ng{};      // the column of G as two complex numbers, and N0 g
    // A rotation's cosine: its two exponentials' vectors (g_c ∓ i g_s)/2 and their N0 images,
    // and whether each is non-zero (the vertical's Earth-rate term has one of the two).
    C2 plus{}, Nplus{}, minus{}, Nminus{};
    bool has_plus = false, has_minus = false;
  };
  cd n00 = 0, n01 = 0, n10 = 0;  // N0 = C − (tr C / 2) I = [[n00, n01], [n10, −n00]]
  cd half_trace = 0, d0 = 0;     // tr C / 2; N0² = d0 I
  int p = 0;                     // generators
  int q = 0;                     // the used generators: Γ and Ψ have their columns only
  bool constant_inputs = true;   // every generator constant: Ψ = I
  double norm = 0;               // ||A||_1 + ||F||_1: a step's ||M h||_1 is at most norm · h
  std::array<Generator, kMaxLtiGenerators> gen;
};

// True, and `out` filled, when `s` carries its complex form (LtiSegment::complex, stated by the
// model); false (out unspecified) when it does not, and for a segment whose sizes disagree (the
// general path names the error).  Nothing is inferred from the real matrices: the complex form
// is the model's word, and a segment without it takes the general path.
bool closed_form(const LtiSegment<4>& s, ClosedFormSegment& out);

using ClosedFormGamma = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxLtiGenerators>;
using ClosedFormPsi = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLtiGenerators, kMaxLtiGenerators>;

// φ0, φ1, φ2 of Y = μ I + N with N² = d I, each as a I + b N.
struct AlgebraElement {
  std::complex<double> a, b;
};
struct PhiFunctions {
  AlgebraElement phi0, phi1, phi2;
};
PhiFunctions phi_functions(std::complex<double> mu, std::complex<double> d);

// The last few keys and their values, replaced in turn: a lookup of a handful of compares.
template <class Key, class Value, std::size_t Size = 8>
class RecentValues {
 public:
  template <class Compute>
  const Value& get(const Key& key, Compute&& compute) {
    for (const Entry& e : entries_)
      if (e.used && e.key == key) return e.value;
    Entry& e = entries_[next_];
    next_ = (next_ + 1) % Size;
    e = {key, compute(), true};
    return e.value;
  }

 private:
  struct Entry {
    Key key{};
    Value value{};
    bool used = false;
  };
  std::array<Entry, Size> entries_{};
  std::size_t next_ = 0;
};

// The φ-functions of the last few (μ, d), and cos/sin of the last few angles.  Segments of one
// track share them where their matrices differ only by the turn rate's −iω I (the zig-zag's) or
// not at all (a steady turn, whose steps also repeat their angle W h), so a solve keeps one; a
// hit returns the bits a fresh evaluation would.
class PhiCache {
 public:
  const PhiFunctions& get(std::complex<double> mu, std::complex<double> d) {
    return phi_.get({mu, d}, [&] { return phi_functions(mu, d); });
  }
  std::complex<double> cis(double x) {
    return cis_.get(x, [x] { return std::complex<double>(std::cos(x), std::sin(x)); });
  }

 private:
  RecentValues<std::array<std::complex<double>, 2>, PhiFunctions> phi_;
  RecentValues<double, std::complex<double>> cis_;
};

// The step of length h >= 0: x(τ + h) = Φ x(τ) + Γ z(τ), z(τ + h) = Ψ z(τ), z the used
// generators in their order (Generator::index; an unused one drives nothing).  The functions
// are taken from `cache` where it holds them.
void closed_form_step(const ClosedFormSegment& c, double h, Eigen::Matrix4d& Phi, ClosedFormGamma& Gamma,
                      ClosedFormPsi& Psi, PhiCache& cache);
// Ψ alone (the generators' advance, for a start inside a segment).
void closed_form_generators(const ClosedFormSegment& c, double h, ClosedFormPsi& Psi, PhiCache& cache);

}  // namespace gyro
