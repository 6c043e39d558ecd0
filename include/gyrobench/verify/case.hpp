// A case: one model and claim of a paper as a runnable problem — parameters, initial state,
// manoeuvre, output times, and a reference (the paper's closed form).
//
// Case       — the recipe: id, title, equations, kind, parameter list with defaults.
// CaseRun    — one instance with resolved parameters: runs any solver, evaluates the reference.
// Cases are values in a registry (register_case); a case never touches a solver.
#pragma once

#include "gyrobench/ode/error.hpp"
#include "gyrobench/results/records.hpp"
#include "gyrobench/solvers/solvers.hpp"

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gyro {

enum class CaseKind { exact, asymptotic, invariant };
std::string_view kind_name(CaseKind kind);

struct CaseInfo {
  std::string id;
  std::string title;
  std::string paper;    // "Roitenberg (1943)" / "Merkin (1963)"; "case file" for a user's
  std::string section;  // "§3"
  Source equations;     // the equations its model is: roitenberg_1943({cite::eqs(3, 4, 8)})
  CaseKind kind = CaseKind::exact;
  std::string reference;  // what the reference is, in one line
  // The system the case's model is of, as the report groups them ("the four-gyro vertical:
  // precession equations (2.12)"); every built-in case names one.
  std::string system = {};
};

// count: a whole number from 1, whole: from 0 (a choice among numbered options), both up to
// ParamSpec::max; flag: 0 or 1.
enum class Domain { any, positive, nonnegative, count, whole, flag };

struct ParamSpec {
  std::string name;
  double value;  // default
  std::string unit;
  std::string help;
  Domain domain = Domain::any;
  // count and whole: the largest value accepted (0: kDefaultCountMax).  A bound on the work a
  // run may be asked for, so that no accepted value hangs a command.
  double max = 0;
};

inline constexpr double kDefaultCountMax = 1e5;

using ParamMap = std::map<std::string, double>;

// Bad input to a case: unknown parameter, value outside its domain, a combination the
// reference cannot treat.  One line, ready for stderr.
class CaseInputError : public InputError {
 public:
  using InputError::InputError;
};

// The largest state magnitude a run may reach: beyond it squares overflow and error norms turn
// infinite.  A solution that passes it has diverged (a failed solve, with the time); a reference
// that passes it means the input was out of range.
inline constexpr double kMaxStateMagnitude = 1e150;

struct Trajectory {
  std::vector<double> times;
  std::vector<std::vector<double>> states;  // one row per time
};

struct RunOutput {
  SolveStatus status = SolveStatus::ok;
  std::string message;
  Trajectory numeric;
  std::optional<Trajectory> reference;
  Counters counters;
};

// A solve and its relative linf error against the reference at the output grid (relative to
// state_scale(), as error_metrics gives it), keeping neither trajectory: a sweep's sample.
struct ErrorRun {
  SolveStatus status = SolveStatus::ok;
  std::string message;
  double rel_linf = 0;
  Counters counters;
};

class CaseRun {
 public:
  virtual ~CaseRun() = default;
  virtual const std::vector<std::string>& state_names() const = 0;
  virtual const std::vector<double>& times() const = 0;
  // Upper bound on the rates in the problem (1/s): |eigenvalues| and input frequencies.  Sets
  // the step-size ladder of the convergence checks.
  virtual double fastest_rate() const = 0;
  // The instants inside the run where its time line restarts (the problem's breakpoints and
  // jumps, sorted, without t0 or the last output time): a fixed-step solver's steps end there.
  virtual std::vector<double> restarts() const { return {}; }
  virtual bool has_complex_form() const = 0;
  virtual bool has_reference() const = 0;
  virtual std::vector<double> reference(double t) const = 0;
  // The reference at many (sorted) times; by default reference(t) at each.  A run whose reference
  // is itself a solve (a case file's expm) answers all at once.
  virtual std::vector<std::vector<double>> reference_at(const std::vector<double>& times) const {
    std::vector<std::vector<double>> out;
    out.reserve(times.size());
    for (double t : times) out.push_back(reference(t));
    return out;
  }
  // How well the reference is known, relative to state_scale(): 0 for a closed form or the exact
  // propagator (rounding only); for a numerical reference, the disagreement of two independent
  // solvers.  verify adds it to every bound and floor: no solver is judged more tightly.
  virtual double reference_uncertainty() const { return 0; }
  // Why `solver` cannot treat this run's problem, decided before any work; empty when it can (or
  // when only a solve can tell).
  virtual std::string not_applicable_reason(const SolverInfo& /*solver*/) const { return {}; }
  // Solve with `solver`; `times` overrides the output grid (within [t0, last output time]).
  virtual RunOutput run(const Solver& solver, const SolverOptions& opt, bool complex_form = false,
                        const std::vector<double>* times = nullptr) const = 0;
  // The solve alone, as a benchmark times it: the case's own output grid, no reference, no
  // copy of the states into a Trajectory.  Returns the status; `counters` if given.
  virtual SolveStatus solve_only(const Solver& solver, const SolverOptions& opt,
                                 Counters* counters = nullptr) const = 0;
  // The solve of run() and error_metrics' linf_rel against the reference, without the
  // trajectories (the same numbers; ProblemCaseRun does it without allocating per output).
  virtual ErrorRun run_error(const Solver& solver, const SolverOptions& opt) const;
  // max over the output grid and the components of |reference|: the scale of relative errors.
  double state_scale() const;
};

// A case's claims are the results schema's ClaimRecord (results/records.hpp), built in
// gyrobench/verify/claim_ladder.hpp by the rule each is judged by.

// A statement of the paper that gyrobench does not measure, with the reason.  The audit lists it
// beside the measured claims as a claim of status "not measured" (not_measured_claim), so the
// list of what the papers say is complete and a reader sees what is not checked and why; a
// statement that becomes measurable moves into its case's claims.
struct UnmeasuredStatement {
  std::string name;       // short id, e.g. "springs-2.13"
  Source source;          // roitenberg_1943({cite::eq(2, 13)})
  std::string statement;  // what the paper says
  std::string reason;     // why it is not measured, and what is measured instead
};

// The claim an unmeasured statement stands as in the audit: status not measured, the reason in
// `detail`, not a finding.
ClaimRecord not_measured_claim(const UnmeasuredStatement& u);

// Series, Figure and Table (what a case contributes to the report) are the results schema's
// (results/records.hpp).

// A case in the work–precision study: the parameters it runs at beyond its defaults, and whether
// its errors are measured against the exact propagator's solution instead of its own reference.
struct WorkPrecisionSetup {
  ParamMap params;
  bool truth_by_expm = false;
};

class Case {
 public:
  virtual ~Case() = default;
  virtual CaseInfo info() const = 0;
  virtual std::vector<ParamSpec> params() const = 0;
  // `values` holds every parameter (defaults merged in, domains checked by resolve_params).
  virtual std::unique_ptr<CaseRun> build(const ParamMap& values) const = 0;
  // Asymptotic and invariant cases: their claims, measured at the given parameters.
  virtual std::vector<ClaimRecord> claims(const ParamMap& values) const { return {}; }
  // What the paper states of the case that gyrobench does not measure.
  virtual std::vector<UnmeasuredStatement> unmeasured() const { return {}; }
  // Case-specific figures for the report.
  virtual std::vector<Figure> figures(const ParamMap& values) const { return {}; }
  virtual std::vector<Table> tables(const ParamMap& values) const { return {}; }
  // A solver that computes the reference itself (a case file's expm): verify does not judge it
  // against itself.  None for the built-in cases, whose references are closed forms.
  virtual const Solver* reference_solver() const { return nullptr; }
  // How the work–precision study runs the case, or none when it is not one of its cases.  By
  // default a case that is not asymptotic is one, at its defaults and judged by its reference (an
  // asymptotic case's reference is an approximation, not a truth).
  virtual std::optional<WorkPrecisionSetup> work_precision() const {
    if (info().kind == CaseKind::asymptotic) return std::nullopt;
    return WorkPrecisionSetup{};
  }
};

// Merges overrides into the defaults; throws CaseInputError for an unknown name or a value
// outside its domain.
ParamMap resolve_params(const Case& c, const ParamMap& overrides);
// The same for a case's parameters without the case (case_id names it in the messages).
ParamMap resolve_params(const std::string& case_id, const std::vector<ParamSpec>& specs, const ParamMap& overrides);
std::unique_ptr<CaseRun> build_case(const Case& c, const ParamMap& overrides = {});

// The cases a run is given as one list (the registry's, gyrobench/cases/registry.hpp, or a
// family's own, gyrobench/cases/roitenberg.hpp and merkin.hpp).
using CaseList = std::vector<std::unique_ptr<Case>>;

// Uniform output grid t0, t0 + T/n, ..., T.
std::vector<double> uniform_times(double t0, double T, int n);

}  // namespace gyro
