// Every case × every solver through the verification rules of verify.hpp (the same rules
// `gyrobench verify` applies): exact propagator to 1e-12, adaptive solvers to 1e-8 at rtol
// 1e-10 with tolerance proportionality, fixed-step solvers at their declared order ± 0.15.
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/verify.hpp"

#include <gtest/gtest.h>

using namespace gyro;

namespace {

struct Pair {
  std::string case_id, solver;
};
// So that ctest lists "r3-fixed-base/expm", not the object's bytes.
void PrintTo(const Pair& p, std::ostream* os) { *os << p.case_id << "/" << p.solver; }

// Every case of one kind × every solver.  (Asymptotic cases have the approximation as
// reference: they are judged by their claims instead, test_claims.)
std::vector<Pair> pairs_of(CaseKind kind) {
  std::vector<Pair> v;
  for (const auto& c : case_list())
    if (c->info().kind == kind)
      for (const auto& s : solver_list()) v.push_back({c->info().id, s.id});
  return v;
}

class CaseSolver : public ::testing::TestWithParam<Pair> {};

TEST_P(CaseSolver, PassesItsRule) {
  const Case* c = find_case(GetParam().case_id);
  ASSERT_NE(c, nullptr);
  auto run = build_case(*c);
  const auto rows = verify_solver(GetParam().case_id, *run, *find_solver(GetParam().solver));
  ASSERT_FALSE(rows.empty());
  for (const auto& r : rows) {
    // "Not applicable" only where the solver needs what the model truly lacks (by the solver's
    // own description, whatever its id): a piecewise-LTI form on Merkin's nonlinear models, a
    // Jacobian on the gyroframe (5.1), which gyrobench does not derive (an approximate one would
    // cost a Rosenbrock method its order silently).  Anything else is a regression, not an excuse.
    const bool unmeasurable = (r.check == "tolerance" && r.detail.rfind("not measurable on this case", 0) == 0) ||
                              (r.check == "order" && r.detail.rfind("order not measurable on this case", 0) == 0);
    if (r.verdict == Verdict::not_applicable && unmeasurable) {
      // The case is exact to rounding for the method (the same work meets every rtol; every rung
      // of dt at the floor): the rule is not measurable here, and the solver must pass it on
      // another case.
      auto other = build_case(*find_case("r3-fixed-base"));
      bool shown = false;
      for (const auto& o : verify_solver("r3-fixed-base", *other, *find_solver(r.solver)))
        shown |= o.check == r.check && o.verdict == Verdict::pass;
      EXPECT_TRUE(shown) << r.solver << ": not measurable on " << GetParam().case_id << ", and no pass elsewhere";
    } else if (r.verdict == Verdict::not_applicable) {
      EXPECT_EQ(GetParam().case_id[0], 'm') << r.detail;
      const SolverInfo* si = find_solver(r.solver);
      ASSERT_NE(si, nullptr);
      const bool ok = (si->needs_lti && r.detail.find("nonlinear") != std::string::npos) ||
                      (si->needs_jacobian && GetParam().case_id.rfind("m5-", 0) == 0 &&
                       r.detail.find("Jacobian") != std::string::npos);
      EXPECT_TRUE(ok) << r.solver << ": " << r.detail;
    } else {
      EXPECT_EQ(r.verdict, Verdict::pass) << r.check << ": " << r.rule << " — " << r.detail;
    }
    if (r.check == "order" && r.measured) {
      EXPECT_NEAR(*r.measured, *r.expected, kOrderTol);
    }
    if (r.check == "order" && !r.measured) {
      // Order not measurable: every rung must then be at the round-off floor.
      for (const auto& p : r.ladder) EXPECT_LE(p.rel_error, kRoundoffFloor) << r.detail;
    }
    if (r.check == "tolerance" && r.measured) {
      EXPECT_GE(*r.measured, 0.5);
    }
  }
}

std::string name(const ::testing::TestParamInfo<Pair>& info) {
  std::string n = info.param.case_id + "__" + info.param.solver;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

// One instantiation per case kind, so that ctest labels them (ctest -L exact, -L invariant).
INSTANTIATE_TEST_SUITE_P(Exact, CaseSolver, ::testing::ValuesIn(pairs_of(CaseKind::exact)), name);
INSTANTIATE_TEST_SUITE_P(Invariant, CaseSolver, ::testing::ValuesIn(pairs_of(CaseKind::invariant)), name);

// The registry itself: unique ids following r<section>-<slug> / m<section>-<slug>, every case
// accepts T, and building with defaults works.
TEST(Registry, IdsAndParameters) {
  std::set<std::string> ids;
  for (const auto& c : case_list()) {
    const auto info = c->info();
    EXPECT_TRUE(ids.insert(info.id).second) << "duplicate id " << info.id;
    EXPECT_TRUE(info.id.size() > 3 && (info.id[0] == 'r' || info.id[0] == 'm') &&
                std::isdigit(static_cast<unsigned char>(info.id[1])) && info.id[2] == '-')
        << info.id;
    bool has_T = false;
    for (const auto& p : c->params()) has_T |= p.name == "T";
    EXPECT_TRUE(has_T) << info.id;
    EXPECT_NO_THROW(build_case(*c)) << info.id;
  }
  EXPECT_NE(find_case("r3-fixed-base"), nullptr);
}

}  // namespace
