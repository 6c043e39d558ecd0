// What the battery's ARKODE wrappers share (arkode_erk.cpp, arkode_dirk.cpp), written against the
// installed SUNDIALS only: the user data the C callbacks see, the right-hand side and Jacobian
// callbacks, the error handler, the no-op postprocessing function, and the status check.
#pragma once

#include "arkode.hpp"
#include "march.hpp"

#include <cstdio>  // before arkode_butcher.h, which uses FILE

#include <arkode/arkode.h>
#include <arkode/arkode_butcher.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_matrix.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <exception>
#include <numbers>
#include <string>
#include <vector>

namespace gyro::battery::arkode {

inline const std::string kVersion = SUNDIALS_VERSION;

// The C callbacks must not let a C++ exception cross ARKODE: they park it and return a
// non-recoverable status; the driver rethrows it once ARKODE has returned.
template <int N>
struct UserData {
  const PieceFunctions<N>* piece = nullptr;
  long rhs_evals = 0, jac_evals = 0;
  std::exception_ptr error;
  std::string message;
};

template <int N>
int rhs_fn(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* u = static_cast<UserData<N>*>(user);
  if (u->error) return -1;
  try {
    interruption_point();
    ++u->rhs_evals;
    State<N> xs, ds;
    const realtype* yv = N_VGetArrayPointer(y);
    for (int i = 0; i < N; ++i) xs[i] = yv[i];
    u->piece->rhs(xs, ds, t);
    realtype* dv = N_VGetArrayPointer(ydot);
    for (int i = 0; i < N; ++i) dv[i] = ds[i];
    return all_finite<N>(ds) ? 0 : -1;  // a non-finite derivative: unrecoverable, not a step too long
  } catch (...) {
    u->error = std::current_exception();
    return -1;
  }
}

// The model's df/dx into ARKODE's dense matrix (ARKLsJacFn).
template <int N>
int jac_fn(realtype t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
  auto* u = static_cast<UserData<N>*>(user);
  if (u->error) return -1;
  try {
    ++u->jac_evals;
    State<N> xs, dfdt;
    const realtype* yv = N_VGetArrayPointer(y);
    for (int i = 0; i < N; ++i) xs[i] = yv[i];
    Jacobian<N> Je;
    u->piece->jacobian(xs, Je, t, dfdt);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) SM_ELEMENT_D(J, i, j) = Je(i, j);
    return Je.allFinite() ? 0 : -1;
  } catch (...) {
    u->error = std::current_exception();
    return -1;
  }
}

template <int N>
void error_handler(int, const char*, const char* function, char* msg, void* user) {
  static_cast<UserData<N>*>(user)->message = std::string(function) + ": " + msg;
}

// A postprocessing function that leaves the step's state as it is: registering it turns ARKODE
// 6.4's reuse of the last stage's derivative off.
inline int keep_state(realtype, N_Vector, void*) { return 0; }

// A failed call as SolveFailure (its flag's name, ARKODE's message), a parked exception rethrown;
// running out of steps says kStepLimitReached, as every solver of the project does.
template <int N, class FlagName>
void check(int flag, const char* call, const UserData<N>& u, FlagName flag_name, int too_much_work) {
  if (u.error) std::rethrow_exception(u.error);
  if (flag >= 0) return;
  // The flag's name is the caller's to free (SUNDIALS' ARKODE guide, on *GetReturnFlagName).
  char* name = flag_name(flag);
  std::string msg = fmt::format("ARKODE {} returned {}", call, name ? name : "an unknown flag");
  std::free(name);
  if (flag == too_much_work) msg = std::string(kStepLimitReached) + ": " + msg;
  if (!u.message.empty()) msg += " (" + u.message + ")";
  throw SolveFailure(msg);
}

// The step module's calls the piece driver makes: ERKStep's or ARKStep's, whose signatures agree.
struct StepCalls {
  const char* module;  // "ERKStep", "ARKStep": the prefix of each call's name in a message
  int (*set_fixed_step)(void*, realtype);
  int (*set_init_step)(void*, realtype);
  int (*get_num_steps)(void*, long*);
  int (*set_max_num_steps)(void*, long);
  int (*set_stop_time)(void*, realtype);
  int (*evolve)(void*, realtype, N_Vector, realtype*, int);
  int (*get_num_err_test_fails)(void*, long*);
  char* (*flag_name)(long);
};

template <int N>
void check(int flag, const char* call, const UserData<N>& u, const StepCalls& api) {
  if (flag < 0 || u.error) check(flag, (std::string(api.module) + call).c_str(), u, api.flag_name, ARK_TOO_MUCH_WORK);
}

// One smooth piece [a, b] of the time line as a user drives ARKODE over it: the state into `y`,
// `start(a)` (the module created, or re-initialised at a), a fixed step or a first step, a stop
// time at every output and at b; then the state back into x and the piece's steps and failed
// error tests into the counters.  `used`: the steps of the pieces before, against max_steps.
template <int N, class Start>
void march_piece(const StepCalls& api, void* const& mem, N_Vector y, UserData<N>& u, const SolverOptions& opt,
                 bool fixed, Start&& start, const PieceFunctions<N>& f, State<N>& x, double a, double b,
                 const double* ot, std::size_t n_out, State<N>* ox, long& used, Counters& counters) {
  u.piece = &f;
  realtype* yv = N_VGetArrayPointer(y);
  for (int i = 0; i < N; ++i) yv[i] = x[i];
  start(a);
  if (fixed) check(api.set_fixed_step(mem, opt.dt), "SetFixedStep", u, api);
  if (!fixed && opt.dt_initial > 0) check(api.set_init_step(mem, opt.dt_initial), "SetInitStep", u, api);
  realtype t = a;
  for (std::size_t k = 0; k <= n_out; ++k) {
    const double stop = k < n_out ? ot[k] : b;
    if (stop > t) {
      long steps = 0;
      check(api.get_num_steps(mem, &steps), "GetNumSteps", u, api);
      check(api.set_max_num_steps(mem, std::max(1L, opt.max_steps - used - steps)), "SetMaxNumSteps", u, api);
      check(api.set_stop_time(mem, stop), "SetStopTime", u, api);
      check(api.evolve(mem, stop, y, &t, ARK_NORMAL), "Evolve", u, api);
    }
    if (k < n_out)
      for (int i = 0; i < N; ++i) ox[k][i] = yv[i];
  }
  for (int i = 0; i < N; ++i) x[i] = yv[i];
  long steps = 0, fails = 0;
  check(api.get_num_steps(mem, &steps), "GetNumSteps", u, api);
  check(api.get_num_err_test_fails(mem, &fails), "GetNumErrTestFails", u, api);
  used += steps;
  counters.steps_accepted += steps;
  counters.steps_rejected += fails;
}

// The orders of a table: q of the method, p of its embedding (0: none), and what ARKODE 6.4's
// reuse makes of it.  The reused derivative is f at the last stage's value, which approximates
// y(t + h) to the order qs of that stage read as a method of the stages before it, so it is off
// by O(h^(qs+1)).  It enters the next step's result through h b^T (I - h A J)^-1 e1 =
// sum_k h^(k+1) (b^T A^k e1) J^k: with m the first k where b^T A^k e1 is not zero, each step gains
// O(h^(qs+2+m)) and the order becomes min(q, qs + 1 + m).
struct Orders {
  int q = 0, p = 0, qs = 0, reused_order = 0;
  bool reuses = false;  // c_s = 1 and the last row of A is not b
  // How far the coefficients miss the first conditions of every order: the largest of
  // |sum b - 1|, |b.c - 1/2| and |A e - c| (a row sum against its node), in double precision.
  double residual = 0;
  // The local error over the estimate per unit of h x rate on the linear models every case is:
  // |R(z) - e^z| / (|z| |R(z) - R_d(z)|), R and R_d the stability functions of the method and of its
  // embedding, the largest over |z| = 0.1 (h x rate on the battery's cases: 0.04 to 0.15) towards
  // an oscillation, a damped oscillation and a decay; 0 without an embedding.  At small z it is
  // |C_q| / |C_p|, the leading error constants' ratio, and stays finite where an embedding's
  // leading constant vanishes.
  double error_ratio = 0;
};

// A table printed to fewer digits than a double holds: its residual is above this (every table of
// ARKODE 6.4 holds the conditions to 4.7e-15 or to 1.0e-12 and worse, nothing between), and the
// method is consistent only to that residual: below an error of about the residual times the
// span's rate its error stops falling.
inline constexpr double kTruncatedTable = 1e-13;

// R(z) = 1 + z w^T (I - z A)^-1 e for the weights w (b: the method, d: its embedding), A lower
// triangular (explicit or diagonally implicit): forward substitution.
inline std::complex<double> stability(ARKodeButcherTable B, const double* w, std::complex<double> z) {
  const int s = B->stages;
  std::vector<std::complex<double>> k(s);  // the stage values Y = e + z A Y of y' = lambda y, y(0) = 1
  std::complex<double> r = 1;
  for (int i = 0; i < s; ++i) {
    std::complex<double> sum = 1;
    for (int j = 0; j < i; ++j) sum += z * B->A[i][j] * k[j];
    k[i] = sum / (1.0 - z * B->A[i][i]);
    r += z * w[i] * k[i];
  }
  return r;
}

inline double table_error_ratio(ARKodeButcherTable B) {
  if (!B->d) return 0;
  double worst = 0;
  for (const std::complex<double> z :
       {std::complex<double>(0, 0.1), std::polar(0.1, 0.75 * std::numbers::pi), {-0.1, 0}}) {
    const std::complex<double> rq = stability(B, B->b, z), rp = stability(B, B->d, z);
    worst = std::max(worst, std::abs(rq - std::exp(z)) / (std::abs(z) * std::abs(rq - rp)));
  }
  return worst;
}

inline double table_residual(ARKodeButcherTable B) {
  const int s = B->stages;
  double sum_b = 0, b_c = 0, worst_row = 0;
  for (int i = 0; i < s; ++i) {
    sum_b += B->b[i];
    b_c += B->b[i] * B->c[i];
    double row = 0;
    for (int j = 0; j < s; ++j) row += B->A[i][j];
    worst_row = std::max(worst_row, std::abs(row - B->c[i]));
  }
  return std::max({std::abs(sum_b - 1), std::abs(b_c - 0.5), worst_row});
}

inline int weight_power(ARKodeButcherTable B) {
  const int s = B->stages;
  std::vector<double> v(s, 0.0);  // A^k e1
  v[0] = 1;
  for (int k = 0; k < s; ++k) {
    double w = 0;
    for (int i = 0; i < s; ++i) w += B->b[i] * v[i];
    if (std::abs(w) > 1e-14) return k;
    std::vector<double> next(s, 0.0);
    for (int i = 0; i < s; ++i)
      for (int j = 0; j < s; ++j) next[i] += B->A[i][j] * v[j];
    v = next;
  }
  return s;  // A is strictly lower triangular: A^s = 0, the reuse never reaches the result
}

inline Orders table_orders(ARKodeButcherTable B) {
  Orders o;
  o.q = B->q;
  o.p = B->d ? B->p : 0;
  const int s = B->stages;
  bool fsal = true;
  for (int j = 0; j < s; ++j) fsal = fsal && B->A[s - 1][j] == B->b[j];
  o.reuses = s > 1 && B->c[s - 1] == 1.0 && !fsal;
  o.reused_order = o.q;
  o.residual = table_residual(B);
  o.error_ratio = table_error_ratio(B);
  if (o.reuses) {
    // The last stage's value as a method of its own: the stages before it (and, for an implicit
    // table, itself: its diagonal entry) with the last row of A as weights.
    const int n = B->A[s - 1][s - 1] != 0.0 ? s : s - 1;
    ARKodeButcherTable L = ARKodeButcherTable_Alloc(n, SUNFALSE);
    for (int i = 0; i < n; ++i) {
      L->c[i] = B->c[i];
      L->b[i] = B->A[s - 1][i];
      for (int j = 0; j < n; ++j) L->A[i][j] = B->A[i][j];
    }
    int q = 0, p = 0;
    ARKodeButcherTable_CheckOrder(L, &q, &p, nullptr);
    ARKodeButcherTable_Free(L);
    o.qs = q;
    o.reused_order = std::min(o.q, o.qs + 1 + weight_power(B));
  }
  return o;
}

// The forms of a table the battery wraps: fixed-step, adaptive where it has an embedding, each
// also with the stage reuse turned off (a no-op postprocessing function) where ARKODE reuses one.
// `fn(fixed, post)` for each.
template <class Fn>
void for_each_form(const Orders& o, Fn&& fn) {
  for (bool fixed : {true, false}) {
    if (!fixed && o.p == 0) continue;  // no embedding, no error estimate
    for (bool post : {false, true})
      if (!post || o.reuses) fn(fixed, post);  // the workaround only where there is something to work around
  }
}

// One form's entry, without its solve functions: its id, kind, declared order, method class,
// family and description, and what ARKODE's reuse does to it.  `module`: "ERKStep" or "ARKStep";
// `what`: the method's kind in the description ("ERKStep", "ARKStep DIRK"), `how` what follows its
// orders there ("", "implicit, dense Newton, ");
// `last_row`: what the last row of A fails to be for the reuse to be right ("FSAL", "stiffly
// accurate").
inline ArkodeEntry arkode_entry(const std::string& name, const Orders& o, bool fixed, bool post,
                                const std::string& family, const char* what, const char* how, const char* module,
                                const char* last_row) {
  ArkodeEntry e;
  SolverInfo& s = e.solver;
  s.id = fmt::format("arkode_{}_{}{}", name, fixed ? "fixed" : "adaptive", post ? "_postprocess" : "");
  s.kind = fixed ? SolverKind::fixed_step : SolverKind::adaptive;
  s.order = o.q;
  // A pair that carries its higher-order solution leaves h x rate of its tolerance a step; one
  // whose embedding is the higher order (Billington, TR-BDF2: order 2, embedding 3) estimates the
  // error of what it carries, and each step may leave its whole tolerance.
  s.method_class = o.p < o.q ? MethodClass::one_step : MethodClass::multistep;
  if (!fixed && s.method_class == MethodClass::one_step) s.error_ratio = o.error_ratio;
  s.family = family;
  s.origin = SolverOrigin::third_party;
  s.description = fmt::format(
      "ARKODE {} {} (order {}{}), {}{}{}", what, name, o.q, o.p ? fmt::format(", embedding {}", o.p) : "", how,
      fixed ? fmt::format("{}SetFixedStep(dt)", module) : fmt::format("{}SStolerances(rtol, atol)", module),
      post ? fmt::format(", a no-op {}SetPostprocessStepFn", module) : "");
  e.order = o.q;
  e.reused_order = o.reused_order;
  e.defective = o.reuses && !post && o.reused_order < o.q;
  if (o.residual > kTruncatedTable)
    e.finding = fmt::format(
        "finding: ARKODE {}'s {} coefficients hold the conditions of order 1 and 2 to {:.1e} only (printed to about "
        "12 digits): the method is consistent to that, and its error stops falling near it times the span's rate",
        kVersion, name, o.residual);
  if (o.reuses && !post) {
    e.defect = fmt::format("ARKODE {} reuses f at the last stage (c = 1, not {}; the last stage is of order {}), {}",
                           kVersion, last_row, o.qs,
                           e.defective ? fmt::format("which lowers the order to {} from {}", o.reused_order, o.q)
                                       : fmt::format("which keeps the order {} (the table predicts it)", o.q));
    s.description += "; " + e.defect;
  }
  return e;
}

}  // namespace gyro::battery::arkode
