// Boost.Odeint's steppers as a user would wrap them against the installed headers: every
// explicit fixed-step stepper (euler, modified_midpoint, runge_kutta4_classic, the embedded
// pairs' steppers taken at a fixed step, adams_bashforth_moulton of 1 to 8 steps), and the
// controlled pairs and Bulirsch–Stoer's dense-output stepper through integrate_times.
//
// Fixed steps: between two stops (an output time, a piece's end) ceil(L/dt) equal steps, as
// odeint's integrate_n_steps takes them; a multistep stepper keeps its history while the step
// stays the same and starts afresh (reset(), its own extrapolation start) where it changes.
#include "battery.hpp"
#include "march.hpp"

#include <fmt/format.h>

#include <cmath>
#include <type_traits>

namespace gyro::battery {

namespace {

template <class T>
concept Resettable = requires(T& s) {
  s.reset();
};

template <int N, class Stepper>
SolveResult<N> march_equal(const Problem<N>& p, const SolverOptions& opt) {
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    Stepper st;
    if constexpr (Resettable<Stepper>) st.reset();
    double t = q.a, h_prev = 0;
    const std::vector<double> stops = piece_stops(q.b, q.ot, q.n_out);
    for (std::size_t k = 0; k < stops.size(); ++k) {
      const double len = stops[k] - t;
      if (len > 0) {
        const double n = std::max(1.0, std::ceil(len / opt.dt - 1e-9));
        const double h = len / n;
        // A new step length (not the last bit of rounding in len / n) starts the history afresh.
        if constexpr (Resettable<Stepper>)
          if (std::abs(h - h_prev) > 1e-12 * h) st.reset();
        h_prev = h;
        for (double i = 0; i < n; ++i) {
          q.budget.spend();
          st.do_step(q.sys, q.x, t + i * h, h);
          ++q.counters.steps_accepted;
        }
        t = stops[k];
      }
      if (k < q.n_out) q.ox[k] = q.x;
    }
  });
}

template <int N>
using S = State<N>;

template <int N>
SolveResult<N> euler(const Problem<N>& p, const SolverOptions& o) {
  return march_equal<N, odeint::euler<S<N>>>(p, o);
}
template <int N>
SolveResult<N> midpoint(const Problem<N>& p, const SolverOptions& o) {
  return march_equal<N, odeint::modified_midpoint<S<N>>>(p, o);
}
template <int N>
SolveResult<N> rk4_classic(const Problem<N>& p, const SolverOptions& o) {
  return march_equal<N, odeint::runge_kutta4_classic<S<N>>>(p, o);
}
template <int N>
SolveResult<N> cash_karp_fixed(const Problem<N>& p, const SolverOptions& o) {
  return march_equal<N, odeint::runge_kutta_cash_karp54<S<N>>>(p, o);
}
template <int N>
SolveResult<N> dopri5_fixed(const Problem<N>& p, const SolverOptions& o) {
  return march_equal<N, odeint::runge_kutta_dopri5<S<N>>>(p, o);
}
template <int N>
SolveResult<N> fehlberg78_fixed(const Problem<N>& p, const SolverOptions& o) {
  return march_equal<N, odeint::runge_kutta_fehlberg78<S<N>>>(p, o);
}
template <int Steps, int N>
SolveResult<N> abm(const Problem<N>& p, const SolverOptions& o) {
  return march_equal<N, odeint::adams_bashforth_moulton<Steps, S<N>>>(p, o);
}
template <int N>
SolveResult<N> controlled_cash_karp(const Problem<N>& p, const SolverOptions& o) {
  return march_times<N>(
      p, o, [](double a, double r) { return odeint::make_controlled(a, r, odeint::runge_kutta_cash_karp54<S<N>>()); });
}
template <int N>
SolveResult<N> controlled_fehlberg78(const Problem<N>& p, const SolverOptions& o) {
  return march_times<N>(
      p, o, [](double a, double r) { return odeint::make_controlled(a, r, odeint::runge_kutta_fehlberg78<S<N>>()); });
}
template <int N>
SolveResult<N> controlled_dopri5(const Problem<N>& p, const SolverOptions& o) {
  return march_times<N>(
      p, o, [](double a, double r) { return odeint::make_controlled(a, r, odeint::runge_kutta_dopri5<S<N>>()); });
}
template <int N>
SolveResult<N> bulirsch_stoer_dense(const Problem<N>& p, const SolverOptions& o) {
  return march_times<N>(p, o, [](double a, double r) { return odeint::bulirsch_stoer_dense_out<S<N>>(a, r); });
}

SolverInfo odeint_info(std::string id, SolverKind kind, int order, std::string what) {
  SolverInfo s;
  s.id = std::move(id);
  s.kind = kind;
  s.order = order;
  if (kind == SolverKind::adaptive) s.method_class = MethodClass::one_step;
  if (order == 0) s.order_kind = OrderKind::variable;
  s.family = "Boost.Odeint (battery)";
  s.description = std::move(what);
  return s;
}

template <int Steps>
Solver abm_solver() {
  return make_solver(odeint_info(fmt::format("odeint_abm{}", Steps), SolverKind::fixed_step, Steps,
                                 fmt::format("odeint adams_bashforth_moulton<{}> (its extrapolation start), equal "
                                             "steps between stops, reset where the step changes",
                                             Steps)),
                     [](const auto& p, const SolverOptions& o) { return abm<Steps>(p, o); });
}

}  // namespace

std::vector<Listed> odeint_stepper_solvers() {
  constexpr auto F = SolverKind::fixed_step, A = SolverKind::adaptive;
  const std::string abm_order_5 =
      "finding: Boost 1.74's adams_bashforth_moulton of 6 to 8 steps measures order 5.0 on r3-fixed-base and "
      "r6-schuler (4.96-5.04), its 1 to 5 steps their own order";
  std::vector<Listed> out = {
      {make_solver(odeint_info("odeint_euler", F, 1, "odeint euler, equal steps between stops"),
                   [](const auto& p, const SolverOptions& o) { return euler(p, o); })},
      {make_solver(odeint_info("odeint_modified_midpoint", F, 2, "odeint modified_midpoint (2 substeps), equal steps"),
                   [](const auto& p, const SolverOptions& o) { return midpoint(p, o); })},
      {make_solver(odeint_info("odeint_rk4_classic", F, 4, "odeint runge_kutta4_classic, equal steps"),
                   [](const auto& p, const SolverOptions& o) { return rk4_classic(p, o); })},
      {make_solver(odeint_info("odeint_cash_karp54_fixed", F, 5, "odeint runge_kutta_cash_karp54 at a fixed step"),
                   [](const auto& p, const SolverOptions& o) { return cash_karp_fixed(p, o); })},
      {make_solver(odeint_info("odeint_dopri5_fixed", F, 5, "odeint runge_kutta_dopri5 at a fixed step"),
                   [](const auto& p, const SolverOptions& o) { return dopri5_fixed(p, o); })},
      {make_solver(odeint_info("odeint_fehlberg78_fixed", F, 8, "odeint runge_kutta_fehlberg78 at a fixed step"),
                   [](const auto& p, const SolverOptions& o) { return fehlberg78_fixed(p, o); })},
      {abm_solver<1>()},
      {abm_solver<2>()},
      {abm_solver<3>()},
      {abm_solver<4>()},
      {abm_solver<5>()},
      {abm_solver<6>(), abm_order_5},
      {abm_solver<7>(), abm_order_5},
      {abm_solver<8>(), abm_order_5},
      {make_solver(odeint_info("odeint_controlled_cash_karp54", A, 5,
                               "odeint integrate_times with make_controlled(atol, rtol, runge_kutta_cash_karp54)"),
                   [](const auto& p, const SolverOptions& o) { return controlled_cash_karp(p, o); })},
      {make_solver(odeint_info("odeint_controlled_fehlberg78", A, 8,
                               "odeint integrate_times with make_controlled(atol, rtol, runge_kutta_fehlberg78)"),
                   [](const auto& p, const SolverOptions& o) { return controlled_fehlberg78(p, o); })},
      {make_solver(odeint_info("odeint_controlled_dopri5", A, 5,
                               "odeint integrate_times with make_controlled(atol, rtol, runge_kutta_dopri5)"),
                   [](const auto& p, const SolverOptions& o) { return controlled_dopri5(p, o); })},
      {make_solver(odeint_info("odeint_bulirsch_stoer_dense", A, 0,
                               "odeint integrate_times with bulirsch_stoer_dense_out(atol, rtol)"),
                   [](const auto& p, const SolverOptions& o) { return bulirsch_stoer_dense(p, o); }),
       "finding: bulirsch_stoer_dense_out's outputs at rtol 1e-10 on r4-rolling are 1.2e-6 off (its tolerance "
       "slope 1.02), where bulirsch_stoer landing on them is 1e-16 of its bound"},
  };
  return out;
}

}  // namespace gyro::battery
