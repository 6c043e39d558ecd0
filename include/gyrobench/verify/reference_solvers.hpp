// The numerical references of the claims, chosen here and only here.  A claim asks for a kind
// of reference, never for a solver by id, so that registering a solver never changes or breaks
// the papers' audit; the ids behind each kind are this file's one documented choice.
//   exact   the exact propagator (expm): the claim's model is piecewise LTI, so the reference
//           has only rounding error (verify's rule: <= 1e-12 relative).
//   tight   fehlberg78, the highest-order one-step pair of the built-ins: at rtol 1e-12 its
//           error stays below 1e-12 relative on these models (verify's adaptive rule at rtol
//           1e-10, scaled); for nonlinear models and general inputs.
//   extrapolation  bulirsch_stoer: the second family beside `tight` where a reference is the
//           agreement of two (a gyroframe case file's); Bulirsch–Stoer extrapolation.
//   smooth  dopri5: the second, independent method of a claim that compares two.
//   stiff   rosenbrock4: the stiff method a claim about stiffness sets beside the explicit ones.
// A claim that runs "every adaptive solver" runs adaptive_panel(): the built-in adaptive solvers
// (CVODE's when built), never the registry as a whole.
// The invariant claim of Merkin's gyroframe runs a panel of methods of different families
// (explicit pairs of orders 5, 5 and 8, extrapolation, and classic RK4 at a fixed step);
// invariant_panel() names it.
#pragma once

#include "gyrobench/solvers/solvers.hpp"

#include <string>
#include <vector>

namespace gyro {

enum class ReferenceKind { exact, tight, extrapolation, smooth, stiff };

// The built-in solver behind a kind of reference (builtin_solvers(): the catalogue a program
// registers its own solvers in is neither read nor closed).
const Solver& reference_solver(ReferenceKind kind);

template <int N>
SolveResult<N> solve_reference(ReferenceKind kind, const Problem<N>& problem, const SolverOptions& opt = {}) {
  return solve<N>(reference_solver(kind), problem, opt);
}

// The panel of the gyroframe's invariant claim, each with the options the claim gives it.
const std::vector<const Solver*>& invariant_panel();
// The built-in adaptive solvers, in their listing's order (cvode_adams and cvode_bdf when built).
const std::vector<const Solver*>& adaptive_panel();

}  // namespace gyro
