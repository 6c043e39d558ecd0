// Solvers are values.  A Solver is its description (SolverInfo: id, kind, declared order, what it
// needs) and one solve function per problem dimension the models use; solve() runs one.  The
// built-in solvers are listed once (builtin_solvers.cpp) in a catalogue by id for the front ends;
// a program's own integrator is a Solver value like them, verified and reported like every
// built-in one whether or not it is registered (register_solver, examples/own-solver).
#pragma once

#include "gyrobench/solvers/solve_types.hpp"

#include <cstddef>
#include <deque>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace gyro {

enum class SolverKind { fixed_step, adaptive, exact };

// What a solver's declared order means.
enum class OrderKind {
  fixed,     // the method has order `order` (a fixed-step method's is what the order rule judges)
  variable,  // the method chooses its order itself, up to `order` (0: no bound, Bulirsch-Stoer)
  exact      // no truncation error (an exact propagator): `order` is 0
};

// How an adaptive method's global error builds up from the local errors its controller allows
// (the accuracy rule's bound, docs/verification-rules.md):
enum class MethodClass {
  multistep,  // each step may leave its whole tolerance: the error grows with the steps (the default:
              // the wider bound, right for every method)
  one_step    // an embedded pair that carries its higher-order solution (local extrapolation), or an
              // extrapolation method: a step leaves about h x rate of its tolerance, so the error
              // grows with the time integrated, not with the steps
};

// Where a solver comes from: what the report groups it by, never read from its library's name.
enum class SolverOrigin {
  built_in,     // shipped with gyrobench: its own code (expm) or a library it wraps (Boost.Odeint, CVODE)
  third_party,  // another library's integrator judged from outside (SciPy's solve_ivp, the battery's ARKODE)
  user          // a program's or a Python user's own (the default for a SolverInfo a program fills in)
};
std::string_view origin_name(SolverOrigin origin);  // "built-in", "third-party", "user"

struct SolverInfo {
  std::string id;  // [a-z0-9_]+, unique
  SolverKind kind = SolverKind::adaptive;
  int order = 0;                                      // the declared order; what it means is order_kind's
  OrderKind order_kind = OrderKind::fixed;            // exact exactly when kind is exact
  bool dense = false;                                 // output between steps by the method's own interpolant
  bool needs_jacobian = false;                        // requires Problem::jacobian
  bool needs_lti = false;                             // requires Problem::lti
  bool stiff = false;                                 // implicit, built for stiff problems (A- or A(α)-stable)
  MethodClass method_class = MethodClass::multistep;  // an adaptive solver's (see MethodClass)
  // A one-step pair's local error over its estimate, per unit of h x rate: |C_q| / |C_p|, the
  // leading linear error constants of the solution it carries and of its embedding (Hairer–
  // Nørsett–Wanner I, §II.4).  The accuracy rule's bound grows by it where it is above 1 (ARKODE's
  // ARK4(3)7 explicit table: 5.7); 1 where the solver does not say.
  double error_ratio = 1.0;
  std::string family;  // the library it comes from: "Boost.Odeint", "SUNDIALS CVODE", "gyrobench (Eigen)", ...
  std::string description;
  SolverOrigin origin = SolverOrigin::user;
  // Another library's reference implementation that the report's work comparison sets the others
  // against (CVODE's two methods).
  bool peer = false;
};

template <int N>
using SolveFunction = std::function<SolveResult<N>(const Problem<N>&, const SolverOptions&)>;

// The state dimensions the models use: a solver supplies a solve function for each.  A new model
// of another size adds its dimension here and to GYRO_FOR_EACH_DIM, which spells the list for the
// preprocessor (the explicit instantiations of a solve function template); the static_assert
// below holds the two together.
template <int... Ns>
struct Dimensions {
  using Functions = std::tuple<SolveFunction<Ns>...>;
  static constexpr int list[] = {Ns...};
};
using ModelDimensions = Dimensions<2, 4, 6, 8>;
#define GYRO_FOR_EACH_DIM(X) X(2) X(4) X(6) X(8)
namespace detail {
#define GYRO_DIM_ITEM(n) n,
inline constexpr int kDimensionsSpelled[] = {GYRO_FOR_EACH_DIM(GYRO_DIM_ITEM)};
#undef GYRO_DIM_ITEM
constexpr bool same_dimensions() {
  if (std::size(kDimensionsSpelled) != std::size(ModelDimensions::list)) return false;
  for (std::size_t i = 0; i < std::size(kDimensionsSpelled); ++i)
    if (kDimensionsSpelled[i] != ModelDimensions::list[i]) return false;
  return true;
}
static_assert(same_dimensions(), "GYRO_FOR_EACH_DIM must list ModelDimensions");
}  // namespace detail

// A solver: its description (the SolverInfo it is) and one solve function per dimension.  A
// value: the rules, the cases and the sweeps take it as `const Solver&`; nothing needs it to be
// registered (the registry below is the front ends' catalogue of solvers by id).
struct Solver : SolverInfo {
  ModelDimensions::Functions functions;  // one per dimension
  template <int N>
  const SolveFunction<N>& function() const {
    return std::get<SolveFunction<N>>(functions);
  }
  template <int N>
  SolveFunction<N>& function() {
    return std::get<SolveFunction<N>>(functions);
  }
};

namespace detail {
template <class Method, int... Ns>
ModelDimensions::Functions functions_of(const Method& method, Dimensions<Ns...>) {
  return ModelDimensions::Functions(SolveFunction<Ns>(method)...);
}
}  // namespace detail

// A Solver from its description and one method for every dimension: a callable
// `method(const Problem<N>&, const SolverOptions&) -> SolveResult<N>` for each N of
// ModelDimensions, such as a generic lambda around a function template:
//     make_solver(info, [](const auto& p, const SolverOptions& o) { return solve_tsit5(p, o); })
template <class Method>
Solver make_solver(SolverInfo info, const Method& method) {
  Solver s;
  static_cast<SolverInfo&>(s) = std::move(info);
  s.functions = detail::functions_of(method, ModelDimensions{});
  return s;
}

// Whether `id` can name a solver: [a-z0-9_]+.
bool is_solver_id(std::string_view id);

// Throws SolverUsageError, naming the solver, for an id that is not [a-z0-9_]+, a missing solve
// function, or an order that does not fit the kind (an exact solver's order kind is exact and no
// other's is; a fixed-step solver declares a fixed order >= 1, which its order rule judges).
// verify_solver() checks it of the solver it judges, register_solver() of the one it adds, and
// solve() that the solver has the function for the problem's dimension.
void check_solver(const SolverInfo& info, bool has_every_function);
void check_solver(const Solver& solver);

// The catalogue of solvers by id, for the front ends (the command line, the Python module's
// `run`, a program of its own): the built-in solvers, then those a program registers.  A program
// registers its own before it lists or looks up any: the first lookup closes the catalogue, and
// from then on it never changes, so every reference it hands out stays valid for the program's
// life and threads may read it without a lock.  register_solver throws SolverUsageError after
// that, for a solver check_solver refuses, and for an id registered already.
void register_solver(Solver solver);
const std::deque<Solver>& solver_list();
// The solvers gyrobench ships, in their listing's order: the catalogue's first entries (these
// addresses), and what the references of the papers' claims are chosen from
// (verify/reference_solvers.hpp) whatever a program registers.  Reading it does not close the
// catalogue.
const std::vector<const Solver*>& builtin_solvers();
const Solver* find_builtin(std::string_view id);  // one of builtin_solvers(), or nullptr
const Solver* find_solver(std::string_view id);   // nullptr if unknown
// The same for an id that must be known (a test's, an example's): SolverUsageError if unknown.
const Solver& get_solver(std::string_view id);
std::string_view kind_name(SolverKind kind);
std::string_view order_kind_name(OrderKind kind);  // "fixed", "variable", "exact"
// The declared order in words: "order 5", "order 1-12" (variable), "order var." (variable, no
// bound), "exact".
std::string order_text(const SolverInfo& info);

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

// The steps a solve may take: max_steps per solve plus 10 per piece of the time line (`pieces`:
// its breakpoints and jumps), so that a recorded track of 10^6 samples, each piece at least one
// step, is no hopeless tolerance.  Saturates instead of overflowing.
inline long step_budget(long max_steps, long pieces) {
  return max_steps > std::numeric_limits<long>::max() / 2 - 10 * pieces ? max_steps : max_steps + 10 * pieces;
}

// Solve `problem` with `solver`.  Returns status not_applicable (with the reason) when the
// solver cannot treat the problem, failed when the integration broke down (step limit,
// non-finite state, a SolveFailure or odeint's step-size error from the solver).  Throws
// SolverUsageError for a solver check_solver refuses or options outside its range.
template <int N>
SolveResult<N> solve(const Solver& solver, const Problem<N>& problem, const SolverOptions& opt);

}  // namespace gyro
