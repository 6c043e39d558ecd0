// SUNDIALS ARKODE's explicit Runge–Kutta tables (ERKStep, Debian's libsundials-dev) as a user
// would wrap them against the installed package: each smooth piece of the time line a fresh
// initial-value problem (ERKStepReInit at its start), a stop time at every output and at the
// piece's end, so every output is a step's end; fixed steps by ERKStepSetFixedStep(dt), adaptive
// ones by ERKStepSStolerances(rtol, atol).  Steps, evaluations and failed error tests are ARKODE's
// own counters; every call's status is checked.
//
// ARKODE 6.4 reuses the last stage's derivative as the next step's first for every table whose
// last node is c = 1, which is right only when the last row of A is b (first same as last); a
// table that is not FSAL then starts each step from f at the last stage's value instead of at the
// new state (SUNDIALS issue 311, fixed after 6.4).  That value approximates y(t + h) to the order
// q_s of the last stage read as a method of its own, so the step's error gains h · O(h^(q_s+1))
// and the method's order becomes min(q, q_s + 1) — predicted here from the table itself by
// ARKodeButcherTable_CheckOrder, before any case is run.  A postprocessing function (here one that
// does nothing) turns the reuse off; that form is the table's honest one.
#include "arkode.hpp"

#include "arkode_common.hpp"

#include <arkode/arkode_erkstep.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

namespace gyro::battery {

namespace {

struct Table {
  ARKODE_ERKTableID id;
  const char* name;  // ARKODE's, without the prefix, lower case
};

// Every ERK table of ARKODE 6.4 (arkode_butcher_erk.h).
const Table kTables[] = {
    {ARKODE_HEUN_EULER_2_1_2, "heun_euler_2_1_2"},
    {ARKODE_BOGACKI_SHAMPINE_4_2_3, "bogacki_shampine_4_2_3"},
    {ARKODE_ARK324L2SA_ERK_4_2_3, "ark324l2sa_erk_4_2_3"},
    {ARKODE_ZONNEVELD_5_3_4, "zonneveld_5_3_4"},
    {ARKODE_ARK436L2SA_ERK_6_3_4, "ark436l2sa_erk_6_3_4"},
    {ARKODE_SAYFY_ABURUB_6_3_4, "sayfy_aburub_6_3_4"},
    {ARKODE_CASH_KARP_6_4_5, "cash_karp_6_4_5"},
    {ARKODE_FEHLBERG_6_4_5, "fehlberg_6_4_5"},
    {ARKODE_DORMAND_PRINCE_7_4_5, "dormand_prince_7_4_5"},
    {ARKODE_ARK548L2SA_ERK_8_4_5, "ark548l2sa_erk_8_4_5"},
    {ARKODE_VERNER_8_5_6, "verner_8_5_6"},
    {ARKODE_FEHLBERG_13_7_8, "fehlberg_13_7_8"},
    {ARKODE_KNOTH_WOLKE_3_3, "knoth_wolke_3_3"},
    {ARKODE_ARK437L2SA_ERK_7_3_4, "ark437l2sa_erk_7_3_4"},
    {ARKODE_ARK548L2SAb_ERK_8_4_5, "ark548l2sab_erk_8_4_5"},
};

struct Config {
  ARKODE_ERKTableID table;
  bool fixed;
  bool postprocess;  // a no-op ERKStepSetPostprocessStepFn: no stage reused across steps
};

using arkode::keep_state;
using arkode::Orders;
using arkode::rhs_fn;
using arkode::table_orders;
using arkode::UserData;

struct Owners {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  ~Owners() {
    if (mem) ERKStepFree(&mem);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

template <int N>
void check(int flag, const char* call, const UserData<N>& u) {
  arkode::check(flag, call, u, ERKStepGetReturnFlagName, ARK_TOO_MUCH_WORK);
}

template <int N>
void set_up(Owners& s, UserData<N>& u, const SolverOptions& opt, Config cfg, double a) {
  s.mem = ERKStepCreate(rhs_fn<N>, a, s.y, s.ctx);
  if (!s.mem) throw SolveFailure("ERKStepCreate failed");
  check(ERKStepSetUserData(s.mem, &u), "ERKStepSetUserData", u);
  check(ERKStepSetErrHandlerFn(s.mem, arkode::error_handler<N>, &u), "ERKStepSetErrHandlerFn", u);
  check(ERKStepSetTableNum(s.mem, cfg.table), "ERKStepSetTableNum", u);
  if (cfg.postprocess) check(ERKStepSetPostprocessStepFn(s.mem, keep_state), "ERKStepSetPostprocessStepFn", u);
  if (!cfg.fixed) check(ERKStepSStolerances(s.mem, opt.rtol, opt.atol), "ERKStepSStolerances", u);
}

template <int N>
SolveResult<N> solve_erk(const Problem<N>& p, const SolverOptions& opt, Config cfg) {
  SolveResult<N> res;
  UserData<N> u;
  Owners s;
  if (SUNContext_Create(nullptr, &s.ctx) != 0) throw SolveFailure("SUNContext_Create failed");
  s.y = N_VNew_Serial(N, s.ctx);
  if (!s.y) throw SolveFailure("N_VNew_Serial failed");
  long used = 0;
  const arkode::StepCalls api{"ERKStep",          ERKStepSetFixedStep,       ERKStepSetInitStep,
                              ERKStepGetNumSteps, ERKStepSetMaxNumSteps,     ERKStepSetStopTime,
                              ERKStepEvolve,      ERKStepGetNumErrTestFails, ERKStepGetReturnFlagName};
  const auto start = [&](double a) {
    if (!s.mem)
      set_up<N>(s, u, opt, cfg, a);
    else
      check(ERKStepReInit(s.mem, rhs_fn<N>, a, s.y), "ERKStepReInit", u);
  };
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        arkode::march_piece<N>(api, s.mem, s.y, u, opt, cfg.fixed, start, f, x, a, b, ot, n_out, ox, used,
                               res.counters);
      },
      &res.counters);
  res.counters.rhs_evals += u.rhs_evals;
  return res;
}

Orders orders(ARKODE_ERKTableID id) {
  ARKodeButcherTable B = ARKodeButcherTable_LoadERK(id);
  if (!B) throw std::runtime_error("ARKodeButcherTable_LoadERK failed");
  const Orders o = table_orders(B);
  ARKodeButcherTable_Free(B);
  return o;
}

}  // namespace

std::vector<ArkodeEntry> arkode_erk_integrators() {
  std::vector<ArkodeEntry> out;
  const std::string family = "SUNDIALS ARKODE " + arkode::kVersion + " (ERKStep)";
  for (const Table& t : kTables) {
    const Orders o = orders(t.id);
    arkode::for_each_form(o, [&](bool fixed, bool post) {
      ArkodeEntry e = arkode::arkode_entry(t.name, o, fixed, post, family, "ERKStep", "", "ERKStep", "FSAL");
      const Config cfg{t.id, fixed, post};
      e.solver =
          make_solver(e.solver, [cfg](const auto& p, const SolverOptions& opt) { return solve_erk(p, opt, cfg); });
      out.push_back(std::move(e));
    });
  }
  return out;
}

}  // namespace gyro::battery
