// The solver interface on small problems with known answers: counters, jumps, step budget,
// option checks, and "not applicable".
#include "solvers/solvers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gyro;

namespace {

// x' = A x with A = [[0, 1], [-1, 0]] (harmonic oscillator), x(0) = (1, 0): x = (cos t, −sin t).
Problem<2> oscillator(std::vector<double> times) {
  Problem<2> p;
  p.rhs = [](const State<2>& x, State<2>& dx, double) { dx = {x[1], -x[0]}; };
  p.jacobian = [](const State<2>&, Jacobian<2>& J, double, State<2>& dfdt) {
    J << 0, 1, -1, 0;
    dfdt = {0, 0};
  };
  PiecewiseLti<2> lti;
  LtiSegment<2> s;
  s.t_begin = 0;
  s.t_end = times.back();
  s.A << 0, 1, -1, 0;
  s.G = Eigen::MatrixXd::Zero(2, 1);
  s.F = Eigen::MatrixXd::Zero(1, 1);
  s.z0 = Eigen::VectorXd::Ones(1);
  s.scale_group = {0};
  lti.segments.push_back(s);
  p.lti = lti;
  p.x0 = {1, 0};
  p.times = std::move(times);
  return p;
}

SolverOptions tight() {
  SolverOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.dt = 1e-3;
  return o;
}

}  // namespace

// RK4 takes exactly four evaluations per step; with outputs on the step grid nothing else.
TEST(SolverInterface, Rk4CountsFourEvaluationsPerStep) {
  Problem<2> p = oscillator({0.0, 0.5, 1.0});
  SolverOptions o;
  o.dt = 0.01;
  const auto r = solve<2>("rk4", p, o);
  ASSERT_EQ(r.status, SolveStatus::ok);
  EXPECT_EQ(r.counters.steps_accepted, 100);
  EXPECT_EQ(r.counters.rhs_evals, 400);
}

// A jump is applied exactly, after arrival, by every solver: x' = A x from (1, 0), at t = 1 the
// state jumps by (0, 2); after it the motion is the oscillator from the new state.
TEST(SolverInterface, JumpsAppliedByEverySolver) {
  Problem<2> p = oscillator({0.0, 0.5, 1.0, 1.5, 2.0});
  p.jumps.push_back({1.0, {0.0, 2.0}});
  const double c = std::cos(1.0), s = std::sin(1.0);
  const State<2> after{c, -s + 2};
  auto exact = [&](double t) -> State<2> {
    if (t < 1) return {std::cos(t), -std::sin(t)};
    const double u = t - 1;
    return {after[0] * std::cos(u) + after[1] * std::sin(u), -after[0] * std::sin(u) + after[1] * std::cos(u)};
  };
  for (const auto& info : solver_list()) {
    const auto r = solve<2>(info.id, p, tight());
    ASSERT_EQ(r.status, SolveStatus::ok) << info.id << ": " << r.message;
    for (std::size_t i = 0; i < p.times.size(); ++i) {
      const State<2> e = exact(p.times[i]);
      // rk4/abm at dt = 1e-3: global error ~ dt^4 = 1e-12; adaptive at rtol 1e-12.
      EXPECT_NEAR(r.states[i][0], e[0], 1e-9) << info.id << " t " << p.times[i];
      EXPECT_NEAR(r.states[i][1], e[1], 1e-9) << info.id << " t " << p.times[i];
    }
  }
}

// A step budget that is too small ends the solve with status failed and a message, not a hang.
TEST(SolverInterface, StepBudgetStopsTheSolve) {
  Problem<2> p = oscillator({0.0, 100.0});
  SolverOptions o = tight();
  o.max_steps = 10;
  for (const char* id : {"rk4", "dopri5", "fehlberg78", "rosenbrock4", "bulirsch_stoer"}) {
    const auto r = solve<2>(id, p, o);
    EXPECT_EQ(r.status, SolveStatus::failed) << id;
    EXPECT_NE(r.message.find("step limit"), std::string::npos) << id << ": " << r.message;
  }
}

// Options out of range and unknown ids are usage errors.
TEST(SolverInterface, BadOptionsAreUsageErrors) {
  Problem<2> p = oscillator({0.0, 1.0});
  SolverOptions o;
  o.dt = 0;
  EXPECT_THROW(solve<2>("rk4", p, o), SolverUsageError);
  o.dt = -1;
  EXPECT_THROW(solve<2>("adams_bashforth_moulton", p, o), SolverUsageError);
  o.rtol = 0;
  EXPECT_THROW(solve<2>("dopri5", p, o), SolverUsageError);
  o.rtol = 2;
  EXPECT_THROW(solve<2>("cash_karp54", p, o), SolverUsageError);
  EXPECT_THROW(solve<2>("euler", p, SolverOptions{}), SolverUsageError);
  Problem<2> bad = oscillator({0.0, 1.0});
  bad.times = {1.0, 0.5};  // decreasing output times
  EXPECT_THROW(solve<2>("dopri5", bad, SolverOptions{}), SolverUsageError);
}

// Without an lti form the exact propagator says so; without a Jacobian, rosenbrock4 does.
TEST(SolverInterface, NotApplicableIsReported) {
  Problem<2> p = oscillator({0.0, 1.0});
  p.lti.reset();
  p.lti_absent_reason = "nonlinear model";
  auto r = solve<2>("expm", p, SolverOptions{});
  EXPECT_EQ(r.status, SolveStatus::not_applicable);
  EXPECT_EQ(r.message, "nonlinear model");
  p.jacobian = nullptr;
  r = solve<2>("rosenbrock4", p, SolverOptions{});
  EXPECT_EQ(r.status, SolveStatus::not_applicable);
}

// The exact propagator on the oscillator: 1e-14 at t = 1, output times off any grid.
TEST(SolverInterface, ExpmExactOnOscillator) {
  Problem<2> p = oscillator({0.0, 0.1, 0.37, 1.0});
  const auto r = solve<2>("expm", p, SolverOptions{});
  ASSERT_EQ(r.status, SolveStatus::ok);
  for (std::size_t i = 0; i < p.times.size(); ++i) {
    EXPECT_NEAR(r.states[i][0], std::cos(p.times[i]), 1e-15);
    EXPECT_NEAR(r.states[i][1], -std::sin(p.times[i]), 1e-15);
  }
}

// Every solver announces each piece before integrating it, so that a model with piecewise
// inputs evaluates the right segment at the piece's end points.
TEST(SolverInterface, OnPieceAnnouncesEveryPiece) {
  for (const auto& info : solver_list()) {
    Problem<2> p = oscillator({0.0, 0.4, 1.0, 2.0});
    p.breakpoints = {0.5, 1.5};
    p.jumps.push_back({1.0, {0.0, 0.0}});
    std::vector<std::pair<double, double>> seen;
    p.on_piece = [&](double a, double b) { seen.emplace_back(a, b); };
    ASSERT_EQ(solve<2>(info.id, p, tight()).status, SolveStatus::ok) << info.id;
    const std::vector<std::pair<double, double>> want = {{0, 0.5}, {0.5, 1.0}, {1.0, 1.5}, {1.5, 2.0}};
    EXPECT_EQ(seen, want) << info.id;
  }
}
