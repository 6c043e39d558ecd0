#include "gyrobench/solvers/solvers.hpp"

#include <tuple>

#include "gyrobench/solvers/timeline.hpp"

#include <boost/numeric/odeint/util/odeint_error.hpp>

#include <atomic>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>

namespace gyro {

std::vector<Solver> make_builtin_solvers();  // builtin_solvers.cpp

namespace {

// Filled with the built-in solvers on first use, appended to by register_solver until the first
// lookup closes it, never changed after: a lookup that sees `closed` reads it without the lock
// (the release store publishes every append made before it).  A deque: an append moves no
// solver, so the built-ins' addresses (builtin_solvers) hold while a program registers its own.
struct Registry {
  std::mutex mutex;
  std::atomic<bool> closed{false};
  std::deque<Solver> solvers;
  std::vector<const Solver*> builtins;
};

void add(Registry& r, Solver s) {
  check_solver(s);
  for (const auto& t : r.solvers)
    if (t.id == s.id) throw SolverUsageError("register_solver: a solver '" + s.id + "' is registered already");
  r.solvers.push_back(std::move(s));
}

Registry& registry() {
  static Registry r;
  static const bool filled = [] {
    for (Solver& s : make_builtin_solvers()) add(r, std::move(s));
    for (const Solver& s : r.solvers) r.builtins.push_back(&s);
    return true;
  }();
  (void)filled;
  return r;
}

// The catalogue, closed from now on.
const std::deque<Solver>& closed_registry() {
  Registry& r = registry();
  if (!r.closed.load(std::memory_order_acquire)) {
    std::lock_guard lock(r.mutex);
    r.closed.store(true, std::memory_order_release);
  }
  return r.solvers;
}

}  // namespace

const std::vector<const Solver*>& builtin_solvers() { return registry().builtins; }

const Solver* find_builtin(std::string_view id) {
  for (const Solver* s : builtin_solvers())
    if (s->id == id) return s;
  return nullptr;
}

bool is_solver_id(std::string_view id) {
  bool plain = !id.empty();
  for (char c : id) plain &= (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  return plain;
}

void check_solver(const SolverInfo& info, bool has_every_function) {
  const std::string& id = info.id;
  if (!is_solver_id(id)) throw SolverUsageError("solver id '" + id + "' is not [a-z0-9_]+");
  const bool exact = info.kind == SolverKind::exact;
  if (exact != (info.order_kind == OrderKind::exact))
    throw SolverUsageError("solver '" + id + "': its order kind is exact exactly when its kind is");
  if (info.kind == SolverKind::fixed_step && (info.order_kind != OrderKind::fixed || info.order < 1))
    throw SolverUsageError("solver '" + id +
                           "' is fixed-step: it declares a fixed order of 1 or more (the order rule judges it)");
  if (!has_every_function) throw SolverUsageError("solver '" + id + "' lacks a solve function for a dimension");
}

void check_solver(const Solver& s) {
  check_solver(s, std::apply([](const auto&... f) { return (static_cast<bool>(f) && ...); }, s.functions));
}

void register_solver(Solver solver) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  if (r.closed.load(std::memory_order_relaxed))
    throw SolverUsageError("register_solver: '" + solver.id +
                           "' comes too late: solvers are registered before the first lookup or listing");
  try {
    add(r, std::move(solver));
  } catch (const SolverUsageError& e) {
    const std::string what = e.what();
    throw SolverUsageError(what.rfind("register_solver", 0) == 0 ? what : "register_solver: " + what);
  }
}

const std::deque<Solver>& solver_list() { return closed_registry(); }

const Solver* find_solver(std::string_view id) {
  for (const auto& s : closed_registry())
    if (s.id == id) return &s;
  return nullptr;
}

const Solver& get_solver(std::string_view id) {
  const Solver* s = find_solver(id);
  if (!s) throw SolverUsageError("unknown solver '" + std::string(id) + "'");
  return *s;
}

std::string_view order_kind_name(OrderKind kind) {
  switch (kind) {
    case OrderKind::fixed:
      return "fixed";
    case OrderKind::variable:
      return "variable";
    case OrderKind::exact:
      return "exact";
  }
  return "fixed";
}

std::string order_text(const SolverInfo& info) {
  switch (info.order_kind) {
    case OrderKind::exact:
      return "exact";
    case OrderKind::variable:
      return info.order > 0 ? "order 1-" + std::to_string(info.order) : std::string("order var.");
    case OrderKind::fixed:
      break;
  }
  return "order " + std::to_string(info.order);
}

std::string_view origin_name(SolverOrigin origin) {
  switch (origin) {
    case SolverOrigin::built_in:
      return "built-in";
    case SolverOrigin::third_party:
      return "third-party";
    case SolverOrigin::user:
      break;
  }
  return "user";
}

std::string_view kind_name(SolverKind kind) {
  switch (kind) {
    case SolverKind::fixed_step:
      return "fixed-step";
    case SolverKind::adaptive:
      return "adaptive";
    case SolverKind::exact:
      return "exact";
  }
  return "?";
}

void check_options(const SolverInfo& info, const SolverOptions& opt) {
  if (info.kind == SolverKind::fixed_step && !(opt.dt > 0 && std::isfinite(opt.dt)))
    throw SolverUsageError("solver " + info.id + " needs a step size dt > 0");
  if (info.kind == SolverKind::adaptive) {
    // Below 1e-15 the controller asks for more than double precision can give.
    if (!(opt.rtol >= 1e-15 && opt.rtol < 1)) throw SolverUsageError("rtol must lie in [1e-15, 1)");
    if (!(opt.atol >= 0 && opt.atol < 1) || (opt.atol == 0 && opt.rtol == 0))
      throw SolverUsageError("atol must lie in [0, 1)");
  }
  if (opt.max_steps <= 0) throw SolverUsageError("max_steps must be positive");
}

template <int N>
SolveResult<N> solve(const Solver& s, const Problem<N>& problem, const SolverOptions& opt) {
  if (!s.template function<N>()) check_solver(s);  // names what is missing
  check_options(s, opt);
  // What any solver needs but lacks is "not applicable", whoever wrote the solver.
  if (std::string why = not_applicable_reason(s, problem); !why.empty()) {
    SolveResult<N> r;
    r.status = SolveStatus::not_applicable;
    r.message = std::move(why);
    return r;
  }
  SolverOptions o = opt;
  o.max_steps = step_budget(opt.max_steps, static_cast<long>(problem.breakpoints.size() + problem.jumps.size()));
  try {
    return s.template function<N>()(problem, o);
  } catch (const SolveFailure& e) {
    SolveResult<N> r;
    r.status = SolveStatus::failed;
    r.message = e.what();
    return r;
  } catch (const boost::numeric::odeint::step_adjustment_error& e) {
    SolveResult<N> r;
    r.status = SolveStatus::failed;
    r.message = std::string("step size control failed: ") + e.what();
    return r;
  }
}

#define GYRO_INST(n) template SolveResult<n> solve<n>(const Solver&, const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro
