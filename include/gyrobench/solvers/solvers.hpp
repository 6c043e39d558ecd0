// The solver registry: solvers are values.  A Solver is its description (SolverInfo: id, kind,
// declared order, what it needs) and one solve function per problem dimension the models use.
// The built-in solvers are listed once (builtin_solvers.cpp); a program that brings its own
// integrator calls register_solver() before it lists or solves anything, and from then on its
// solver is run, verified and reported like every built-in one.
#pragma once

#include "gyrobench/solvers/solve_types.hpp"

#include <cstddef>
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
  std::string family;  // the library it comes from: "Boost.Odeint", "SUNDIALS CVODE", "gyrobench", ...
  std::string description;
};

template <int N>
using SolveFunction = std::function<SolveResult<N>(const Problem<N>&, const SolverOptions&)>;

// The state dimensions the models use: a solver supplies a solve function for each.  A new model
// of another size adds its dimension here, and to the two macros below, which spell the list for
// the preprocessor (explicit instantiations, the functions of one template).
template <int... Ns>
struct Dimensions {
  using Functions = std::tuple<SolveFunction<Ns>...>;
};
using ModelDimensions = Dimensions<2, 4, 6, 8>;
#define GYRO_FOR_EACH_DIM(X) X(2) X(4) X(6) X(8)
// The instantiations of a solve function template for every dimension, in ModelDimensions'
// order: make_solver(info, GYRO_SOLVE_FUNCTIONS(solve_tsit5)).
#define GYRO_SOLVE_FUNCTIONS(fn) fn<2>, fn<4>, fn<6>, fn<8>

struct Solver {
  SolverInfo info;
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

// A Solver from its description and one solve function per dimension, usually the
// instantiations of one function template: make_solver(info, GYRO_SOLVE_FUNCTIONS(solve_tsit5)).
template <class... F>
Solver make_solver(SolverInfo info, F&&... per_dimension) {
  static_assert(sizeof...(F) == std::tuple_size_v<ModelDimensions::Functions>, "one solve function per dimension");
  return Solver{std::move(info), ModelDimensions::Functions(std::forward<F>(per_dimension)...)};
}

// Whether `id` can name a solver: [a-z0-9_]+.
bool is_solver_id(std::string_view id);

// Adds a solver.  Throws SolverUsageError for an id that is empty, not [a-z0-9_]+, or already
// registered, for a missing solve function, or for an order that does not fit the kind (an exact
// solver's order kind is exact and no other's is; a fixed-step solver declares a fixed order >= 1,
// which its order rule judges).  The registry only grows, and safely under threads: a
// registration moves no solver, so every reference solver_list() and find_solver() return stays
// valid for the program's life, and a solve in one thread may run while another registers.
void register_solver(Solver solver);

// The solvers registered when it was called, in registration order: a copy of the list (the
// registry may grow meanwhile), whose elements are the registry's own SolverInfo.
class SolverList {
 public:
  // Walks the list's pointers, yielding each SolverInfo.
  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = SolverInfo;
    using difference_type = std::ptrdiff_t;
    using pointer = const SolverInfo*;
    using reference = const SolverInfo&;
    explicit const_iterator(std::vector<const SolverInfo*>::const_iterator it) : it_(it) {}
    reference operator*() const { return **it_; }
    pointer operator->() const { return *it_; }
    const_iterator& operator++() {
      ++it_;
      return *this;
    }
    bool operator==(const const_iterator& o) const { return it_ == o.it_; }
    bool operator!=(const const_iterator& o) const { return it_ != o.it_; }

   private:
    std::vector<const SolverInfo*>::const_iterator it_;
  };
  explicit SolverList(std::vector<const SolverInfo*> infos) : infos_(std::move(infos)) {}
  const_iterator begin() const { return const_iterator(infos_.begin()); }
  const_iterator end() const { return const_iterator(infos_.end()); }
  std::size_t size() const { return infos_.size(); }
  bool empty() const { return infos_.empty(); }
  const SolverInfo& operator[](std::size_t i) const { return *infos_[i]; }

 private:
  std::vector<const SolverInfo*> infos_;
};
SolverList solver_list();
const SolverInfo* find_solver(std::string_view id);  // nullptr if unknown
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

// Solve `problem` with solver `id`.  Returns status not_applicable (with the reason) when the
// solver cannot treat the problem, failed when the integration broke down (step limit,
// non-finite state).  Throws SolverUsageError for an unknown id or invalid options.
template <int N>
SolveResult<N> solve(std::string_view id, const Problem<N>& problem, const SolverOptions& opt);

}  // namespace gyro
