// The solver registry: ids, what each solver needs, its declared order, and one entry point.
#pragma once

#include "solve_types.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace gyro {

enum class SolverKind { fixed_step, adaptive, exact };

struct SolverInfo {
  std::string id;
  SolverKind kind;
  int order;              // declared order of the method (0 for the exact propagator)
  bool dense;             // output between steps by the method's own interpolant
  bool needs_jacobian;    // requires Problem::jacobian
  bool needs_lti;         // requires Problem::lti
  bool stiff;             // implicit, built for stiff problems (A- or A(α)-stable)
  std::string description;
};

const std::vector<SolverInfo>& solver_list();
const SolverInfo* find_solver(std::string_view id);  // nullptr if unknown
std::string_view kind_name(SolverKind kind);

// Checks that the options make sense for this solver; throws SolverUsageError with a one-line
// message otherwise (non-positive dt for a fixed-step solver, rtol outside (0, 1), ...).
void check_options(const SolverInfo& info, const SolverOptions& opt);

// Solve `problem` with solver `id`.  Returns status not_applicable (with the reason) when the
// solver cannot treat the problem, failed when the integration broke down (step limit,
// non-finite state).  Throws SolverUsageError for an unknown id or invalid options.
template <int N>
SolveResult<N> solve(std::string_view id, const Problem<N>& problem, const SolverOptions& opt);

// Dimensions instantiated in the library (the models in use); add one here for a new model.
#define GYRO_FOR_EACH_DIM(X) X(2) X(4) X(6) X(8)

}  // namespace gyro
