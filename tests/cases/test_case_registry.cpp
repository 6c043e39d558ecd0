// Cases are values: a case written outside the library, registered at run time, is listed,
// found by id and verified by every solver under the same rules as a built-in case.  The case
// here is the damped oscillator x' = v, v' = -w^2 x - 2 z w v, x(0) = 1, v(0) = 0 on
// [0, 4 periods], z = 0.1 (a damped instrument, as the papers' are), reference
// x = e^(-z w t) (cos(w_d t) + z w / w_d sin(w_d t)), w_d = w sqrt(1 - z^2); written against the
// public headers only
// (gyrobench/verify/case.hpp, gyrobench/verify/problem_case.hpp).  Also: the registry's refusals.
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/metrics.hpp"
#include "gyrobench/verify/problem_case.hpp"
#include "gyrobench/verify/verify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace gyro;

namespace {

std::unique_ptr<CaseRun> oscillator(const ParamMap& v) {
  const double w = v.at("omega"), z = v.at("zeta"), wd = w * std::sqrt(1 - z * z), a = z * w;
  Problem<2> p;
  p.rhs = [w, z](const State<2>& x, State<2>& dx, double) {
    dx[0] = x[1];
    dx[1] = -w * w * x[0] - 2 * z * w * x[1];
  };
  p.x0 = {1.0, 0.0};
  p.times = uniform_times(0.0, 8 * std::numbers::pi / w, static_cast<int>(v.at("outputs")));
  auto ref = [a, wd](double t) {
    const double e = std::exp(-a * t), c = std::cos(wd * t), s = std::sin(wd * t);
    return State<2>{e * (c + a / wd * s), -e * (a * a + wd * wd) / wd * s};
  };
  return std::make_unique<ProblemCaseRun<2>>(std::vector<std::string>{"x", "v"}, std::move(p), std::nullopt, ref, w);
}

CaseInfo oscillator_info(std::string id) {
  CaseInfo i;
  i.id = std::move(id);
  i.title = "Damped oscillator (a test's own case)";
  i.paper = "test_case_registry";
  i.kind = CaseKind::exact;
  i.reference = "the damped oscillation in closed form";
  return i;
}

std::unique_ptr<Case> oscillator_case(std::string id, std::vector<ParamSpec> params = {
                                                          {"omega", 1e-3, "1/s", "angular frequency", Domain::positive},
                                                          {"zeta", 0.1, "", "damping ratio, below 1", Domain::positive},
                                                          {"outputs", 64, "", "output intervals", Domain::count}}) {
  return std::make_unique<FunctionCase>(oscillator_info(std::move(id)), std::move(params), oscillator);
}

}  // namespace

// Registered once, then everything a built-in case gets: listed after the built-in ones, found
// by id, its parameters checked, and every solver's rows judged by the usual rules (the exact
// propagator is "not applicable": the case gives no piecewise-LTI form, and says so).
TEST(CaseRegistry, OwnCaseRunsLikeABuiltInOne) {
  const std::size_t before = case_list().size();
  register_case(oscillator_case("test-oscillator"));
  ASSERT_EQ(case_list().size(), before + 1);
  EXPECT_EQ(case_list().back()->info().id, "test-oscillator");
  const Case* c = find_case("test-oscillator");
  ASSERT_NE(c, nullptr);
  EXPECT_THROW(build_case(*c, {{"omega", -1.0}}), CaseInputError);  // its domain, as any case's
  auto run = build_case(*c);
  int passed = 0, not_applicable = 0;
  for (const auto& s : solver_list())
    for (const auto& row : verify_solver("test-oscillator", *run, s)) {
      if (row.verdict == Verdict::pass) ++passed;
      if (row.verdict == Verdict::not_applicable) ++not_applicable;
      EXPECT_NE(row.verdict, Verdict::fail) << s.id << " " << row.check << ": " << row.detail;
      if (s.needs_lti) {
        EXPECT_EQ(row.verdict, Verdict::not_applicable) << s.id;
      }
    }
  EXPECT_GT(passed, static_cast<int>(solver_list().size()));  // accuracy and order/tolerance rows
  EXPECT_GE(not_applicable, 1);                               // expm at least
}

// Named edge cases of registration: each is refused with CaseInputError and the registry is
// left as it was.
TEST(CaseRegistry, RefusesBadRegistrations) {
  const std::size_t before = case_list().size();
  EXPECT_THROW(register_case(nullptr), CaseInputError);
  EXPECT_THROW(register_case(oscillator_case("")), CaseInputError);               // empty id
  EXPECT_THROW(register_case(oscillator_case("Bad_Id")), CaseInputError);         // not [a-z0-9-]+
  EXPECT_THROW(register_case(oscillator_case("-leading")), CaseInputError);       // reads as an option
  EXPECT_THROW(register_case(oscillator_case("r3-fixed-base")), CaseInputError);  // a built-in id
  EXPECT_THROW(register_case(oscillator_case("test-bad-default",
                                             {{"omega", 0.0, "1/s", "zero is not positive", Domain::positive}})),
               CaseInputError);  // a default outside its own domain
  EXPECT_THROW(register_case(oscillator_case("test-twice", {{"omega", 1e-3, "1/s", "", Domain::positive},
                                                            {"omega", 2e-3, "1/s", "", Domain::positive}})),
               CaseInputError);  // two parameters of one name
  EXPECT_EQ(case_list().size(), before);
}

// run_error (a sweep's sample: no trajectories kept) is run() + error_metrics against
// state_scale(), to the bit: on a closed-form reference (r6-schuler, two seeds; r4-rolling) and
// a solved one (a case file's expm batch is covered by the sweep test of the CLI), with an exact,
// an adaptive and a fixed-step solver.
TEST(CaseRegistry, RunErrorIsRunAndErrorMetrics) {
  for (const auto& [id, seed] : {std::pair{"r6-schuler", 3.0}, {"r6-schuler", 17.0}, {"r4-rolling", 0.0}}) {
    const gyro::Case* c = gyro::find_case(id);
    ASSERT_NE(c, nullptr);
    gyro::ParamMap over;
    if (seed > 0) over["seed"] = seed;
    const auto run = gyro::build_case(*c, over);
    for (const char* solver : {"expm", "dopri5", "rk4"}) {
      gyro::SolverOptions o;
      o.dt = gyro::dt_ladder(*run).back();
      const gyro::RunOutput out = run->run(gyro::get_solver(solver), o, false);
      const gyro::ErrorRun e = run->run_error(gyro::get_solver(solver), o);
      ASSERT_EQ(out.status, gyro::SolveStatus::ok) << id << " " << solver;
      ASSERT_EQ(e.status, gyro::SolveStatus::ok) << id << " " << solver;
      EXPECT_EQ(e.rel_linf, gyro::error_metrics(out.numeric, *out.reference, run->state_scale()).linf_rel)
          << id << " " << solver;
      EXPECT_EQ(e.counters.rhs_evals, out.counters.rhs_evals);
    }
  }
}
