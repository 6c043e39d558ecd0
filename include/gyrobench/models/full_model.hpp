// Roitenberg (1943) (2.11): the equations of motion with the inertia terms Aα'', Bβ'', C1δ'',
// C2γ'' kept (nutation).  Divided by 2H, with a = A/2H, b = B/2H, c1 = C1/2H, c2 = C2/2H (s):
//
//   a α''  = −kα − ωγ − sδ − δ' + f_δ
//   b β''  = −kβ − ωδ + sγ + γ' − f_γ
//   c2 γ'' = −ωα − rγ − β' + f_β
//   c1 δ'' = −ωβ − rδ + α' − f_α
//
// where f = (f_α, f_β, f_γ, f_δ) is the right-hand side of (2.12) (−U cos φ cos ψ,
// −U cos φ sin ψ − v/R, −k v'/g, −k v ω/g + k (ϑ/g) sin mt).  As in (2.12), U sin φ is dropped
// beside ω, so that the inertia is the only difference: a, b, c1, c2 → 0 gives (2.12) back.
// (2.1)–(2.4) and (2.13) of the text disagree on which of C1, C2 and R1, R2 belong to γ and δ;
// (2.11) is followed here, with R1/2H = R2/2H = r.  `a` is the inertia of α's rotation, about the
// outer axis η (y' to first order): the text's B, which (2.1) calls A (r2-nutation's inertias-2.1).
//
// State (α, β, γ, δ, α', β', γ', δ').
#pragma once

#include "gyrobench/models/vertical_model.hpp"

namespace gyro::roitenberg {

using State8 = State<8>;

struct Inertia {
  double a, b, c1, c2;  // A/2H, B/2H, C1/2H, C2/2H, s
  // The gamma equation's spring R2/2H in units of r (the delta equation's R1/2H is r): 1 as (2.12)
  // needs; (2.13) as printed, R2/H = r, makes it 1/2.
  double gamma_spring = 1.0;
};

// The coefficient matrix of the first-order form at turn rate ω.
Jacobian<8> full_system_matrix(const VerticalParams& p, const Inertia& in, double omega);

// How the full state starts from the precession state x0:
//   precession_velocity — the velocities of (2.12) at x0: an O(μ) nutation is excited;
//   slow_manifold       — (constant-coefficient, constant-input start only) the state on the
//                         slow invariant subspace of (2.11) with positions x0: no nutation.
enum class Start { precession_velocity, slow_manifold };

// A full Problem: rhs, Jacobian and (segment manoeuvres) the exact lti form.
Problem<8> make_full_problem(const VerticalParams& p, const Inertia& in, std::shared_ptr<const SegmentManoeuvre> m,
                             const State4& x0, std::vector<double> times, Start start = Start::precession_velocity);

}  // namespace gyro::roitenberg
