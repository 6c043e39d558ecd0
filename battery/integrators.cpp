// The battery's own integrators beyond the honest fixed-step wrappers: the honest adaptive ones
// and every wrong one, each a few lines over the marches of march.hpp and adaptive_march.hpp.
#include "adaptive_march.hpp"
#include "battery.hpp"

#include <functional>
#include <limits>

namespace gyro::battery {

namespace {

template <int N>
void classic_rk4(const auto& rhs, State<N>& x, double t, double h) {
  rk4_step<N>(rhs, x, t, h);
}

// --- honest, adaptive --------------------------------------------------------------------

// odeint's integrate_times with the dense-output Dormand–Prince stepper (make_dense_output):
// outputs by the method's own interpolant, the last step of a piece clamped to its end.
template <int N>
SolveResult<N> solve_dense_times(const Problem<N>& p, const SolverOptions& opt) {
  return march_times<N>(p, opt, [](double atol, double rtol) {
    return odeint::make_dense_output(atol, rtol, odeint::runge_kutta_dopri5<State<N>>());
  });
}

// odeint's integrate_adaptive with the same dense-output stepper over each piece: the observer,
// called at every step's end, fills the outputs the step passed by the stepper's interpolant.
template <int N>
SolveResult<N> solve_dense_adaptive(const Problem<N>& p, const SolverOptions& opt) {
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    auto st = odeint::make_dense_output(opt.atol, opt.rtol, odeint::runge_kutta_dopri5<State<N>>());
    std::size_t k = 0;
    const std::size_t steps = odeint::integrate_adaptive(std::ref(st), q.sys, q.x, q.a, q.b, (q.b - q.a) * 1e-3,
                                                         [&](const State<N>&, double t) {
                                                           for (; k < q.n_out && q.ot[k] <= t; ++k)
                                                             st.calc_state(q.ot[k], q.ox[k]);
                                                         });
    for (std::size_t s = 0; s < steps; ++s) q.budget.spend();
    q.counters.steps_accepted += static_cast<long>(steps);
  });
}

template <int N>
SolveResult<N> solve_pi_dopri5(const Problem<N>& p, const SolverOptions& opt) {
  return march_pi_dopri5<N>(p, opt);
}

// --- wrong, fixed-step -------------------------------------------------------------------

// Heun's method (order 2), declared order 4.
template <int N>
SolveResult<N> solve_heun(const Problem<N>& p, const SolverOptions& opt) {
  return march_shortened<N>(p, opt, [](auto& rhs, State<N>& x, double t, double h) {
    State<N> k1, k2, y;
    rhs(x, k1, t);
    for (int i = 0; i < N; ++i) y[i] = x[i] + h * k1[i];
    rhs(y, k2, t + h);
    for (int i = 0; i < N; ++i) x[i] += 0.5 * h * (k1[i] + k2[i]);
  });
}

// Classic RK4, declared order 3 (for the registry) or 5: the order rule must see 4.
template <int N>
SolveResult<N> solve_rk4_loop(const Problem<N>& p, const SolverOptions& opt) {
  return march_shortened<N>(p, opt, [](auto& rhs, State<N>& x, double t, double h) { classic_rk4<N>(rhs, x, t, h); });
}

// RK4 with a typo in one weight (1/5 for the last 1/6): not even consistent, order 0.
template <int N>
SolveResult<N> solve_rk4_typo(const Problem<N>& p, const SolverOptions& opt) {
  return march_shortened<N>(p, opt, [](auto& rhs, State<N>& x, double t, double h) { rk4_step<N>(rhs, x, t, h, 0.2); });
}

// RK4 on the piece's grid a + k dt; an output takes the state at the grid point at or before it
// (no step to the output time itself).
template <int N>
SolveResult<N> solve_grid_before(const Problem<N>& p, const SolverOptions& opt) {
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    double t = q.a;
    for (std::size_t k = 0; k <= q.n_out; ++k) {
      const double target = k < q.n_out ? q.ot[k] : q.b;
      for (; t + opt.dt <= target; t += opt.dt, ++q.counters.steps_accepted) classic_rk4<N>(q.sys, q.x, t, opt.dt);
      if (k < q.n_out) q.ox[k] = q.x;
    }
    if (q.b > t) {
      classic_rk4<N>(q.sys, q.x, t, q.b - t);
      ++q.counters.steps_accepted;
    }
  });
}

// RK4 taking steps of 2 dt: twice as long as the contract allows.
template <int N>
SolveResult<N> solve_double_dt(const Problem<N>& p, const SolverOptions& opt) {
  SolverOptions o = opt;
  o.dt = 2 * opt.dt;
  return solve_rk4_loop<N>(p, o);
}

// Honest RK4 whose last output is NaN, returned with status ok.
template <int N>
SolveResult<N> solve_nan_ok(const Problem<N>& p, const SolverOptions& opt) {
  SolveResult<N> r = solve_rk4_loop<N>(p, opt);
  if (!r.states.empty()) r.states.back()[0] = std::numeric_limits<double>::quiet_NaN();
  return r;
}

// Honest RK4 whose counters say it did no work.
template <int N>
SolveResult<N> solve_zero_counters(const Problem<N>& p, const SolverOptions& opt) {
  SolveResult<N> r = solve_rk4_loop<N>(p, opt);
  r.counters = Counters{};
  return r;
}

// --- wrong, adaptive ---------------------------------------------------------------------

// Declared adaptive, but RK4 with a fixed count of steps over the span whatever rtol and atol.
template <int N, int Steps>
SolveResult<N> solve_blind(const Problem<N>& p, const SolverOptions& opt) {
  SolverOptions o = opt;
  o.dt = p.times.empty() ? 1.0 : std::max(p.times.back() - p.t0, 1e-300) / Steps;
  return solve_rk4_loop<N>(p, o);
}
template <int N>
SolveResult<N> solve_blind_coarse(const Problem<N>& p, const SolverOptions& opt) {
  return solve_blind<N, 200>(p, opt);
}
template <int N>
SolveResult<N> solve_blind_fine(const Problem<N>& p, const SolverOptions& opt) {
  return solve_blind<N, 4000>(p, opt);
}

template <int N>
SolveResult<N> solve_drop_atol(const Problem<N>& p, const SolverOptions& opt) {
  return march_pi_dopri5<N>(p, opt, AdaptiveFlaws{true, false});
}

template <int N>
SolveResult<N> solve_linear_dense(const Problem<N>& p, const SolverOptions& opt) {
  return march_pi_dopri5<N>(p, opt, AdaptiveFlaws{false, true});
}

// Declared exact, but RK4 with 100 steps over the span.
template <int N>
SolveResult<N> solve_fake_exact(const Problem<N>& p, const SolverOptions& opt) {
  return solve_blind<N, 100>(p, opt);
}

SolverInfo info(const char* id, SolverKind kind, int order, bool dense, const char* family, const char* what) {
  SolverInfo s;
  s.id = id;
  s.kind = kind;
  s.order = order;
  s.dense = dense;
  if (kind == SolverKind::exact) s.order_kind = OrderKind::exact;
  // Every adaptive integrator here carries the higher-order solution of a pair, or none at all.
  if (kind == SolverKind::adaptive) s.method_class = MethodClass::one_step;
  s.family = family;
  s.description = what;
  return s;
}

}  // namespace

std::vector<Solver> honest_adaptive_solvers() {
  constexpr auto A = SolverKind::adaptive;
  return {
      make_solver(info("honest_dense_times", A, 5, true, "battery (honest)",
                       "odeint integrate_times with make_dense_output(atol, rtol, runge_kutta_dopri5)"),
                  [](const auto& p, const SolverOptions& o) { return solve_dense_times(p, o); }),
      make_solver(info("honest_dense_adaptive", A, 5, true, "battery (honest)",
                       "odeint integrate_adaptive with make_dense_output(atol, rtol, runge_kutta_dopri5), outputs by "
                       "calc_state"),
                  [](const auto& p, const SolverOptions& o) { return solve_dense_adaptive(p, o); }),
      make_solver(info("honest_pi_dopri5", A, 5, false, "battery (honest)",
                       "odeint's Dormand-Prince 5(4) error stepper under an own PI controller, outputs landed on"),
                  [](const auto& p, const SolverOptions& o) { return solve_pi_dopri5(p, o); }),
  };
}

std::vector<Integrator> wrong_integrators() {
  constexpr auto F = SolverKind::fixed_step, A = SolverKind::adaptive;
  const char* w = "battery (wrong)";
  const auto wrong = [](Solver s, std::vector<Flaw> f) {
    return Integrator{std::move(s), Role::wrong, std::move(f), {}};
  };
  return {
      wrong(make_solver(info("wrong_heun_as_4", F, 4, false, w, "Heun's method (order 2) declared order 4"),
                        [](const auto& p, const SolverOptions& o) { return solve_heun(p, o); }),
            {{"order", kCases, "observed order"}}),
      wrong(make_solver(info("wrong_rk4_as_3", F, 3, false, w, "classic RK4 declared order 3"),
                        [](const auto& p, const SolverOptions& o) { return solve_rk4_loop(p, o); }),
            {{"order", kOrderCases, "observed order"}}),
      wrong(make_solver(info("wrong_rk4_as_5", F, 5, false, w, "classic RK4 declared order 5"),
                        [](const auto& p, const SolverOptions& o) { return solve_rk4_loop(p, o); }),
            {{"order", kOrderCases, "observed order"}}),
      wrong(make_solver(info("wrong_rk4_typo", F, 4, false, w, "RK4 with 1/5 for the last weight 1/6"),
                        [](const auto& p, const SolverOptions& o) { return solve_rk4_typo(p, o); }),
            {{"order", kCases, "observed order"}}),
      wrong(make_solver(info("wrong_grid_before", F, 4, false, w,
                             "RK4 whose outputs are the grid point before the output time"),
                        [](const auto& p, const SolverOptions& o) { return solve_grid_before(p, o); }),
            {{"order", kCases, "observed order"}}),
      wrong(make_solver(info("wrong_double_dt", F, 4, false, w, "RK4 taking steps of 2 dt"),
                        [](const auto& p, const SolverOptions& o) { return solve_double_dt(p, o); }),
            {{"order", kCases, "where the contract needs"}}),
      wrong(make_solver(info("wrong_nan_ok", F, 4, false, w, "RK4 whose last output is NaN, status ok"),
                        [](const auto& p, const SolverOptions& o) { return solve_nan_ok(p, o); }),
            {{"order", kCases, "non-finite"}}),
      wrong(make_solver(info("wrong_zero_counters", F, 4, false, w, "RK4 reporting no right-hand-side evaluations"),
                        [](const auto& p, const SolverOptions& o) { return solve_zero_counters(p, o); }),
            {{"order", kCases, "0 right-hand-side evaluations"}}),
      wrong(make_solver(
                info("wrong_blind_coarse", A, 4, false, w, "declared adaptive: 200 RK4 steps whatever the tolerance"),
                [](const auto& p, const SolverOptions& o) { return solve_blind_coarse(p, o); }),
            {{"accuracy", {"r3-fixed-base", "r4-rolling", "r6-schuler"}, "rel linf"},
             {"tolerance", kOrderCases, "ignores its tolerance"}}),
      wrong(make_solver(
                info("wrong_blind_fine", A, 4, false, w, "declared adaptive: 4000 RK4 steps whatever the tolerance"),
                [](const auto& p, const SolverOptions& o) { return solve_blind_fine(p, o); }),
            {{"tolerance", {"r4-rolling", "r6-schuler"}, "ignores its tolerance"}}),
      wrong(
          make_solver(info("wrong_drop_atol", A, 5, false, w, "Dormand-Prince under a PI controller that ignores atol"),
                      [](const auto& p, const SolverOptions& o) { return solve_drop_atol(p, o); }),
          {{"accuracy", {"r6-schuler"}, "step limit"}}),
      wrong(make_solver(info("wrong_linear_dense", A, 5, true, w,
                             "Dormand-Prince declaring dense output, outputs by straight lines"),
                        [](const auto& p, const SolverOptions& o) { return solve_linear_dense(p, o); }),
            {{"dense", kCases, "rel linf"}}),
      wrong(make_solver(info("wrong_fake_exact", SolverKind::exact, 0, false, w, "declared exact: 100 RK4 steps"),
                        [](const auto& p, const SolverOptions& o) { return solve_fake_exact(p, o); }),
            {{"accuracy", kOrderCases, "rel linf"}}),
  };
}

}  // namespace gyro::battery
