// The solver registry: solvers are values.  A Solver is its description (SolverInfo: id, kind,
// declared order, what it needs) and one solve function per problem dimension the models use.
// The built-in solvers are listed once (builtin_solvers.cpp); a program that brings its own
// integrator calls register_solver() before it lists or solves anything, and from then on its
// solver is run, verified and reported like every built-in one.
#pragma once

#include "gyrobench/solvers/solve_types.hpp"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace gyro {

enum class SolverKind { fixed_step, adaptive, exact };

struct SolverInfo {
  std::string id;  // [a-z0-9_]+, unique
  SolverKind kind = SolverKind::adaptive;
  int order = 0;                // declared order of the method (0: exact, or variable without a bound)
  bool dense = false;           // output between steps by the method's own interpolant
  bool needs_jacobian = false;  // requires Problem::jacobian
  bool needs_lti = false;       // requires Problem::lti
  bool stiff = false;           // implicit, built for stiff problems (A- or A(α)-stable)
  std::string family;           // the library it comes from: "Boost.Odeint", "SUNDIALS CVODE", "gyrobench", ...
  std::string description;
};

template <int N>
using SolveFunction = std::function<SolveResult<N>(const Problem<N>&, const SolverOptions&)>;

// Dimensions the models use; a solver supplies a function for each (add one here for a new model).
#define GYRO_FOR_EACH_DIM(X) X(2) X(4) X(6) X(8)

struct Solver {
  SolverInfo info;
  SolveFunction<2> solve2;
  SolveFunction<4> solve4;
  SolveFunction<6> solve6;
  SolveFunction<8> solve8;
  template <int N>
  const SolveFunction<N>& function() const;
};

// A Solver from its description and one solve function per dimension, usually the four
// instantiations of one function template: make_solver(info, GYRO_SOLVE_FUNCTIONS(solve_tsit5)).
inline Solver make_solver(SolverInfo info, SolveFunction<2> f2, SolveFunction<4> f4, SolveFunction<6> f6,
                          SolveFunction<8> f8) {
  return Solver{std::move(info), std::move(f2), std::move(f4), std::move(f6), std::move(f8)};
}
// The four instantiations of a solve function template, e.g. GYRO_SOLVE_FUNCTIONS(solve_tsit5).
#define GYRO_SOLVE_FUNCTIONS(fn) fn<2>, fn<4>, fn<6>, fn<8>

// Adds a solver.  Throws SolverUsageError for an id that is empty, not [a-z0-9_]+, or already
// registered, or for a missing solve function.  Call before listing or solving: the references
// solver_list() and find_solver() return stay valid until the next registration.
void register_solver(Solver solver);

const std::vector<SolverInfo>& solver_list();
const SolverInfo* find_solver(std::string_view id);  // nullptr if unknown
std::string_view kind_name(SolverKind kind);

// Checks that the options make sense for this solver; throws SolverUsageError with a one-line
// message otherwise (non-positive dt for a fixed-step solver, rtol outside (0, 1), ...).
void check_options(const SolverInfo& info, const SolverOptions& opt);

// Why the solver cannot treat the problem (it needs an LTI form or a Jacobian the problem lacks),
// or empty when it can: what solve() returns as not_applicable before any work.
template <int N>
std::string not_applicable_reason(const SolverInfo& info, const Problem<N>& problem) {
  if (info.needs_lti && !problem.lti) return problem.lti_absent_reason;
  if (info.needs_jacobian && !problem.jacobian) return "the model provides no Jacobian";
  return {};
}

// Solve `problem` with solver `id`.  Returns status not_applicable (with the reason) when the
// solver cannot treat the problem, failed when the integration broke down (step limit,
// non-finite state).  Throws SolverUsageError for an unknown id or invalid options.
template <int N>
SolveResult<N> solve(std::string_view id, const Problem<N>& problem, const SolverOptions& opt);

}  // namespace gyro
