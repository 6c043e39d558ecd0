// Tsit5 on gyrobench's problem type.  Everything a solver needs comes from the installed
// headers: the Problem and its pieces (gyrobench/ode/problem.hpp), the registry
// (gyrobench/solvers/solvers.hpp), and walk_timeline, which hands each smooth piece of the time
// line, with that piece's own right-hand side, to the method (gyrobench/solvers/timeline.hpp).
//
// The step: 7 stages, the 5th-order solution is the 7th stage's argument (FSAL); the error is
// the difference to the embedded 4th-order solution, sum_i btilde_i k_i.  Control as in Hairer,
// Nørsett & Wanner: err = max_i |e_i| / (atol + rtol max(|x_i|, |x_new_i|)), a step accepted
// when err <= 1, the next h = h min(5, max(0.2, 0.9 err^(-1/5))).  A step is shortened to land
// on the next output time or the piece's end exactly.
#include "tsit5.hpp"

#include <gyrobench/solvers/timeline.hpp>

#include <algorithm>
#include <cmath>

namespace own {

namespace {

// Tsitouras (2011), Table 1: nodes c, the matrix a (row i: a_i1 .. a_i,i-1), weights b (= the
// last row of a: FSAL) and btilde = b - bhat, the error weights (the published bhat has the
// sign of its 7th entry reversed; only |error| matters here).
constexpr double c2 = 0.161, c3 = 0.327, c4 = 0.9, c5 = 0.9800255409045097;
constexpr double a21 = 0.161;
constexpr double a31 = -0.008480655492356989, a32 = 0.335480655492357;
constexpr double a41 = 2.897153057105493, a42 = -6.359448489975075, a43 = 4.3622954328695815;
constexpr double a51 = 5.325864828439257, a52 = -11.748883564062828, a53 = 7.4955393428898365,
                 a54 = -0.09249506636175525;
constexpr double a61 = 5.86145544294642, a62 = -12.92096931784711, a63 = 8.159367898576159, a64 = -0.071584973281401,
                 a65 = -0.028269050394068383;
constexpr double b1 = 0.09646076681806523, b2 = 0.01, b3 = 0.4798896504144996, b4 = 1.379008574103742,
                 b5 = -3.290069515436081, b6 = 2.324710524099774;
constexpr double e1 = -0.00178001105222577714, e2 = -0.0008164344596567469, e3 = 0.007880878010261995,
                 e4 = -0.1447110071732629, e5 = 0.5823571654525552, e6 = -0.45808210592918697,
                 e7 = 0.015151515151515152;

template <int N>
gyro::SolveResult<N> solve_tsit5(const gyro::Problem<N>& p, const gyro::SolverOptions& opt) {
  using S = gyro::State<N>;
  gyro::SolveResult<N> res;
  gyro::StepBudget budget(opt.max_steps);
  gyro::walk_timeline<N>(
      p, res.states,
      [&](const gyro::PieceFunctions<N>& f, S& x, double a, double b, const double* ot, std::size_t n_out, S* ox) {
        auto rhs = [&](const S& y, S& dy, double t) {
          f.rhs(y, dy, t);
          ++res.counters.rhs_evals;
        };
        S k1, k2, k3, k4, k5, k6, k7, y;
        double t = a, h = opt.dt_initial > 0 ? opt.dt_initial : (b - a) * 1e-3;
        rhs(x, k1, t);
        for (std::size_t k = 0; k <= n_out; ++k) {
          const double target = k < n_out ? ot[k] : b;
          while (t < target) {
            const bool last = h >= target - t;
            const double hs = last ? target - t : h;
            budget.spend();
            for (int i = 0; i < N; ++i) y[i] = x[i] + hs * a21 * k1[i];
            rhs(y, k2, t + c2 * hs);
            for (int i = 0; i < N; ++i) y[i] = x[i] + hs * (a31 * k1[i] + a32 * k2[i]);
            rhs(y, k3, t + c3 * hs);
            for (int i = 0; i < N; ++i) y[i] = x[i] + hs * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
            rhs(y, k4, t + c4 * hs);
            for (int i = 0; i < N; ++i) y[i] = x[i] + hs * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
            rhs(y, k5, t + c5 * hs);
            for (int i = 0; i < N; ++i)
              y[i] = x[i] + hs * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
            rhs(y, k6, t + hs);
            S xn;
            for (int i = 0; i < N; ++i)
              xn[i] = x[i] + hs * (b1 * k1[i] + b2 * k2[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
            rhs(xn, k7, t + hs);
            double err = 0;
            for (int i = 0; i < N; ++i) {
              const double e =
                  hs * (e1 * k1[i] + e2 * k2[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
              const double sc = opt.atol + opt.rtol * std::max(std::abs(x[i]), std::abs(xn[i]));
              err = std::max(err, std::abs(e) / sc);
            }
            if (!std::isfinite(err)) throw gyro::SolveFailure("tsit5: the error estimate is not finite");
            const double grow = err == 0 ? 5.0 : std::min(5.0, std::max(0.2, 0.9 * std::pow(err, -0.2)));
            if (err <= 1) {
              x = xn;
              k1 = k7;  // FSAL
              t = last ? target : t + hs;
              ++res.counters.steps_accepted;
              // A step shortened to land on target keeps the step it would have taken.
              h = last ? std::max(h, hs * grow) : hs * grow;
            } else {
              ++res.counters.steps_rejected;
              h = hs * grow;
            }
          }
          if (k < n_out) ox[k] = x;
        }
      },
      &res.counters);
  return res;
}

}  // namespace

gyro::Solver make_tsit5_solver() {
  gyro::SolverInfo info;
  info.id = "tsit5";
  info.kind = gyro::SolverKind::adaptive;
  info.order = 5;
  info.family = "examples/own-solver";
  info.description = "Tsitouras 5(4) pair, FSAL, output times hit exactly (an out-of-tree solver: examples/own-solver)";
  return gyro::make_solver(info, [](const auto& p, const gyro::SolverOptions& o) { return solve_tsit5(p, o); });
}

}  // namespace own
