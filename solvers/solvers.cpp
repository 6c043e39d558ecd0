#include "gyrobench/solvers/solvers.hpp"

#include <tuple>

#include "gyrobench/solvers/timeline.hpp"

#include <boost/numeric/odeint/util/odeint_error.hpp>

#include <cmath>
#include <deque>
#include <limits>
#include <mutex>
#include <shared_mutex>

namespace gyro {

std::vector<Solver> builtin_solvers();  // builtin_solvers.cpp

namespace {

// Appended to, never reordered or erased: deques keep every element where it is.  The mutex
// orders a registration against every lookup, in whatever thread.
struct Registry {
  std::shared_mutex mutex;
  std::deque<Solver> solvers;
  std::deque<SolverInfo> infos;
};

void add(Registry& r, Solver s) {
  const std::string& id = s.info.id;
  if (!is_solver_id(id)) throw SolverUsageError("register_solver: the id '" + id + "' is not [a-z0-9_]+");
  for (const auto& t : r.solvers)
    if (t.info.id == id) throw SolverUsageError("register_solver: a solver '" + id + "' is registered already");
  const bool exact = s.info.kind == SolverKind::exact;
  if (exact != (s.info.order_kind == OrderKind::exact))
    throw SolverUsageError("register_solver: solver '" + id + "': its order kind is exact exactly when its kind is");
  if (s.info.kind == SolverKind::fixed_step && (s.info.order_kind != OrderKind::fixed || s.info.order < 1))
    throw SolverUsageError("register_solver: solver '" + id +
                           "' is fixed-step: it declares a fixed order of 1 or more (the order rule judges it)");
  if (!std::apply([](const auto&... f) { return (static_cast<bool>(f) && ...); }, s.functions))
    throw SolverUsageError("register_solver: solver '" + id + "' lacks a solve function for a dimension");
  r.infos.push_back(s.info);
  r.solvers.push_back(std::move(s));
}

Registry& registry() {
  static Registry r;
  static const bool filled = [] {
    for (auto& s : builtin_solvers()) add(r, std::move(s));
    return true;
  }();
  (void)filled;
  return r;
}

const Solver* find(std::string_view id) {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  for (const auto& s : r.solvers)
    if (s.info.id == id) return &s;
  return nullptr;
}

}  // namespace

bool is_solver_id(std::string_view id) {
  bool plain = !id.empty();
  for (char c : id) plain &= (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  return plain;
}

void register_solver(Solver solver) {
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  add(r, std::move(solver));
}

SolverList solver_list() {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  std::vector<const SolverInfo*> l;
  l.reserve(r.infos.size());
  for (const auto& s : r.infos) l.push_back(&s);
  return SolverList(std::move(l));
}

const SolverInfo* find_solver(std::string_view id) {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  for (const auto& s : r.infos)
    if (s.id == id) return &s;
  return nullptr;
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
SolveResult<N> solve(std::string_view id, const Problem<N>& problem, const SolverOptions& opt) {
  const Solver* s = find(id);
  if (!s) throw SolverUsageError("unknown solver '" + std::string(id) + "'");
  check_options(s->info, opt);
  // What any solver needs but lacks is "not applicable", whoever wrote the solver.
  if (std::string why = not_applicable_reason(s->info, problem); !why.empty()) {
    SolveResult<N> r;
    r.status = SolveStatus::not_applicable;
    r.message = std::move(why);
    return r;
  }
  SolverOptions o = opt;
  o.max_steps = step_budget(opt.max_steps, static_cast<long>(problem.breakpoints.size() + problem.jumps.size()));
  try {
    return s->template function<N>()(problem, o);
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

#define GYRO_INST(n) template SolveResult<n> solve<n>(std::string_view, const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro
