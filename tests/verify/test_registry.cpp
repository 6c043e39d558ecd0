// Solvers are values: a solver written outside the library is solved with and verified by the
// same rules as a built-in one without being registered, and once registered (before the first
// lookup) it is listed and found by id like them.  The solver here is the explicit midpoint rule
// (order 2) on walk_timeline's pieces — a method the suite does not have, written against the
// public problem type only (ode/problem.hpp, solvers/solvers.hpp, solvers/timeline.hpp).  Also:
// check_solver's refusals (bad id, missing dimension, an order that does not fit the kind) and
// the catalogue's (a duplicate id; a registration after the first lookup).
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/solvers/timeline.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/verify.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gyro;

namespace {

// x_{n+1} = x_n + h f(x_n + h/2 f(x_n, t_n), t_n + h/2) on each piece cut into n = ceil(len/dt)
// equal steps; an output between grid points by one step of the remaining length from the
// grid point before it, on a copy (the march itself is not disturbed).
template <int N>
SolveResult<N> solve_midpoint(const Problem<N>& p, const SolverOptions& opt) {
  SolveResult<N> res;
  walk_timeline<N>(
      p, res.states,
      [&](const PieceFunctions<N>& f, State<N>& x, double a, double b, const double* ot, std::size_t n_out,
          State<N>* ox) {
        auto step = [&](State<N>& y, double t, double h) {
          State<N> k1, mid, k2;
          f.rhs(y, k1, t);
          for (int j = 0; j < N; ++j) mid[j] = y[j] + 0.5 * h * k1[j];
          f.rhs(mid, k2, t + 0.5 * h);
          for (int j = 0; j < N; ++j) y[j] += h * k2[j];
          res.counters.rhs_evals += 2;
        };
        const long n = std::max(1L, static_cast<long>(std::ceil((b - a) / opt.dt - 1e-9)));
        const double h = (b - a) / static_cast<double>(n);
        long j = 0;  // grid index of x
        auto grid = [&](long i) { return i == n ? b : a + static_cast<double>(i) * h; };
        for (std::size_t k = 0; k <= n_out; ++k) {
          const double target = k < n_out ? ot[k] : b;
          const long g = k < n_out ? std::min(n, static_cast<long>(std::floor((target - a) / h))) : n;
          for (; j < g; ++j) {
            step(x, grid(j), h);
            ++res.counters.steps_accepted;
          }
          if (k == n_out) break;
          State<N> y = x;
          if (target > grid(j)) step(y, grid(j), target - grid(j));
          ox[k] = y;
        }
      },
      &res.counters);
  return res;
}

SolverInfo midpoint_info(const std::string& id) {
  SolverInfo i;
  i.id = id;
  i.kind = SolverKind::fixed_step;
  i.order = 2;
  i.family = "test_registry";
  i.description = "explicit midpoint rule (a test's own solver)";
  return i;
}

Solver midpoint(SolverInfo info) {
  return make_solver(std::move(info), [](const auto& p, const SolverOptions& o) { return solve_midpoint(p, o); });
}

// Registered before main, as a program registers its own solver before any work; the refusal of
// a duplicate id can only be seen then too (after the first lookup every registration is refused).
const bool kRegistered = (register_solver(midpoint(midpoint_info("test_midpoint"))), true);
const std::string kDuplicateRefusal = [] {
  try {
    register_solver(midpoint(midpoint_info("rk4")));
  } catch (const SolverUsageError& e) {
    return std::string(e.what());
  }
  return std::string();
}();

}  // namespace

// A value, never registered, gets everything a built-in solver gets: the verification rule of
// its kind (observed order = declared 2 +- 0.15 on the dt ladder) passes, on one segment and on
// a ten-segment manoeuvre.
TEST(Registry, OwnSolverRunsLikeABuiltInOne) {
  const Solver own = midpoint(midpoint_info("test_midpoint_value"));
  EXPECT_EQ(find_solver("test_midpoint_value"), nullptr);        // a value: not in the catalogue
  for (const char* case_id : {"r3-fixed-base", "r6-schuler"}) {  // one segment; ten segments
    const Case* c = find_case(case_id);
    ASSERT_NE(c, nullptr);
    auto run = build_case(*c);
    bool order_checked = false;
    for (const auto& row : verify_solver(case_id, *run, own)) {
      EXPECT_EQ(row.verdict, Verdict::pass) << case_id << " " << row.check << ": " << row.detail;
      if (row.check == "order") {
        order_checked = true;
        ASSERT_TRUE(row.measured.has_value()) << row.detail;
        EXPECT_NEAR(*row.measured, 2.0, 0.15) << case_id;  // the rule's own tolerance
      }
    }
    EXPECT_TRUE(order_checked) << case_id;
  }
}

// Registered before the first lookup: listed after the built-ins and found by id, the same
// object each time.
TEST(Registry, ARegisteredSolverIsListedAndFound) {
  ASSERT_TRUE(kRegistered);
  const Solver* s = find_solver("test_midpoint");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->order, 2);
  EXPECT_EQ(s, find_solver("test_midpoint"));
  // After the built-ins, in registration order (this file's two, in their order of definition).
  ASSERT_EQ(solver_list().size(), builtin_solvers().size() + 2);
  EXPECT_EQ(&solver_list()[builtin_solvers().size()], s);
  EXPECT_EQ(builtin_solvers().front(), &solver_list().front());  // the built-ins are the catalogue's first
}

// Named edge cases: each is refused with a message naming the solver, and the catalogue is left as
// it was.
TEST(Registry, RefusesBadSolversAndLateRegistrations) {
  EXPECT_NE(kDuplicateRefusal.find("registered already"), std::string::npos) << kDuplicateRefusal;
  const std::size_t before = solver_list().size();
  EXPECT_THROW(check_solver(midpoint(midpoint_info(""))), SolverUsageError);
  EXPECT_THROW(check_solver(midpoint(midpoint_info("Bad-Id"))), SolverUsageError);
  Solver missing = midpoint(midpoint_info("test_missing"));
  missing.function<6>() = nullptr;  // no function for the gyroframe's dimension
  EXPECT_THROW(check_solver(missing), SolverUsageError);
  // solve() names what is missing instead of calling an empty function.
  Problem<6> p6;
  p6.times = {0.0};
  EXPECT_THROW((void)solve<6>(missing, p6, SolverOptions{}), SolverUsageError);
  // An order that does not fit the kind: a fixed-step solver without an order to judge, a
  // variable-order fixed-step solver, an exact solver with a fixed order, an adaptive one
  // declared exact.
  SolverInfo no_order = midpoint_info("test_no_order");
  no_order.order = 0;
  EXPECT_THROW(check_solver(midpoint(no_order)), SolverUsageError);
  SolverInfo variable = midpoint_info("test_variable_fixed");
  variable.order_kind = OrderKind::variable;
  EXPECT_THROW(check_solver(midpoint(variable)), SolverUsageError);
  SolverInfo exact_fixed = midpoint_info("test_exact_fixed");
  exact_fixed.kind = SolverKind::exact;
  EXPECT_THROW(check_solver(midpoint(exact_fixed)), SolverUsageError);
  SolverInfo adaptive_exact = midpoint_info("test_adaptive_exact");
  adaptive_exact.kind = SolverKind::adaptive;
  adaptive_exact.order_kind = OrderKind::exact;
  EXPECT_THROW(check_solver(midpoint(adaptive_exact)), SolverUsageError);
  // The catalogue was read above: a registration now is refused, whatever the solver.
  try {
    register_solver(midpoint(midpoint_info("test_late")));
    ADD_FAILURE() << "a registration after the first lookup was accepted";
  } catch (const SolverUsageError& e) {
    EXPECT_NE(std::string(e.what()).find("too late"), std::string::npos) << e.what();
  }
  EXPECT_EQ(find_solver("test_late"), nullptr);
  EXPECT_EQ(solver_list().size(), before);
}

// What a solver declares it needs is checked by solve() for every solver: a problem without the
// piecewise-LTI form is "not applicable" to a solver that needs it, before its function runs
// (the function here would fail the test if called).
TEST(Registry, NeedsAreCheckedForEverySolver) {
  SolverInfo i = midpoint_info("test_needs_lti");
  i.needs_lti = true;
  Solver s = midpoint(i);
  s.function<2>() = [](const Problem<2>&, const SolverOptions&) -> SolveResult<2> {
    ADD_FAILURE() << "called on a problem it cannot treat";
    return {};
  };
  Problem<2> p;
  p.rhs = [](const State<2>& x, State<2>& dx, double) { dx = {x[1], -x[0]}; };
  p.x0 = {1, 0};
  p.times = {0.0, 1.0};
  p.lti_absent_reason = "no lti form in this test";
  SolverOptions o;
  o.dt = 0.1;
  const auto r = solve<2>(s, p, o);
  EXPECT_EQ(r.status, SolveStatus::not_applicable);
  EXPECT_EQ(r.message, "no lti form in this test");
}

namespace {

// A case whose claims are given: for the audit's handling of solver failures and of claims that
// cannot be evaluated.
class GivenClaims : public Case {
 public:
  explicit GivenClaims(std::function<std::vector<ClaimRecord>()> f) : f_(std::move(f)) {}
  CaseInfo info() const override {
    return {"test-given-claims", "claims given by a test", "-", "-", {}, CaseKind::asymptotic, "-"};
  }
  std::vector<ParamSpec> params() const override { return {}; }
  std::unique_ptr<CaseRun> build(const ParamMap&) const override { return nullptr; }
  std::vector<ClaimRecord> claims(const ParamMap&) const override { return f_(); }

 private:
  std::function<std::vector<ClaimRecord>()> f_;
};

}  // namespace

// A solver that fails inside a claim is a failed row of that solver; the claim itself keeps its
// verdict (the paper is not at fault), and a claim that throws is a failed row of its case, not
// an aborted audit.
TEST(Registry, SolverFailuresInClaimsAreRowsNotAborts) {
  GivenClaims with_failure([] {
    return std::vector<ClaimRecord>{{.claim = "some-claim",
                                     .verdict = Verdict::pass,
                                     .solver_failures = {{"test_midpoint_b", "step limit reached"}}}};
  });
  const VerifyDocument doc = verify_claims(with_failure);
  ASSERT_EQ(doc.checks.size(), 1u);
  EXPECT_EQ(doc.checks[0].solver, "test_midpoint_b");
  EXPECT_EQ(doc.checks[0].check, "claim-solve");
  EXPECT_EQ(doc.checks[0].verdict, Verdict::fail);
  EXPECT_EQ(doc.checks[0].detail, "step limit reached");
  ASSERT_EQ(doc.claims.size(), 1u);
  EXPECT_EQ(doc.claims[0].claim, "some-claim");
  EXPECT_EQ(doc.claims[0].verdict, Verdict::pass);
  GivenClaims throwing([]() -> std::vector<ClaimRecord> { throw std::runtime_error("reference solve broke down"); });
  const VerifyDocument bad = verify_claims(throwing);
  ASSERT_EQ(bad.checks.size(), 1u);
  EXPECT_TRUE(bad.claims.empty());
  EXPECT_EQ(bad.checks[0].verdict, Verdict::fail);
  EXPECT_EQ(bad.checks[0].detail, "reference solve broke down");
}

namespace {

// A solver that calls itself adaptive and ignores rtol and atol: the midpoint rule at a step set
// by the interval alone (`steps` steps over it), whatever the tolerance asked.
template <long steps, int N>
SolveResult<N> solve_blind(const Problem<N>& p, const SolverOptions& opt) {
  SolverOptions o = opt;
  o.dt = (p.times.back() - p.t0) / static_cast<double>(steps);
  return solve_midpoint<N>(p, o);
}

SolverInfo blind_info(const std::string& id) {
  SolverInfo i = midpoint_info(id);
  i.kind = SolverKind::adaptive;
  i.description = "the midpoint rule at a fixed step, declared adaptive (a wrong solver of a test)";
  return i;
}

const bool kBlindRegistered =
    (register_solver(make_solver(blind_info("test_blind_audit"),
                                 [](const auto& p, const SolverOptions& o) { return solve_blind<400>(p, o); })),
     true);

}  // namespace

// No pass without evidence: a solver declared adaptive that ignores its tolerance (coarse: 400
// steps over the interval; fine: 40000) fails the tolerance rule — "ignores its tolerance", the
// same work at every rtol with an error above what the tightest asks — and passes it on no case.
// (The rule gave "pass — only 0 rung(s) tolerance-limited" to such a solver on every case.)
TEST(Registry, ToleranceBlindSolverFailsTheToleranceRule) {
  const Solver coarse = make_solver(blind_info("test_blind_coarse"),
                                    [](const auto& p, const SolverOptions& o) { return solve_blind<400>(p, o); });
  const Solver fine = make_solver(blind_info("test_blind_fine"),
                                  [](const auto& p, const SolverOptions& o) { return solve_blind<40000>(p, o); });
  for (const Solver* blind : {&coarse, &fine}) {
    const std::string& id = blind->id;
    int failed = 0;
    for (const char* case_id : {"r3-fixed-base", "r6-schuler", "m2-kinematics"}) {
      auto run = build_case(*find_case(case_id));
      for (const auto& row : verify_solver(case_id, *run, *blind)) {
        if (row.check != "tolerance") continue;
        EXPECT_NE(row.verdict, Verdict::pass) << id << " on " << case_id << ": " << row.detail;
        if (row.verdict == Verdict::fail && row.detail.find("ignores its tolerance") != std::string::npos) ++failed;
      }
    }
    EXPECT_GE(failed, 1) << id << " failed the tolerance rule on no case";
  }
}

// Registering a solver changes no claim of the papers: the claims run the reference solvers
// and panels of reference_solvers.hpp, never the registry as a whole.  (A claim that ran every
// adaptive solver of the registry turned r6-schuler's invariant along smooth manoeuvres into a
// finding as soon as a wrong solver was registered.)
TEST(Registry, RegisteringASolverChangesNoClaim) {
  // A wrong adaptive solver in the catalogue, as a program would register it (before main: the
  // catalogue closes at its first lookup).  The claims that run several solvers name each in
  // their details: had any of them run the catalogue's, this one's id would be in the audit.
  ASSERT_TRUE(kBlindRegistered);
  ASSERT_NE(find_solver("test_blind_audit"), nullptr);
  std::string all;
  for (const auto& c : case_list()) all += verify_document_json(verify_claims(*c));
  EXPECT_EQ(all.find("test_blind_audit"), std::string::npos) << "a registered solver reached the papers' audit";
  EXPECT_EQ(all.find("test_midpoint"), std::string::npos) << "a registered solver reached the papers' audit";
  EXPECT_NE(all.find("fehlberg78"), std::string::npos);  // the audit does name the solvers it ran
}
