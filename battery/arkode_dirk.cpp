// SUNDIALS ARKODE's diagonally implicit Runge–Kutta tables (ARKStep, fully implicit: fe = NULL)
// as a user would wrap them against the installed package: each smooth piece a fresh problem
// (ARKStepReInit at its start), a stop time at every output and at the piece's end; the stages'
// Newton systems solved by SUNDIALS' dense direct solver with the model's Jacobian
// (ARKStepSetJacFn) where it has one, ARKODE's difference quotients where it has not.  A problem
// that declares its piecewise-linear form (Problem::lti: x' = A x + G z) is linear in x, and says
// so (ARKStepSetLinear: one Newton iteration, exact with the exact Jacobian), so a fixed step
// measures the table and not the nonlinear solver's tolerance; elsewhere the Newton iterations
// stop at ARKODE's test against rtol (at a fixed step, 1e-13, with up to 20 of them).  Steps, failed error tests and
// Jacobian evaluations are ARKODE's counters; right-hand-side evaluations are counted here
// (difference-quotient Jacobians included); every call's status is checked.
#include "arkode.hpp"

#include "arkode_common.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_butcher_dirk.h>
#include <sunlinsol/sunlinsol_dense.h>

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace gyro::battery {

namespace {

using arkode::UserData;

struct Table {
  ARKODE_DIRKTableID id;
  const char* name;             // ARKODE's, without the prefix, lower case
  const char* fixed_finding{};  // what the rules found on its fixed-step form, if they flag it
};

// Every DIRK table of ARKODE 6.4 (arkode_butcher_dirk.h).
const Table kTables[] = {
    // Order 2 on the linear test equation too (b^T A^2 e = 0, not 1/6), yet 2.985 on m2-kinematics
    // (2.0 on the other cases): that case's structure cancels its leading error term.
    {ARKODE_SDIRK_2_1_2, "sdirk_2_1_2",
     "order 2.985 on m2-kinematics, 2.0 on the other cases: the case cancels "
     "its leading error term (superconvergence), not a wrong order"},
    {ARKODE_BILLINGTON_3_3_2, "billington_3_3_2"},
    {ARKODE_TRBDF2_3_3_2, "trbdf2_3_3_2"},
    {ARKODE_KVAERNO_4_2_3, "kvaerno_4_2_3"},
    {ARKODE_ARK324L2SA_DIRK_4_2_3, "ark324l2sa_dirk_4_2_3"},
    {ARKODE_CASH_5_2_4, "cash_5_2_4"},
    {ARKODE_CASH_5_3_4, "cash_5_3_4"},
    {ARKODE_SDIRK_5_3_4, "sdirk_5_3_4"},
    {ARKODE_KVAERNO_5_3_4, "kvaerno_5_3_4"},
    {ARKODE_ARK436L2SA_DIRK_6_3_4, "ark436l2sa_dirk_6_3_4"},
    {ARKODE_KVAERNO_7_4_5, "kvaerno_7_4_5"},
    {ARKODE_ARK548L2SA_DIRK_8_4_5, "ark548l2sa_dirk_8_4_5"},
    {ARKODE_ARK437L2SA_DIRK_7_3_4, "ark437l2sa_dirk_7_3_4"},
    {ARKODE_ARK548L2SAb_DIRK_8_4_5, "ark548l2sab_dirk_8_4_5"},
    {ARKODE_ESDIRK324L2SA_4_2_3, "esdirk324l2sa_4_2_3"},
    {ARKODE_ESDIRK325L2SA_5_2_3, "esdirk325l2sa_5_2_3"},
    {ARKODE_ESDIRK32I5L2SA_5_2_3, "esdirk32i5l2sa_5_2_3"},
    {ARKODE_ESDIRK436L2SA_6_3_4, "esdirk436l2sa_6_3_4"},
    {ARKODE_ESDIRK43I6L2SA_6_3_4, "esdirk43i6l2sa_6_3_4"},
    {ARKODE_QESDIRK436L2SA_6_3_4, "qesdirk436l2sa_6_3_4"},
    // Its order-5 linear error term nearly vanishes (5! b^T A^4 e - 1 = -0.022): on r4-rolling the
    // error is the next term's down to rounding, slopes 4.99, 4.96.
    {ARKODE_ESDIRK437L2SA_7_3_4, "esdirk437l2sa_7_3_4",
     "order 4.97 on r4-rolling: its leading linear error constant is 2.2% of the usual (5! b^T A^4 e - 1 = -0.022), "
     "so the next order shows down to rounding; 4 where the forcing's terms dominate"},
    {ARKODE_ESDIRK547L2SA_7_4_5, "esdirk547l2sa_7_4_5"},
    {ARKODE_ESDIRK547L2SA2_7_4_5, "esdirk547l2sa2_7_4_5"},
};

struct Config {
  ARKODE_DIRKTableID table;
  bool fixed;
  bool postprocess;  // a no-op ARKStepSetPostprocessStepFn: no stage reused across steps
};

template <int N>
void check(int flag, const char* call, const UserData<N>& u) {
  arkode::check(flag, call, u, ARKStepGetReturnFlagName, ARK_TOO_MUCH_WORK);
}

template <int N>
struct Owners {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  ~Owners() {
    if (mem) ARKStepFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

template <int N>
void set_up(Owners<N>& s, UserData<N>& u, const SolverOptions& opt, Config cfg, double a, bool linear, bool jac) {
  s.mem = ARKStepCreate(nullptr, arkode::rhs_fn<N>, a, s.y, s.ctx);
  if (!s.mem) throw SolveFailure("ARKStepCreate failed");
  check(ARKStepSetUserData(s.mem, &u), "ARKStepSetUserData", u);
  check(ARKStepSetErrHandlerFn(s.mem, arkode::error_handler<N>, &u), "ARKStepSetErrHandlerFn", u);
  check(ARKStepSetTableNum(s.mem, cfg.table, ARKODE_ERK_NONE), "ARKStepSetTableNum", u);
  s.A = SUNDenseMatrix(N, N, s.ctx);
  s.ls = SUNLinSol_Dense(s.y, s.A, s.ctx);
  if (!s.A || !s.ls) throw SolveFailure("SUNDenseMatrix or SUNLinSol_Dense failed");
  check(ARKStepSetLinearSolver(s.mem, s.ls, s.A), "ARKStepSetLinearSolver", u);
  if (jac) check(ARKStepSetJacFn(s.mem, arkode::jac_fn<N>), "ARKStepSetJacFn", u);
  if (linear) check(ARKStepSetLinear(s.mem, SUNTRUE), "ARKStepSetLinear", u);
  if (cfg.postprocess) check(ARKStepSetPostprocessStepFn(s.mem, arkode::keep_state), "ARKStepSetPostprocessStepFn", u);
  // At a fixed step the tolerances only stop the Newton iterations (of a nonlinear problem), and
  // ARKODE cannot shrink the step when they fail to converge: it is given 20 iterations, not 3
  // (with 3, Kvaerno 4(2)3 fails on m5-gyroframe-merkin at t = 17.4 s and h = 20 s; with 20 it
  // measures order 3.00).
  check(cfg.fixed ? ARKStepSStolerances(s.mem, 1e-13, 1e-13) : ARKStepSStolerances(s.mem, opt.rtol, opt.atol),
        "ARKStepSStolerances", u);
  if (cfg.fixed) check(ARKStepSetMaxNonlinIters(s.mem, 20), "ARKStepSetMaxNonlinIters", u);
  // Adaptive: the stage equations solved to 1e-3 of the local tolerance, not ARKODE's default 0.1.
  // What the Newton iterations leave, the embedded estimate does not see, and at 0.1 it is most of
  // the error (ESDIRK 3(2)5 on voyage-ishlinsky, difference-quotient Jacobian: 3.8e-6 at rtol 1e-10,
  // 3.6e-7 at 0.01, 2.0e-9 at 1e-3); at 1e-3 it is below what a pair leaves a step, h x rate of its
  // tolerance, on every case of the battery (h x rate >= 0.04).
  if (!cfg.fixed) check(ARKStepSetNonlinConvCoef(s.mem, 1e-3), "ARKStepSetNonlinConvCoef", u);
}

template <int N>
SolveResult<N> solve_dirk(const Problem<N>& p, const SolverOptions& opt, Config cfg) {
  SolveResult<N> res;
  UserData<N> u;
  Owners<N> s;
  if (SUNContext_Create(nullptr, &s.ctx) != 0) throw SolveFailure("SUNContext_Create failed");
  s.y = N_VNew_Serial(N, s.ctx);
  if (!s.y) throw SolveFailure("N_VNew_Serial failed");
  const bool linear = p.lti.has_value();
  long used = 0;
  const arkode::StepCalls api{"ARKStep",          ARKStepSetFixedStep,       ARKStepSetInitStep,
                              ARKStepGetNumSteps, ARKStepSetMaxNumSteps,     ARKStepSetStopTime,
                              ARKStepEvolve,      ARKStepGetNumErrTestFails, ARKStepGetReturnFlagName};
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        const auto start = [&](double t0) {
          if (!s.mem)
            set_up<N>(s, u, opt, cfg, t0, linear, static_cast<bool>(f.jacobian));
          else
            check(ARKStepReInit(s.mem, nullptr, arkode::rhs_fn<N>, t0, s.y), "ARKStepReInit", u);
        };
        arkode::march_piece<N>(api, s.mem, s.y, u, opt, cfg.fixed, start, f, x, a, b, ot, n_out, ox, used,
                               res.counters);
      },
      &res.counters);
  res.counters.rhs_evals += u.rhs_evals;
  res.counters.jacobian_evals += u.jac_evals;
  return res;
}

arkode::Orders orders(ARKODE_DIRKTableID id) {
  ARKodeButcherTable B = ARKodeButcherTable_LoadDIRK(id);
  if (!B) throw std::runtime_error("ARKodeButcherTable_LoadDIRK failed");
  const arkode::Orders o = arkode::table_orders(B);
  ARKodeButcherTable_Free(B);
  return o;
}

}  // namespace

std::vector<ArkodeEntry> arkode_dirk_integrators() {
  std::vector<ArkodeEntry> out;
  const std::string family = "SUNDIALS ARKODE " + arkode::kVersion + " (ARKStep DIRK)";
  for (const Table& t : kTables) {
    const arkode::Orders o = orders(t.id);
    arkode::for_each_form(o, [&](bool fixed, bool post) {
      ArkodeEntry e = arkode::arkode_entry(t.name, o, fixed, post, family, "ARKStep DIRK", "implicit, dense Newton, ",
                                           "ARKStep", "stiffly accurate");
      if (fixed && t.fixed_finding) e.finding += (e.finding.empty() ? "" : "; ") + std::string(t.fixed_finding);
      const Config cfg{t.id, fixed, post};
      e.solver =
          make_solver(e.solver, [cfg](const auto& p, const SolverOptions& opt) { return solve_dirk(p, opt, cfg); });
      out.push_back(std::move(e));
    });
  }
  return out;
}

}  // namespace gyro::battery
