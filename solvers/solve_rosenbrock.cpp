// Rosenbrock4: odeint's L-stable 4th-order Rosenbrock method (Shampine's parameters) with its
// error controller and 3rd-order dense output.  Needs df/dx and df/dt from the model.
// odeint's rosenbrock4 works on ublas vectors and matrices; they are allocated once per solve.
#include "dense_march.hpp"
#include "gyrobench/solvers/timeline.hpp"
#include "rodas_coefficients.hpp"
#include "solver_impl.hpp"

#include <boost/numeric/odeint.hpp>

namespace gyro::detail {

namespace odeint = boost::numeric::odeint;

template <int N>
SolveResult<N> solve_rosenbrock4(const Problem<N>& p, const SolverOptions& opt) {
  using Vec = boost::numeric::ublas::vector<double>;
  using Mat = boost::numeric::ublas::matrix<double>;
  SolveResult<N> res;
  if (!p.jacobian) {
    res.status = SolveStatus::not_applicable;
    res.message = "the model provides no Jacobian";
    return res;
  }
  // The current piece's functions, through a pointer the solve sets per piece.
  struct Sys {
    const PieceFunctions<N>* const* p;
    long* evals;
    void operator()(const Vec& x, Vec& dxdt, double t) const {
      ++*evals;
      State<N> xs, ds;
      for (int i = 0; i < N; ++i) xs[i] = x[i];
      (*p)->rhs(xs, ds, t);
      // Else the error estimate is NaN, every step is rejected and the step shrinks forever.
      if (!all_finite<N>(ds)) throw SolveFailure(non_finite_rhs_message(t));
      for (int i = 0; i < N; ++i) dxdt[i] = ds[i];
    }
  };
  struct Jac {
    const PieceFunctions<N>* const* p;
    long* evals;
    void operator()(const Vec& x, Mat& J, double t, Vec& dfdt) const {
      ++*evals;
      State<N> xs, ds;
      Jacobian<N> Je;
      for (int i = 0; i < N; ++i) xs[i] = x[i];
      (*p)->jacobian(xs, Je, t, ds);
      for (int i = 0; i < N; ++i) {
        dfdt[i] = ds[i];
        for (int j = 0; j < N; ++j) J(i, j) = Je(i, j);
      }
    }
  };
  const PieceFunctions<N>* piece = nullptr;
  auto system = std::make_pair(Sys{&piece, &res.counters.rhs_evals}, Jac{&piece, &res.counters.jacobian_evals});
  StepBudget budget(opt.max_steps);
  using Controller = odeint::rosenbrock4_controller<odeint::rosenbrock4<double, rodas_coefficients>>;
  Vec xv(N), x_new(N), x_old(N), out(N);
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        piece = &f;
        Controller ctrl(opt.atol, opt.rtol);  // a fresh controller per piece: no step history
        const double dt0 = opt.dt_initial > 0 ? opt.dt_initial : (b - a) * 1e-3;
        dense_march<N>(
            x, a, b, ot, n_out, ox, dt0, budget, res.counters,
            [&](const State<N>& x0, double) {
              for (int i = 0; i < N; ++i) xv[i] = x0[i];
            },
            [&](State<N>& xx, double& t, double& dt) {
              if (ctrl.try_step(system, xv, t, x_new, dt) != odeint::success) return false;
              ctrl.stepper().prepare_dense_output();
              x_old = xv;
              xv = x_new;
              for (int i = 0; i < N; ++i) xx[i] = xv[i];
              return true;
            },
            [&](double t, double t_old, double t_new, State<N>& o) {
              ctrl.stepper().calc_state(t, out, x_old, t_old, x_new, t_new);
              for (int i = 0; i < N; ++i) o[i] = out[i];
            });
      },
      &res.counters);
  return res;
}

#define GYRO_INST(n) template SolveResult<n> solve_rosenbrock4<n>(const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro::detail
