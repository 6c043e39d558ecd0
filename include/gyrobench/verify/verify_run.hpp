// A verification run: cases × solvers under the rules of verify.hpp, and every case's claims,
// into one VerifyDocument (the results schema).  `gyrobench verify` prints it as it goes and
// stores it (--json); `gyrobench report` renders a stored one (--from) or this run's.
#pragma once

#include "gyrobench/results/records.hpp"
#include "gyrobench/verify/case.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace gyro {

struct VerifyCallbacks {
  std::function<void(const VerifyRow&)> on_check;    // each solver check, as it is made
  std::function<void(const ClaimRecord&)> on_claim;  // each claim, as it is measured
  // Before each case × solver: the case, the solver, how many done, of how many.
  std::function<void(const std::string&, const std::string&, std::size_t, std::size_t)> on_progress;
};

// Asymptotic cases are judged by their claims only (their reference is the approximation, so
// no solver rule applies); exact and invariant cases by every solver and their claims.
// `figures`: also each case's own figures and tables (the report's), at its default parameters.
VerifyDocument run_verification(const std::vector<const Case*>& cases, const std::vector<const Solver*>& solvers,
                                bool figures, const VerifyCallbacks& callbacks = {});
// The same with each case at parameters of its own (overrides of its defaults).
struct CaseAt {
  const Case* c = nullptr;
  ParamMap params;
};
VerifyDocument run_verification(const std::vector<CaseAt>& cases, const std::vector<const Solver*>& solvers,
                                bool figures, const VerifyCallbacks& callbacks = {});

CaseRecord case_record(const Case& c, const ParamMap& params, bool figures);
SolverRecord solver_record(const SolverInfo& s);

}  // namespace gyro
