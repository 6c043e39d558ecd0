// SUNDIALS CVODE (Debian's libsundials-dev, 6.4) behind the same interface as the odeint
// steppers, so that the peer users know is verified by the same tests and timed by the same
// benchmarks.
//
//   cvode_adams  variable-order (1–12) Adams–Moulton, fixed-point iteration: the non-stiff method;
//   cvode_bdf    variable-order (1–5) BDF, Newton iteration with a dense direct linear solver and
//                the model's Jacobian when it has one (CVODE's difference quotients otherwise):
//                the stiff method.
//
// Each piece of the time line (see timeline.hpp) is a fresh initial-value problem: CVodeReInit at
// its start (history and order reset, as for every other solver) and a stop time at its end, so
// CVODE never steps across a kink or a jump.  Outputs inside a piece come from CVODE's own
// interpolant (CVodeGetDky after each step, CV_ONE_STEP).  Every return status is checked: a failure becomes
// SolveStatus::failed with CVODE's message; nothing is printed to stderr.
#include "gyrobench/solvers/timeline.hpp"
#include "solver_impl.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>

namespace gyro::detail {

namespace {

// The C callbacks must not let a C++ exception cross CVODE: they park it here and return a
// non-recoverable status; the driver rethrows it once CVODE has returned.
template <int N>
struct UserData {
  const PieceFunctions<N>* piece = nullptr;  // the current piece's functions
  long rhs_evals = 0;
  long jac_evals = 0;
  std::exception_ptr error;
  std::string last_message;  // CVODE's error text, for the failure message
};

template <int N>
int rhs_fn(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* u = static_cast<UserData<N>*>(user);
  if (u->error) return -1;  // the first failure is the one reported
  try {
    ++u->rhs_evals;
    State<N> xs, ds;
    const sunrealtype* yv = N_VGetArrayPointer(y);
    for (int i = 0; i < N; ++i) xs[i] = yv[i];
    u->piece->rhs(xs, ds, t);
    // A non-finite derivative is the model breaking down, not a step too long: reported as a
    // failure at once (CVODE would otherwise shrink the step towards t forever).
    if (!all_finite<N>(ds)) {
      u->error = std::make_exception_ptr(SolveFailure(non_finite_rhs_message(t)));
      return -1;
    }
    sunrealtype* dv = N_VGetArrayPointer(ydot);
    for (int i = 0; i < N; ++i) dv[i] = ds[i];
    return 0;
  } catch (...) {
    u->error = std::current_exception();
    return -1;
  }
}

template <int N>
int jac_fn(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
  auto* u = static_cast<UserData<N>*>(user);
  if (u->error) return -1;
  try {
    ++u->jac_evals;
    State<N> xs, dfdt;
    Jacobian<N> Je;
    const sunrealtype* yv = N_VGetArrayPointer(y);
    for (int i = 0; i < N; ++i) xs[i] = yv[i];
    u->piece->jacobian(xs, Je, t, dfdt);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) SM_ELEMENT_D(J, i, j) = Je(i, j);
    return 0;
  } catch (...) {
    u->error = std::current_exception();
    return -1;
  }
}

template <int N>
void error_handler(int code, const char* module, const char* function, char* msg, void* user) {
  auto* u = static_cast<UserData<N>*>(user);
  u->last_message = std::string(function) + ": " + msg;
}

// Owners of the SUNDIALS objects, freed in reverse order of creation whatever happens.
struct Sundials {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector out = nullptr;  // interpolated output
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  void* mem = nullptr;
  ~Sundials() {
    if (mem) CVodeFree(&mem);
    if (NLS) SUNNonlinSolFree(NLS);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (out) N_VDestroy(out);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

template <int N>
void check(int flag, const char* call, const UserData<N>& u) {
  if (u.error) std::rethrow_exception(u.error);
  if (flag >= 0) return;
  // CVodeGetReturnFlagName's string is the caller's to free (SUNDIALS' CVODE guide, §4.5.10).
  char* name = CVodeGetReturnFlagName(flag);
  std::string msg = std::string("CVODE ") + call + " returned " + (name ? name : "an unknown flag");
  std::free(name);
  if (!u.last_message.empty()) msg += " (" + u.last_message + ")";
  throw SolveFailure(msg);
}

// CVODE's counters for the current piece (CVodeReInit zeroes them).
template <int N>
void piece_steps(const Sundials& s, const UserData<N>& u, long& accepted, long& rejected) {
  long netf = 0, ncfn = 0;
  check(CVodeGetNumSteps(s.mem, &accepted), "CVodeGetNumSteps", u);
  check(CVodeGetNumErrTestFails(s.mem, &netf), "CVodeGetNumErrTestFails", u);
  check(CVodeGetNumNonlinSolvConvFails(s.mem, &ncfn), "CVodeGetNumNonlinSolvConvFails", u);
  rejected = netf + ncfn;
}

// The first piece: CVODE set up at a with its tolerances and its nonlinear solver (fixed point
// for Adams, Newton with a dense linear solver for BDF, the model's Jacobian where it has one).
template <int N>
void init_cvode(Sundials& s, UserData<N>& u, const PieceFunctions<N>& f, const SolverOptions& opt, int lmm, double a) {
  check(CVodeInit(s.mem, rhs_fn<N>, a, s.y), "CVodeInit", u);
  check(CVodeSetUserData(s.mem, &u), "CVodeSetUserData", u);
  check(CVodeSStolerances(s.mem, opt.rtol, opt.atol), "CVodeSStolerances", u);
  // Warnings that t + h == t are CVODE's business; they would go to stderr.
  check(CVodeSetMaxHnilWarns(s.mem, -1), "CVodeSetMaxHnilWarns", u);
  if (lmm == CV_ADAMS) {
    s.NLS = SUNNonlinSol_FixedPoint(s.y, 0, s.ctx);
    if (!s.NLS) throw SolveFailure("SUNNonlinSol_FixedPoint failed");
    check(CVodeSetNonlinearSolver(s.mem, s.NLS), "CVodeSetNonlinearSolver", u);
  } else {
    s.A = SUNDenseMatrix(N, N, s.ctx);
    s.LS = s.A ? SUNLinSol_Dense(s.y, s.A, s.ctx) : nullptr;
    if (!s.LS) throw SolveFailure("SUNLinSol_Dense failed");
    check(CVodeSetLinearSolver(s.mem, s.LS, s.A), "CVodeSetLinearSolver", u);
    if (f.jacobian) check(CVodeSetJacFn(s.mem, jac_fn<N>), "CVodeSetJacFn", u);
  }
}

// One piece [a, b] step by step, the outputs in it from CVODE's interpolant; `used` steps of the
// budget spent before it.  One step per call, so that a failure the model reported (CVODE may
// treat a failed f as a convergence failure and retry with smaller steps) ends the solve at once.
template <int N>
void march_piece(Sundials& s, UserData<N>& u, const SolverOptions& opt, double a, double b, const double* ot,
                 std::size_t n_out, State<N>* ox, long used, long& accepted, long& rejected) {
  if (opt.dt_initial > 0) check(CVodeSetInitStep(s.mem, opt.dt_initial), "CVodeSetInitStep", u);
  check(CVodeSetStopTime(s.mem, b), "CVodeSetStopTime", u);
  // The budget is checked after every step below; CVODE's own per-call limit (mxstep) is
  // lifted, as it would count per CV_ONE_STEP call.
  check(CVodeSetMaxNumSteps(s.mem, -1), "CVodeSetMaxNumSteps", u);
  sunrealtype t = a;
  std::size_t k = 0;
  int flag = CV_SUCCESS;
  while (flag != CV_TSTOP_RETURN) {
    flag = CVode(s.mem, b, s.y, &t, CV_ONE_STEP);
    check(flag, "CVode", u);
    piece_steps<N>(s, u, accepted, rejected);
    if (used + accepted + rejected > opt.max_steps)
      throw SolveFailure(std::string(kStepLimitReached) + " (" + std::to_string(opt.max_steps) +
                         " steps): tolerance too demanding");
    for (; k < n_out && ot[k] <= t; ++k) {
      check(CVodeGetDky(s.mem, ot[k], 0, s.out), "CVodeGetDky", u);
      const sunrealtype* ov = N_VGetArrayPointer(s.out);
      for (int i = 0; i < N; ++i) ox[k][i] = ov[i];
    }
  }
  if (t != b) throw SolveFailure("CVODE did not stop at the piece end");
}

template <int N>
SolveResult<N> solve_cvode(const Problem<N>& p, const SolverOptions& opt, int lmm) {
  // CVODE's error weights are 1 / (rtol |y_i| + atol): atol = 0 divides by 0 wherever a state is 0.
  if (!(opt.atol > 0))
    throw SolverUsageError(
        "CVODE needs atol > 0 (its error weights are 1/(rtol |y| + atol), infinite where a "
        "state is 0 and atol is 0)");
  SolveResult<N> res;
  UserData<N> u;
  Sundials s;
  // Set-up failures (out of memory, bad arguments) are usage errors of this file, not of the
  // problem: they are reported as failures all the same, never ignored.
  if (SUNContext_Create(nullptr, &s.ctx) != 0) throw SolveFailure("SUNContext_Create failed");
  s.y = N_VNew_Serial(N, s.ctx);
  s.out = s.y ? N_VNew_Serial(N, s.ctx) : nullptr;
  if (!s.out) throw SolveFailure("N_VNew_Serial failed");
  s.mem = CVodeCreate(lmm, s.ctx);
  if (!s.mem) throw SolveFailure("CVodeCreate failed");
  check(CVodeSetErrHandlerFn(s.mem, error_handler<N>, &u), "CVodeSetErrHandlerFn", u);

  bool initialised = false;
  long used = 0;  // accepted + rejected steps over the pieces done
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        u.piece = &f;
        sunrealtype* yv = N_VGetArrayPointer(s.y);
        for (int i = 0; i < N; ++i) yv[i] = x[i];
        if (!initialised) {
          init_cvode<N>(s, u, f, opt, lmm, a);
          initialised = true;
        } else {
          check(CVodeReInit(s.mem, a, s.y), "CVodeReInit", u);  // resets CVODE's counters too
        }
        long accepted = 0, rejected = 0;
        march_piece<N>(s, u, opt, a, b, ot, n_out, ox, used, accepted, rejected);
        for (int i = 0; i < N; ++i) x[i] = yv[i];
        res.counters.steps_accepted += accepted;
        res.counters.steps_rejected += rejected;
        used += accepted + rejected;
      },
      &res.counters);
  // Every call of f, CVODE's difference-quotient Jacobians included (they call rhs_fn too).
  res.counters.rhs_evals += u.rhs_evals;
  res.counters.jacobian_evals = u.jac_evals;
  return res;
}

}  // namespace

template <int N>
SolveResult<N> solve_cvode_adams(const Problem<N>& p, const SolverOptions& opt) {
  return solve_cvode<N>(p, opt, CV_ADAMS);
}

template <int N>
SolveResult<N> solve_cvode_bdf(const Problem<N>& p, const SolverOptions& opt) {
  return solve_cvode<N>(p, opt, CV_BDF);
}

#define GYRO_INST(n)                                                                     \
  template SolveResult<n> solve_cvode_adams<n>(const Problem<n>&, const SolverOptions&); \
  template SolveResult<n> solve_cvode_bdf<n>(const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro::detail
