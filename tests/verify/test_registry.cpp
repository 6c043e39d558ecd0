// Solvers are values: a solver written outside the library, registered at run time, is listed,
// solved with, and verified by the same rules as a built-in one.  The solver here is the
// explicit midpoint rule (order 2) on walk_timeline's pieces — a method the suite does not have,
// written against the public problem type only (ode/problem.hpp, solvers/solvers.hpp,
// solvers/timeline.hpp).  Also: the registry's refusals (bad id, duplicate, missing dimension).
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

}  // namespace

// Registered once, then everything a built-in solver gets: listed, dispatched by id, and the
// verification rule of its kind (observed order = declared 2 +- 0.15 on the dt ladder) passes,
// on one segment and on a ten-segment manoeuvre.
TEST(Registry, OwnSolverRunsLikeABuiltInOne) {
  register_solver(make_solver(midpoint_info("test_midpoint"), GYRO_SOLVE_FUNCTIONS(solve_midpoint)));
  const SolverInfo* info = find_solver("test_midpoint");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->order, 2);
  bool listed = false;
  for (const auto& s : solver_list()) listed |= s.id == "test_midpoint";
  EXPECT_TRUE(listed);
  for (const char* case_id : {"r3-fixed-base", "r6-schuler"}) {  // one segment; ten segments
    const Case* c = find_case(case_id);
    ASSERT_NE(c, nullptr);
    auto run = build_case(*c);
    bool order_checked = false;
    for (const auto& row : verify_solver(case_id, *run, *info)) {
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

// Named edge cases of registration: each is refused with a message, and the registry is left as
// it was.
TEST(Registry, RefusesBadRegistrations) {
  const std::size_t before = solver_list().size();
  EXPECT_THROW(register_solver(make_solver(midpoint_info(""), GYRO_SOLVE_FUNCTIONS(solve_midpoint))), SolverUsageError);
  EXPECT_THROW(register_solver(make_solver(midpoint_info("Bad-Id"), GYRO_SOLVE_FUNCTIONS(solve_midpoint))),
               SolverUsageError);
  EXPECT_THROW(register_solver(make_solver(midpoint_info("rk4"), GYRO_SOLVE_FUNCTIONS(solve_midpoint))),
               SolverUsageError);
  Solver missing = make_solver(midpoint_info("test_missing"), GYRO_SOLVE_FUNCTIONS(solve_midpoint));
  missing.function<6>() = nullptr;  // no function for the gyroframe's dimension
  EXPECT_THROW(register_solver(std::move(missing)), SolverUsageError);
  // An order that does not fit the kind: a fixed-step solver without an order to judge, a
  // variable-order fixed-step solver, an exact solver with a fixed order, an adaptive one
  // declared exact.
  SolverInfo no_order = midpoint_info("test_no_order");
  no_order.order = 0;
  EXPECT_THROW(register_solver(make_solver(no_order, GYRO_SOLVE_FUNCTIONS(solve_midpoint))), SolverUsageError);
  SolverInfo variable = midpoint_info("test_variable_fixed");
  variable.order_kind = OrderKind::variable;
  EXPECT_THROW(register_solver(make_solver(variable, GYRO_SOLVE_FUNCTIONS(solve_midpoint))), SolverUsageError);
  SolverInfo exact_fixed = midpoint_info("test_exact_fixed");
  exact_fixed.kind = SolverKind::exact;
  EXPECT_THROW(register_solver(make_solver(exact_fixed, GYRO_SOLVE_FUNCTIONS(solve_midpoint))), SolverUsageError);
  SolverInfo adaptive_exact = midpoint_info("test_adaptive_exact");
  adaptive_exact.kind = SolverKind::adaptive;
  adaptive_exact.order_kind = OrderKind::exact;
  EXPECT_THROW(register_solver(make_solver(adaptive_exact, GYRO_SOLVE_FUNCTIONS(solve_midpoint))), SolverUsageError);
  EXPECT_EQ(solver_list().size(), before);
}

// What a solver declares it needs is checked by the registry for every solver: a problem
// without the piecewise-LTI form is "not applicable" to a solver that needs it, before its
// function runs (the function here would fail the test if called).
TEST(Registry, NeedsAreCheckedForEverySolver) {
  SolverInfo i = midpoint_info("test_needs_lti");
  i.needs_lti = true;
  auto never = [](const Problem<2>&, const SolverOptions&) -> SolveResult<2> {
    ADD_FAILURE() << "called on a problem it cannot treat";
    return {};
  };
  register_solver(make_solver(i, never, solve_midpoint<4>, solve_midpoint<6>, solve_midpoint<8>));
  Problem<2> p;
  p.rhs = [](const State<2>& x, State<2>& dx, double) { dx = {x[1], -x[0]}; };
  p.x0 = {1, 0};
  p.times = {0.0, 1.0};
  p.lti_absent_reason = "no lti form in this test";
  SolverOptions o;
  o.dt = 0.1;
  const auto r = solve<2>("test_needs_lti", p, o);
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
    return {"test-given-claims", "claims given by a test", "-", "-", "-", CaseKind::asymptotic, "-"};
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
template <int N, long steps>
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

}  // namespace

// No pass without evidence: a solver declared adaptive that ignores its tolerance (coarse: 400
// steps over the interval; fine: 40000) fails the tolerance rule — "ignores its tolerance", the
// same work at every rtol with an error above what the tightest asks — and passes it on no case.
// (The rule gave "pass — only 0 rung(s) tolerance-limited" to such a solver on every case.)
TEST(Registry, ToleranceBlindSolverFailsTheToleranceRule) {
  register_solver(make_solver(blind_info("test_blind_coarse"), solve_blind<2, 400>, solve_blind<4, 400>,
                              solve_blind<6, 400>, solve_blind<8, 400>));
  register_solver(make_solver(blind_info("test_blind_fine"), solve_blind<2, 40000>, solve_blind<4, 40000>,
                              solve_blind<6, 40000>, solve_blind<8, 40000>));
  for (const char* id : {"test_blind_coarse", "test_blind_fine"}) {
    int failed = 0;
    for (const char* case_id : {"r3-fixed-base", "r6-schuler", "m2-kinematics"}) {
      auto run = build_case(*find_case(case_id));
      for (const auto& row : verify_solver(case_id, *run, *find_solver(id))) {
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
  auto audit = [] {
    std::string all;
    for (const auto& c : case_list()) all += verify_document_json(verify_claims(*c));
    return all;
  };
  const std::string before = audit();
  register_solver(make_solver(blind_info("test_blind_audit"), solve_blind<2, 400>, solve_blind<4, 400>,
                              solve_blind<6, 400>, solve_blind<8, 400>));
  const std::string after = audit();
  EXPECT_EQ(before.size(), after.size());
  EXPECT_TRUE(before == after) << "a registered solver changed the papers' audit";
}
