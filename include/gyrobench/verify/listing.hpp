// What `gyrobench list --json` says of a case and of a solver, for every front end (the command
// line, the Python module): a case's description and its parameters with their domains; a
// solver's kind, declared order and what it needs.
#pragma once

#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"

#include <nlohmann/json.hpp>

namespace gyro {

// id, title, paper, section, equations, kind, reference, parameters (name, default, unit, help,
// domain, and max for a bounded domain).
nlohmann::ordered_json case_listing(const Case& c);
// id, kind, order, order_kind, dense, needs_jacobian, needs_lti, stiff, description.
nlohmann::ordered_json solver_listing(const SolverInfo& s);

}  // namespace gyro
